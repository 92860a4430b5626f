#include "render/class_overlay.h"

#include <algorithm>
#include <array>
#include <vector>

namespace studio {
namespace {

// For every byte value, the member colours a stripe cycles through. Sets of one
// member (and none) have a fixed colour, looked up without the stripe arithmetic:
// the live preview draws two overlays of every frame after every edit.
struct StripePalette {
  std::array<std::vector<QRgb>, 256> members;
  std::array<QRgb, 256> solid{};
  std::array<bool, 256> striped{};
  StripePalette(const ctab::ClassSet& set, int alpha) {
    for (int v = 1; v < 256; ++v)
      for (int c = 0; c < ctab::kMaxClasses; ++c)
        if (v & (1 << c)) {
          const ctab::Rgb rgb = c < set.size() ? set.at(c).color : ctab::Rgb{255, 0, 255};
          members[static_cast<std::size_t>(v)].push_back(
              qPremultiply(qRgba(rgb.r, rgb.g, rgb.b, alpha)));
        }
    for (std::size_t v = 0; v < 256; ++v) {
      solid[v] = members[v].empty() ? qRgba(0, 0, 0, 0) : members[v][0];
      striped[v] = members[v].size() > 1;
    }
  }
  QRgb at(ctab::ClassBits bits, int x, int y, int stripe) const {
    if (!striped[bits]) return solid[bits];
    const std::vector<QRgb>& m = members[bits];
    return m[static_cast<std::size_t>((x + y) / stripe) % m.size()];
  }
};

}  // namespace

QColor toQColor(ctab::Rgb rgb) {
  return QColor(rgb.r, rgb.g, rgb.b);
}

QImage classOverlay(const ctab::ClassImage& classes, const ctab::ClassSet& set, int stripe,
                    double opacity) {
  // Premultiplied and with its opacity inside, as the raster engine draws fastest:
  // measured at 1280x960 scaled to 0.7, 0.25 ms a paint against 0.49 ms for ARGB32 and
  // 1.18 ms for a premultiplied picture drawn at a painter's opacity.
  QImage image(classes.width, classes.height, QImage::Format_ARGB32_Premultiplied);
  const StripePalette palette(set, std::clamp(static_cast<int>(opacity * 255.0 + 0.5), 0, 255));
  for (int y = 0; y < classes.height; ++y) {
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
    const ctab::ClassBits* row = &classes.pixels[static_cast<std::size_t>(y) * classes.width];
    for (int x = 0; x < classes.width; ++x)
      line[x] = palette.at(row[x], x, y, stripe);
  }
  return image;
}

QImage classSwatch(ctab::ClassBits bits, const ctab::ClassSet& set, int size) {
  ctab::ClassImage square(size, size);
  std::fill(square.pixels.begin(), square.pixels.end(), bits);
  return classOverlay(square, set, std::max(2, size / 6));
}

}  // namespace studio

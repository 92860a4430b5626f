#include "segmentation_reference.h"

#include <deque>

namespace ctab::test {
namespace {

bool isSingle(ClassBits v) {
  return v != 0 && !isAmbiguous(v);
}

int bitOf(ClassBits v) {
  for (int i = 0; i < 8; ++i)
    if (v == (1u << i)) return i;
  return -1;
}

const int kDx4[4] = {-1, 1, 0, 0}, kDy4[4] = {0, 0, -1, 1};

// Pixels of the 4- or 8-connected region of equal value containing (x, y), in BFS order.
std::vector<std::pair<int, int>> floodFill(const ClassImage& img, int x, int y, int connectivity,
                                           std::vector<bool>& seen) {
  const ClassBits value = img.at(x, y);
  std::vector<std::pair<int, int>> pixels;
  std::deque<std::pair<int, int>> queue{{x, y}};
  seen[static_cast<std::size_t>(y) * img.width + x] = true;
  while (!queue.empty()) {
    const auto [px, py] = queue.front();
    queue.pop_front();
    pixels.push_back({px, py});
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        if (connectivity == 4 && dx != 0 && dy != 0) continue;
        const int nx = px + dx, ny = py + dy;
        if (nx < 0 || ny < 0 || nx >= img.width || ny >= img.height) continue;
        const std::size_t k = static_cast<std::size_t>(ny) * img.width + nx;
        if (seen[k] || img.at(nx, ny) != value) continue;
        seen[k] = true;
        queue.push_back({nx, ny});
      }
  }
  return pixels;
}

}  // namespace

ReferenceSegmentation referenceSegment(const ImageView& image, const ColorTable& table,
                                       const SegmenterOptions& options) {
  const int w = image.width, h = image.height;
  ReferenceSegmentation out;
  out.raw = ClassImage(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t p[3];
      pixelAt(image, x, y, p);
      out.raw.at(x, y) = table.classify(p[0], p[1], p[2]);
    }
  const ClassImage& raw = out.raw;
  out.resolved = raw;

  if (options.mode == SegmentationMode::Ambiguous) {
    std::vector<bool> seen(static_cast<std::size_t>(w) * h, false);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const ClassBits cls = raw.at(x, y);
        if (!isAmbiguous(cls) || seen[static_cast<std::size_t>(y) * w + x]) continue;
        const auto region = floodFill(raw, x, y, 4, seen);
        long votes[8] = {};
        for (const auto& [px, py] : region)
          for (int d = 0; d < 4; ++d) {
            const int nx = px + kDx4[d], ny = py + kDy4[d];
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const ClassBits q = raw.at(nx, ny);
            if (isSingle(q) && (q & cls)) ++votes[bitOf(q)];
          }
        int best = -1;
        for (int c = 0; c < 8; ++c)
          if ((cls & (1u << c)) && (best < 0 || votes[c] > votes[best])) best = c;
        const ClassBits result =
            votes[best] > options.threshold ? static_cast<ClassBits>(1u << best) : ClassBits{0};
        for (const auto& [px, py] : region)
          out.resolved.at(px, py) = result;
      }
  } else if (options.mode == SegmentationMode::ModeFilter) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const ClassBits cls = raw.at(x, y);
        if (!isAmbiguous(cls)) continue;
        long counts[8] = {};
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const ClassBits q = raw.at(nx, ny);
            if (isSingle(q) && (q & cls)) ++counts[bitOf(q)];
          }
        int best = 0;
        for (int c = 1; c < 8; ++c)
          if (counts[c] > counts[best]) best = c;
        out.resolved.at(x, y) =
            counts[best] > 0 ? static_cast<ClassBits>(1u << best) : ClassBits{0};
      }
  }

  std::vector<bool> seen(static_cast<std::size_t>(w) * h, false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const ClassBits cls = out.resolved.at(x, y);
      if (cls == 0 || seen[static_cast<std::size_t>(y) * w + x]) continue;
      const auto pixels = floodFill(out.resolved, x, y, options.connectivity, seen);
      Blob b;
      b.cls = cls;
      b.x0 = w;
      b.y0 = h;
      b.x1 = b.y1 = -1;
      long sumX = 0, sumY = 0;
      for (const auto& [px, py] : pixels) {
        ++b.area;
        sumX += px;
        sumY += py;
        b.x0 = std::min(b.x0, px);
        b.x1 = std::max(b.x1, px);
        b.y0 = std::min(b.y0, py);
        b.y1 = std::max(b.y1, py);
        if (px == 0 || out.resolved.at(px - 1, py) != cls) ++b.runs;  // a run starts here
      }
      b.cx = static_cast<double>(2 * sumX) / (2.0 * b.area);
      b.cy = static_cast<double>(sumY) / b.area;
      if (b.area >= static_cast<std::uint32_t>(options.minArea)) out.blobs.push_back(b);
    }
  return out;
}

}  // namespace ctab::test

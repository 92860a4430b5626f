#include "synthetic_scene.h"

#include <algorithm>
#include <random>

namespace ctab::bench {
namespace {

// B-Human's eight classes: the scene has black robots, red and blue markers.
enum Class { kOrange, kYellow, kBlue, kWhite, kGreen, kBlack, kRed, kRobotBlue, kClassCount };

struct Painter {
  YcbcrImage& img;
  void set(int x, int y, const std::uint8_t c[3]) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    std::uint8_t* p = &img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 3];
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
  }
  void rect(int x0, int y0, int x1, int y1, const std::uint8_t c[3]) {  // inclusive
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        set(x, y, c);
  }
  void disc(int cx, int cy, int r, const std::uint8_t c[3]) {
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) set(x, y, c);
  }
};

}  // namespace

// One YCbCr colour per class, each in a cell of its own; index kClassCount is the
// background, whose cell stays none.
constexpr std::uint8_t kColours[kClassCount + 1][3] = {
    {150, 80, 200}, {200, 30, 150}, {90, 180, 80},  {235, 128, 128}, {110, 100, 100},
    {30, 128, 128}, {80, 100, 220}, {40, 200, 110}, {120, 110, 90}};

SyntheticScene makeFieldScene(int scale, bool halfAmbiguous, std::uint32_t seed) {
  SyntheticScene s;
  s.classes = ClassSet::bhuman();
  const auto& colours = kColours;
  for (int c = 0; c < kClassCount; ++c) {
    ClassBits bits = static_cast<ClassBits>(1u << c);
    // Half the colours: the cell also holds a neighbouring class, left for the image
    // to decide (robotBlue stays single: B-Human's ambiguous sets have 7 bits).
    if (halfAmbiguous && c % 2 == 0) bits = static_cast<ClassBits>(bits | (1u << ((c + 1) % 7)));
    s.table.setCell(cellIndex(colours[c][0], colours[c][1], colours[c][2]), bits);
  }
  const int w = 640 * scale, h = 480 * scale;
  s.image.width = w;
  s.image.height = h;
  s.image.pixels.resize(static_cast<std::size_t>(w) * h * 3);
  Painter p{s.image};
  p.rect(0, 0, w - 1, h - 1, colours[kClassCount]);
  const int line = 4 * scale;
  const int l = 20 * scale, t = 20 * scale, r = 620 * scale, b = 460 * scale;
  p.rect(l, t, r, t + line - 1, colours[kWhite]);
  p.rect(l, b - line + 1, r, b, colours[kWhite]);
  p.rect(l, t, l + line - 1, b, colours[kWhite]);
  p.rect(r - line + 1, t, r, b, colours[kWhite]);
  p.rect(w / 2 - line / 2, t, w / 2 + line / 2 - 1, b, colours[kWhite]);
  p.rect(l - 10 * scale, h / 2 - 40 * scale, l - 1, h / 2 + 40 * scale - 1, colours[kYellow]);
  p.rect(r + 1, h / 2 - 40 * scale, r + 10 * scale, h / 2 + 40 * scale - 1, colours[kBlue]);
  p.disc(400 * scale, 300 * scale, 8 * scale, colours[kOrange]);
  const int robots[6][2] = {{150, 120}, {250, 350}, {330, 200}, {450, 130}, {520, 380}, {200, 240}};
  for (int i = 0; i < 6; ++i) {
    const int cx = robots[i][0] * scale, cy = robots[i][1] * scale;
    p.disc(cx, cy, 20 * scale, colours[kBlack]);
    p.disc(cx - 8 * scale, cy - 6 * scale, 4 * scale, colours[i < 3 ? kRed : kRobotBlue]);
    p.disc(cx + 8 * scale, cy + 6 * scale, 4 * scale, colours[kGreen]);
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> px(0, w * h - 1), cls(0, kClassCount - 1);
  const int noisy = w * h / 50;  // 2% of the pixels get a random class's colour
  for (int i = 0; i < noisy; ++i) {
    const int at = px(rng);
    p.set(at % w, at / w, colours[cls(rng)]);
  }
  return s;
}

SyntheticScene makeSpeckleScene(std::uint32_t seed) {
  SyntheticScene s = makeFieldScene(1, false, seed);
  std::uint8_t speckle[kClassCount][3];
  for (int c = 0; c < kClassCount; ++c) {
    // The colour one cell up in Cr (its cell next to the class's own), holding the
    // class and the next one.
    speckle[c][0] = kColours[c][0];
    speckle[c][1] = kColours[c][1];
    speckle[c][2] = static_cast<std::uint8_t>(kColours[c][2] + 4);
    const ClassBits both = static_cast<ClassBits>((1u << c) | (1u << ((c + 1) % kClassCount)));
    s.table.setCell(cellIndex(speckle[c][0], speckle[c][1], speckle[c][2]), both);
  }
  std::mt19937 rng(seed * 7919u + 1);
  std::uint8_t* p = s.image.pixels.data();
  for (std::size_t i = 0; i < s.image.pixels.size(); i += 3) {
    const ClassBits bits = s.table.classify(p[i], p[i + 1], p[i + 2]);
    if (bits == 0 || (rng() & 1u)) continue;
    const int c = __builtin_ctz(bits);
    std::copy_n(speckle[c], 3, p + i);
  }
  return s;
}

ColorTable dilateClasses(const ColorTable& table, int cells) {
  ColorTable out = table;
  // grow(c) only adds c, so growing one class after another is growing them at once.
  for (int step = 0; step < cells; ++step)
    for (int c = 0; c < kMaxClasses; ++c)
      (void)out.grow(c);
  return out;
}

}  // namespace ctab::bench

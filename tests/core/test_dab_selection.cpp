// The brush's pixel selection (issue 19): Connected dabs against a slow flood fill on
// random frames, Disc strokes against the distance to the segment, and the outline
// the editor draws against a side-by-side count. A dab at the ball's edge of a real
// sample frame takes the ball only.
#include <cmath>
#include <gtest/gtest.h>
#include <queue>
#include <random>
#include <optional>
#include <set>
#include <tuple>

#include "ctab/brush_sampling.h"
#include "ctab/image_io.h"
#include "ctab/pixel_mask.h"

namespace ctab::test {
namespace {

using PixelSet = std::set<std::pair<int, int>>;

// A frame of a few flat patches with noise: regions of similar colour that touch,
// so a fill has edges to stop at and gaps to leak through.
YcbcrImage patchyImage(std::mt19937& rng, int w, int h) {
  YcbcrImage image;
  image.width = w;
  image.height = h;
  image.pixels.resize(static_cast<std::size_t>(w) * h * 3);
  std::uniform_int_distribution<int> byte(0, 255), noise(-6, 6);
  std::uint8_t colours[4][3];
  for (auto& c : colours)
    for (auto& v : c) v = static_cast<std::uint8_t>(byte(rng));
  // Each pixel's patch: the nearest of a few random centres.
  std::uniform_int_distribution<int> cx(0, w - 1), cy(0, h - 1);
  std::vector<std::pair<int, int>> centres;
  for (int i = 0; i < 6; ++i) centres.push_back({cx(rng), cy(rng)});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < centres.size(); ++i)
        if (std::hypot(x - centres[i].first, y - centres[i].second) <
            std::hypot(x - centres[best].first, y - centres[best].second))
          best = i;
      std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * w + x) * 3];
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(std::clamp(colours[best % 4][c] + noise(rng), 0, 255));
    }
  return image;
}

PixelSet toSet(const PixelMask& mask) {
  PixelSet s;
  for (int y = mask.top(); y < mask.top() + mask.height(); ++y)
    for (int x = mask.left(); x < mask.left() + mask.width(); ++x)
      if (mask.contains(x, y)) s.insert({x, y});
  return s;
}

// The obvious definition: breadth-first from the pixel under the point, through
// 4-neighbours in the image whose centre lies within the radius and whose cell is
// within the tolerance of the seed's in every channel.
PixelSet slowDab(const ImageView& image, double x, double y, double radius, int tolerance) {
  PixelSet taken;
  const int sx = static_cast<int>(std::floor(x)), sy = static_cast<int>(std::floor(y));
  if (sx < 0 || sy < 0 || sx >= image.width || sy >= image.height) return taken;
  std::uint8_t seed[3];
  pixelAt(image, sx, sy, seed);
  auto eligible = [&](int px, int py) {
    if (px < 0 || py < 0 || px >= image.width || py >= image.height) return false;
    const bool inDisc = std::hypot(px + 0.5 - x, py + 0.5 - y) <= std::max(0.0, radius) ||
                        (px == sx && py == sy);
    if (!inDisc) return false;
    std::uint8_t p[3];
    pixelAt(image, px, py, p);
    for (int c = 0; c < 3; ++c)
      if (std::abs(p[c] / 4 - seed[c] / 4) > tolerance) return false;
    return true;
  };
  std::queue<std::pair<int, int>> todo;
  todo.push({sx, sy});
  taken.insert({sx, sy});
  while (!todo.empty()) {
    const auto [px, py] = todo.front();
    todo.pop();
    for (const auto& [nx, ny] : {std::pair{px + 1, py}, std::pair{px - 1, py},
                                 std::pair{px, py + 1}, std::pair{px, py - 1}})
      if (!taken.count({nx, ny}) && eligible(nx, ny)) {
        taken.insert({nx, ny});
        todo.push({nx, ny});
      }
  }
  return taken;
}

TEST(DabSelection, ConnectedDabsMatchASlowFloodFill) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int round = 0; round < 300; ++round) {
    const int w = 5 + static_cast<int>(rng() % 60), h = 5 + static_cast<int>(rng() % 45);
    const YcbcrImage image = patchyImage(rng, w, h);
    // Points beyond the edges too: a dab there is cut, or empty.
    const double x = -3 + unit(rng) * (w + 6), y = -3 + unit(rng) * (h + 6);
    const double radius = (rng() % 5 == 0) ? unit(rng) : std::floor(unit(rng) * 21);
    const int tolerance = static_cast<int>(rng() % 6);
    const PixelMask got =
        selectDab(image.view(), x, y, DabOptions{radius, tolerance, DabShape::Connected});
    const PixelSet expected = slowDab(image.view(), x, y, radius, tolerance);
    ASSERT_EQ(toSet(got), expected) << "round " << round << " at " << x << "," << y << " r "
                                    << radius << " tolerance " << tolerance;
    EXPECT_EQ(got.count(), expected.size());
  }
}

TEST(DabSelection, AConnectedStrokeIsOneDabPerPixelStep) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int round = 0; round < 100; ++round) {
    const int w = 10 + static_cast<int>(rng() % 40), h = 10 + static_cast<int>(rng() % 30);
    const YcbcrImage image = patchyImage(rng, w, h);
    const double x0 = unit(rng) * w, y0 = unit(rng) * h, x1 = unit(rng) * w, y1 = unit(rng) * h;
    const DabOptions options{std::floor(unit(rng) * 6), static_cast<int>(rng() % 4),
                             DabShape::Connected};
    const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0))));
    PixelSet expected;
    for (int s = 0; s <= steps; ++s) {
      const double t = steps ? double(s) / steps : 0.0;
      const PixelSet dab = slowDab(image.view(), x0 + t * (x1 - x0), y0 + t * (y1 - y0),
                                   options.radius, options.tolerance);
      expected.insert(dab.begin(), dab.end());
    }
    EXPECT_EQ(toSet(selectStroke(image.view(), x0, y0, x1, y1, options)), expected) << round;
  }
}

TEST(DabSelection, DiscStrokesTakeEveryPixelWithinTheRadius) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int round = 0; round < 100; ++round) {
    const YcbcrImage image = patchyImage(rng, 30, 20);
    const double x0 = unit(rng) * 30, y0 = unit(rng) * 20, x1 = unit(rng) * 30, y1 = unit(rng) * 20;
    const double r = 0.5 + unit(rng) * 6;
    const PixelSet got = toSet(selectStroke(image.view(), x0, y0, x1, y1, {r, 0, DabShape::Disc}));
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 30; ++x) {
        // The distance from the pixel centre to the segment, by dense sampling.
        double nearest = 1e9;
        for (int k = 0; k <= 4000; ++k) {
          const double t = k / 4000.0;
          nearest = std::min(nearest, std::hypot(x + 0.5 - (x0 + t * (x1 - x0)),
                                                 y + 0.5 - (y0 + t * (y1 - y0))));
        }
        if (nearest < r - 1e-2) {
          EXPECT_TRUE(got.count({x, y})) << round;
        }
        if (nearest > r + 1e-2) {
          EXPECT_FALSE(got.count({x, y})) << round;
        }
      }
  }
}

TEST(DabSelection, ToleranceAndShapeDecideHowFarADabReaches) {
  // Left half one colour, right half another 3 cells away in Cb.
  YcbcrImage image;
  image.width = 20;
  image.height = 10;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      const std::uint8_t px[3] = {100, static_cast<std::uint8_t>(x < 10 ? 80 : 92), 150};
      image.pixels.insert(image.pixels.end(), px, px + 3);
    }
  const double x = 8.5, y = 5.5;  // two pixels from the edge, radius 4 crosses it
  const auto within = [](const PixelMask& m, bool right) {
    for (int yy = m.top(); yy < m.top() + m.height(); ++yy)
      for (int xx = m.left(); xx < m.left() + m.width(); ++xx)
        if (m.contains(xx, yy) && (xx >= 10) == right) return true;
    return false;
  };
  const PixelMask tight = selectDab(image.view(), x, y, {4, 2, DabShape::Connected});
  EXPECT_TRUE(within(tight, false));
  EXPECT_FALSE(within(tight, true));
  EXPECT_EQ(coloursOf(image.view(), tight).size(), 1u);
  const PixelMask loose = selectDab(image.view(), x, y, {4, 3, DabShape::Connected});
  EXPECT_TRUE(within(loose, true));
  const PixelMask disc = selectDab(image.view(), x, y, {4, 0, DabShape::Disc});
  EXPECT_TRUE(within(disc, true));
  EXPECT_EQ(disc, loose);  // the same pixels: everything in the disc is similar enough
  EXPECT_EQ(coloursOf(image.view(), disc).size(), 2u);
  // Outside the image: nothing.
  EXPECT_TRUE(selectDab(image.view(), -2, 5, {4, 2, DabShape::Connected}).empty());
}

TEST(DabSelection, ADabAtTheBallsEdgeTakesTheBallNotTheField) {
  // scene_001's ball, by its ground truth (1 = orange): a dab centred on a ball pixel
  // next to the field, with the editor's default brush.
  const std::string dir = std::string(CTAB_SOURCE_DIR) + "/sample_images/";
  auto frame = loadImageFile(dir + "scene_001.png");
  auto truth = loadLabelImage(dir + "truth/scene_001.pgm");
  ASSERT_TRUE(frame.ok() && truth.ok());
  std::optional<std::pair<int, int>> edge;
  for (int y = 1; y < truth->height - 1 && !edge; ++y)
    for (int x = 1; x < truth->width - 1 && !edge; ++x)
      if (truth->at(x, y) == 1 && truth->at(x - 2, y) != 1 && truth->at(x + 2, y) == 1)
        edge = std::pair{x, y};
  ASSERT_TRUE(edge);
  const DabOptions defaults;
  const PixelMask connected =
      selectDab(frame->view, edge->first + 0.5, edge->second + 0.5, defaults);
  const PixelMask disc = selectDab(frame->view, edge->first + 0.5, edge->second + 0.5,
                                   {defaults.radius, 0, DabShape::Disc});
  // The field proper: green pixels with no ball pixel within two (the renderer blurs
  // the ball's rim, whose pixels the truth calls field but whose colours are the ball's).
  auto plainField = [&](int x, int y) {
    if (truth->at(x, y) != 32) return false;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx >= 0 && ny >= 0 && nx < truth->width && ny < truth->height &&
            truth->at(nx, ny) == 1)
          return false;
      }
    return true;
  };
  auto foreign = [&](const PixelMask& m) {
    int n = 0;
    for (const auto& [x, y] : toSet(m)) n += plainField(x, y);
    return n;
  };
  EXPECT_GT(foreign(disc), 0);  // the old dab took the field too
  EXPECT_EQ(foreign(connected), 0);
  EXPECT_GT(connected.count(), 3u);
}

TEST(DabSelection, TheSlicesReachIsWhatPaintingChangesAtThatLevel) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 40; ++round) {
    std::vector<Ycbcr> colours;
    for (int i = 0; i < 1 + round % 7; ++i)
      colours.push_back({static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                         static_cast<std::uint8_t>(byte(rng))});
    const int radius = round % 4;
    ColorTable table;
    table.paint(colours, radius, PaintOp::Add, 1);
    const int level = cellCoord(cellIndex(colours[0].y, 0, 0)).y + (round % 3) - 1;
    if (level < 0 || level >= kTableSide) continue;
    const PixelMask reach = sliceReach(colours, radius, level);
    for (int cb = 0; cb < kTableSide; ++cb)
      for (int cr = 0; cr < kTableSide; ++cr)
        ASSERT_EQ(reach.contains(cb, cr), table.cell(CellCoord{level, cb, cr}) != 0)
            << round << " at " << cb << "," << cr;
  }
}

TEST(PixelMask, OutlineRunsAlongEverySideBetweenInAndOut) {
  std::mt19937 rng(22);
  for (int round = 0; round < 200; ++round) {
    PixelMask mask(static_cast<int>(rng() % 5) - 2, static_cast<int>(rng() % 5), 1 + rng() % 12,
                   1 + rng() % 9);
    for (int y = mask.top(); y < mask.top() + mask.height(); ++y)
      for (int x = mask.left(); x < mask.left() + mask.width(); ++x)
        if (rng() % 3 == 0) mask.insert(x, y);
    // Each unit side between a set and an unset pixel, once.
    std::multiset<std::tuple<int, int, int, int>> expected, got;
    for (int y = mask.top() - 1; y <= mask.top() + mask.height(); ++y)
      for (int x = mask.left() - 1; x <= mask.left() + mask.width(); ++x) {
        if (mask.contains(x, y) != mask.contains(x, y + 1)) expected.insert({x, y + 1, x + 1, y + 1});
        if (mask.contains(x, y) != mask.contains(x + 1, y)) expected.insert({x + 1, y, x + 1, y + 1});
      }
    for (const MaskEdge& e : maskOutline(mask)) {
      ASSERT_TRUE(e.x0 == e.x1 || e.y0 == e.y1);
      for (int x = e.x0; x < e.x1; ++x) got.insert({x, e.y0, x + 1, e.y0});
      for (int y = e.y0; y < e.y1; ++y) got.insert({e.x0, y, e.x0, y + 1});
    }
    ASSERT_EQ(got, expected) << round;
  }
  PixelMask square(0, 0, 3, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) square.insert(x, y);
  EXPECT_EQ(maskOutline(square).size(), 4u);  // joined: one edge a side
}

TEST(PixelMask, UniteGrowsTheBoxAndKeepsBothSets) {
  PixelMask a(0, 0, 2, 2), b(5, 3, 2, 2);
  a.insert(1, 1);
  b.insert(5, 4);
  b.insert(6, 3);
  a.unite(b);
  EXPECT_EQ(a.count(), 3u);
  EXPECT_TRUE(a.contains(1, 1) && a.contains(5, 4) && a.contains(6, 3));
  EXPECT_FALSE(a.contains(0, 0));
  EXPECT_EQ(a.left(), 0);
  EXPECT_EQ(a.width(), 7);
  EXPECT_EQ(a.height(), 5);
  PixelMask empty;
  empty.unite(b);
  EXPECT_EQ(empty, b);
}

}  // namespace
}  // namespace ctab::test

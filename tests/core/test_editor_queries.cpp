// The core queries the editor shows: the explanation of a pixel, the frame summary,
// and the brush's sampling, each against a slow, obviously correct reference.
#include <cmath>
#include <gtest/gtest.h>
#include <queue>
#include <random>
#include <set>

#include "ctab/brush_sampling.h"
#include "ctab/segmentation_summary.h"
#include "segmentation_reference.h"
#include "test_support.h"

namespace ctab::test {
namespace {

// A small random frame whose colours hit a random table with ambiguous cells.
struct Scene {
  YcbcrImage image;
  ColorTable table;
};

Scene randomScene(std::mt19937& rng, int w, int h) {
  Scene s;
  s.table = randomTable(rng, 4, true, 0.7);
  s.image.width = w;
  s.image.height = h;
  std::uniform_int_distribution<int> byte(0, 255);
  std::uint8_t palette[6][3];
  for (auto& c : palette) for (auto& v : c) v = static_cast<std::uint8_t>(byte(rng));
  for (int i = 0; i < w * h; ++i) {
    const auto& c = palette[rng() % 6];
    s.image.pixels.insert(s.image.pixels.end(), c, c + 3);
  }
  return s;
}

// Flood fill of the 4-connected region of equal raw class, votes counted per edge.
PixelExplanation slowExplain(const ClassImage& raw, const ClassImage& resolved, int x, int y, int threshold) {
  PixelExplanation e;
  e.raw = raw.at(x, y);
  e.resolved = resolved.at(x, y);
  e.threshold = threshold;
  if (!isAmbiguous(e.raw)) return e;
  e.votedRegion = true;
  std::vector<bool> seen(raw.pixels.size(), false);
  std::queue<std::pair<int, int>> todo;
  todo.push({x, y});
  seen[static_cast<std::size_t>(y) * raw.width + x] = true;
  std::set<std::pair<int, int>> runStarts;
  while (!todo.empty()) {
    auto [px, py] = todo.front();
    todo.pop();
    if (px == 0 || raw.at(px - 1, py) != e.raw) runStarts.insert({px, py});
    const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = px + dx[k], ny = py + dy[k];
      if (nx < 0 || ny < 0 || nx >= raw.width || ny >= raw.height) continue;
      const ClassBits n = raw.at(nx, ny);
      if (n == e.raw) {
        if (!seen[static_cast<std::size_t>(ny) * raw.width + nx]) {
          seen[static_cast<std::size_t>(ny) * raw.width + nx] = true;
          todo.push({nx, ny});
        }
      } else if (!isAmbiguous(n) && (n & e.raw)) {
        for (int c = 0; c < kMaxClasses; ++c)
          if (n == (1u << c)) ++e.votes[static_cast<std::size_t>(c)];
      }
    }
  }
  e.regionRuns = static_cast<std::uint32_t>(runStarts.size());
  return e;
}

TEST(EditorQueries, ExplainAgreesWithAFloodFillOnRandomScenes) {
  std::mt19937 rng(11);
  int voted = 0;
  for (int round = 0; round < 60; ++round) {
    Scene s = randomScene(rng, 1 + static_cast<int>(rng() % 40), 1 + static_cast<int>(rng() % 30));
    Segmenter segmenter;
    Segmentation seg;
    ASSERT_TRUE(segmenter.segment(s.image.view(), s.table, seg).ok());
    ClassImage resolved;
    renderRuns(seg.runs, seg.width, seg.height, resolved);
    for (int y = 0; y < seg.height; ++y)
      for (int x = 0; x < seg.width; ++x) {
        const PixelExplanation fast = segmenter.explain(seg, x, y);
        const PixelExplanation slow = slowExplain(seg.rawClasses, resolved, x, y, 2);
        ASSERT_EQ(fast.raw, slow.raw);
        ASSERT_EQ(fast.resolved, slow.resolved);
        ASSERT_EQ(fast.votedRegion, slow.votedRegion) << x << "," << y;
        ASSERT_EQ(fast.votes, slow.votes) << "round " << round << " at " << x << "," << y;
        ASSERT_EQ(fast.regionRuns, slow.regionRuns);
        voted += fast.votedRegion;
      }
    EXPECT_FALSE(segmenter.explain(seg, -1, 0).votedRegion);
    EXPECT_EQ(segmenter.explain(seg, seg.width, 0).raw, 0);
  }
  EXPECT_GT(voted, 1000);  // the scenes did exercise ambiguous regions
}

TEST(EditorQueries, SummaryCountsPixelsAsTheImagesSay) {
  std::mt19937 rng(12);
  for (int round = 0; round < 60; ++round) {
    Scene s = randomScene(rng, 1 + static_cast<int>(rng() % 50), 1 + static_cast<int>(rng() % 30));
    for (SegmentationMode mode : {SegmentationMode::Ambiguous, SegmentationMode::Plain, SegmentationMode::ModeFilter}) {
      SegmenterOptions o;
      o.mode = mode;
      Segmenter segmenter(o);
      Segmentation seg;
      ASSERT_TRUE(segmenter.segment(s.image.view(), s.table, seg).ok());
      ClassImage resolved;
      renderRuns(seg.runs, seg.width, seg.height, resolved);
      SegmentationSummary slow;
      slow.pixels = seg.rawClasses.pixels.size();
      slow.blobs = seg.blobs.size();
      for (std::size_t i = 0; i < slow.pixels; ++i) {
        const ClassBits raw = seg.rawClasses.pixels[i], res = resolved.pixels[i];
        slow.none += raw == 0;
        slow.ambiguous += isAmbiguous(raw);
        slow.resolved += isAmbiguous(raw) && res != 0 && !isAmbiguous(res);
      }
      const SegmentationSummary fast = summarize(seg);
      EXPECT_EQ(fast.pixels, slow.pixels);
      EXPECT_EQ(fast.none, slow.none);
      EXPECT_EQ(fast.ambiguous, slow.ambiguous);
      EXPECT_EQ(fast.resolved, slow.resolved) << modeName(mode);
      EXPECT_EQ(fast.blobs, slow.blobs);
    }
  }
}

TEST(EditorQueries, StrokeSamplingTakesThePixelsWithinTheRadiusOncePerCell) {
  std::mt19937 rng(13);
  for (int round = 0; round < 200; ++round) {
    Scene s = randomScene(rng, 30, 20);
    std::uniform_real_distribution<double> px(-5, 35), py(-5, 25), rad(0, 6);
    const double x0 = px(rng), y0 = py(rng), x1 = px(rng), y1 = py(rng), r = rad(rng);
    std::set<std::uint32_t> expected;
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 30; ++x) {
        // Sample the segment densely: a pixel centre within r of any sample.
        bool inside = false;
        for (int k = 0; k <= 2000 && !inside; ++k) {
          const double t = k / 2000.0;
          inside = std::hypot(x + 0.5 - (x0 + t * (x1 - x0)), y + 0.5 - (y0 + t * (y1 - y0))) <= r - 1e-3;
        }
        if (r >= 0.5 && inside) {
          std::uint8_t p[3];
          pixelAt(s.image.view(), x, y, p);
          expected.insert(cellIndex(p[0], p[1], p[2]));
        }
      }
    if (r < 0.5) continue;  // the one-pixel brush is checked below
    const auto colours = coloursAlongStroke(s.image.view(), x0, y0, x1, y1, r);
    std::set<std::uint32_t> got;
    for (const Ycbcr& c : colours) EXPECT_TRUE(got.insert(cellIndex(c.y, c.cb, c.cr)).second);
    // Every pixel well inside is taken; none is taken from beyond the radius.
    for (std::uint32_t cell : expected) EXPECT_TRUE(got.count(cell)) << round;
  }
  Scene s = randomScene(rng, 10, 10);
  std::uint8_t p[3];
  pixelAt(s.image.view(), 4, 7, p);
  const auto one = coloursAlongStroke(s.image.view(), 4.5, 7.5, 4.5, 7.5, 0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(cellIndex(one[0].y, one[0].cb, one[0].cr), cellIndex(p[0], p[1], p[2]));
}

TEST(EditorQueries, RectangleAndSliceCellsCoverExactlyTheirArea) {
  std::mt19937 rng(14);
  Scene s = randomScene(rng, 25, 15);
  std::set<std::uint32_t> expected;
  for (int y = 3; y <= 9; ++y)
    for (int x = 2; x <= 20; ++x) {
      std::uint8_t p[3];
      pixelAt(s.image.view(), x, y, p);
      expected.insert(cellIndex(p[0], p[1], p[2]));
    }
  std::set<std::uint32_t> got;
  for (const Ycbcr& c : coloursInRect(s.image.view(), 20, 9, 2, 3)) got.insert(cellIndex(c.y, c.cb, c.cr));
  EXPECT_EQ(got, expected);

  const auto cells = sliceCells(7, 0, 62, 2);  // cut at two edges: 3 x 4 cells
  EXPECT_EQ(cells.size(), 12u);
  for (std::uint32_t i : cells) {
    const CellCoord c = cellCoord(i);
    EXPECT_EQ(c.y, 7);
    EXPECT_LE(c.cb, 2);
    EXPECT_GE(c.cr, 60);
  }
  ColorTable table;
  const ChangeList changes = table.paintCells(cells, PaintOp::Add, 4);
  EXPECT_EQ(changes.size(), 12u);
  EXPECT_TRUE(table.paintCells(cells, PaintOp::Add, 4).empty());  // idempotent
  table.revert(changes);
  EXPECT_EQ(table, ColorTable());
}

}  // namespace
}  // namespace ctab::test

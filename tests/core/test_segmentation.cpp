#include <gtest/gtest.h>
#include <random>

#include "ctab/segmentation.h"

#include "segmentation_reference.h"
#include "test_support.h"

namespace ctab {
namespace {

constexpr ClassBits O = 1, Y = 2, S = 4, R = 8;  // orange, yellow, skyblue, red
constexpr ClassBits RO = R | O;

// A table where colour (Y = 4k, 0, 0) has class k's set from `classes`, and an image
// built from a picture of such indices: tests write scenes as class sets directly.
struct ClassScene {
  ColorTable table;
  YcbcrImage image;
};

ClassScene sceneOf(const std::vector<std::vector<ClassBits>>& rows) {
  ClassScene s;
  s.image.height = static_cast<int>(rows.size());
  s.image.width = static_cast<int>(rows[0].size());
  std::vector<ClassBits> palette;
  for (const auto& row : rows)
    for (ClassBits v : row) {
      const auto k = std::find(palette.begin(), palette.end(), v) - palette.begin();
      if (k == static_cast<long>(palette.size())) palette.push_back(v);
      s.image.pixels.push_back(static_cast<std::uint8_t>(4 * k));
      s.image.pixels.push_back(0);
      s.image.pixels.push_back(0);
    }
  for (std::size_t k = 0; k < palette.size(); ++k)
    s.table.setCell(cellIndex(static_cast<std::uint8_t>(4 * k), 0, 0), palette[k]);
  return s;
}

Segmentation run(const ClassScene& s, SegmenterOptions options = {}) {
  Segmenter segmenter(options);
  Segmentation seg;
  EXPECT_TRUE(segmenter.segment(s.image.view(), s.table, seg).ok());
  return seg;
}

ClassImage resolvedImage(const Segmentation& seg) {
  ClassImage img;
  renderRuns(seg.runs, seg.width, seg.height, img);
  return img;
}

TEST(Segmentation, AmbiguousRegionTakesTheMajorityOfItsPerimeter) {
  // A red|orange ball: three orange neighbours, one red.
  const auto s = sceneOf({{0, O, O, 0},  //
                          {O, RO, RO, R},
                          {0, 0, 0, 0}});
  const ClassImage img = resolvedImage(run(s));
  EXPECT_EQ(img.at(1, 1), O);
  EXPECT_EQ(img.at(2, 1), O);
}

TEST(Segmentation, ResolutionNeedsMoreVotesThanTheThreshold) {
  // Exactly 2 orange votes: with threshold 2 the region is deleted, with 1 it resolves.
  const auto s = sceneOf({{0, O, 0},  //
                          {O, RO, 0}});
  EXPECT_EQ(resolvedImage(run(s)).at(1, 1), 0);
  SegmenterOptions lenient;
  lenient.threshold = 1;
  EXPECT_EQ(resolvedImage(run(s, lenient)).at(1, 1), O);
}

TEST(Segmentation, VotesCountEdgesAndTiesGoToTheLowestBit) {
  // Each pixel of the region has 1 orange and 1 red edge per row: a 3-3 tie -> orange.
  const auto s = sceneOf({{O, RO, R},  //
                          {O, RO, R},
                          {O, RO, R}});
  const ClassImage img = resolvedImage(run(s));
  for (int y = 0; y < 3; ++y)
    EXPECT_EQ(img.at(1, y), O) << y;
}

TEST(Segmentation, DifferentAmbiguousSetsNeverMerge) {
  // RO touches O on two edges; ROY (red|orange|yellow) beside it is its own region with
  // only yellow votes, and RO does not collect through it.
  const ClassBits ROY = R | O | Y;
  const auto s = sceneOf({{O, RO, ROY, Y},  //
                          {O, RO, ROY, Y},
                          {0, 0, Y, 0}});
  const ClassImage img = resolvedImage(run(s));
  EXPECT_EQ(img.at(1, 0), 0);  // 2 votes only
  EXPECT_EQ(img.at(2, 0), Y);  // 3 votes
}

TEST(Segmentation, BlobsHaveAreaBoxCentroidAndRuns) {
  const auto s = sceneOf({{0, O, O, 0, S},  //
                          {0, O, 0, 0, S},
                          {O, O, O, 0, 0}});
  const Segmentation seg = run(s);
  ASSERT_EQ(seg.blobs.size(), 2u);
  const Blob& ball = seg.blobs[0];
  EXPECT_EQ(ball.cls, O);
  EXPECT_EQ(ball.area, 6u);
  EXPECT_EQ(ball.runs, 3u);
  EXPECT_EQ(std::tie(ball.x0, ball.y0, ball.x1, ball.y1), std::make_tuple(0, 0, 2, 2));
  EXPECT_DOUBLE_EQ(ball.cx, (1 + 2 + 1 + 0 + 1 + 2) / 6.0);
  EXPECT_DOUBLE_EQ(ball.cy, (0 + 0 + 1 + 2 + 2 + 2) / 6.0);
  EXPECT_EQ(seg.blobs[1].cls, S);
}

TEST(Segmentation, PlainModeKeepsAmbiguousClassesAndModeFilterLooksAt3x3) {
  const auto s = sceneOf({{O, RO, 0},  //
                          {0, RO, 0},
                          {0, R, R}});
  SegmenterOptions plain;
  plain.mode = SegmentationMode::Plain;
  const Segmentation p = run(s, plain);
  EXPECT_EQ(resolvedImage(p).at(1, 1), RO);
  SegmenterOptions mode;
  mode.mode = SegmentationMode::ModeFilter;
  const ClassImage m = resolvedImage(run(s, mode));
  EXPECT_EQ(m.at(1, 0), O);  // neighbours: 1 orange, 0 red
  EXPECT_EQ(m.at(1, 1), R);  // neighbours: 1 orange, 2 red
}

TEST(Segmentation, EightConnectivityJoinsDiagonalsAndMinAreaDrops) {
  const auto s = sceneOf({{O, 0, 0},  //
                          {0, O, 0},
                          {0, 0, Y}});
  EXPECT_EQ(run(s).blobs.size(), 3u);
  SegmenterOptions eight;
  eight.connectivity = 8;
  const Segmentation e = run(s, eight);
  ASSERT_EQ(e.blobs.size(), 2u);
  EXPECT_EQ(e.blobs[0].area, 2u);
  SegmenterOptions big;
  big.minArea = 2;
  big.connectivity = 8;
  EXPECT_EQ(run(s, big).blobs.size(), 1u);
}

TEST(Segmentation, RejectsInvalidViewsAndOptions) {
  Segmenter segmenter;
  Segmentation seg;
  const std::uint8_t pixels[12] = {};
  EXPECT_FALSE(segmenter.segment({PixelFormat::Yuyv422, pixels, 3, 1, 6}, ColorTable(), seg).ok());
  EXPECT_FALSE(segmenter.segment({PixelFormat::Ycbcr444, pixels, 4, 1, 6}, ColorTable(), seg).ok());
  EXPECT_FALSE(
      segmenter.segment({PixelFormat::Ycbcr444, nullptr, 1, 1, 3}, ColorTable(), seg).ok());
  SegmenterOptions bad;
  bad.connectivity = 6;
  EXPECT_FALSE(segmenter.setOptions(bad).ok());
  bad = {};
  bad.minArea = 0;
  EXPECT_FALSE(segmenter.setOptions(bad).ok());
}

// --- Property tests: fast pipeline == pixel-level reference on random scenes ---

struct RandomScene {
  ColorTable table;
  std::vector<std::uint8_t> bytes;
  ImageView view;
};

// A few palette colours with random (often ambiguous) classes, painted as rectangles
// over a background, with single-pixel noise: regions of every size, touching the
// border, ties, whole-image regions.
RandomScene randomScene(std::mt19937& rng, PixelFormat format) {
  std::uniform_int_distribution<int> sizeW(1, 48), sizeH(1, 24), byte(0, 255), small(0, 99);
  RandomScene s;
  int w = sizeW(rng);
  const int h = sizeH(rng);
  if (format == PixelFormat::Yuyv422 && w % 2) ++w;
  const int paletteSize = 1 + small(rng) % 6;
  std::vector<std::array<std::uint8_t, 3>> palette;
  const ClassBits sets[] = {0, O, Y, S, R, RO, O | Y, R | O | Y, S | R, 0x80, 0xC1};
  for (int k = 0; k < paletteSize; ++k) {
    std::array<std::uint8_t, 3> c{static_cast<std::uint8_t>(byte(rng)),
                                  static_cast<std::uint8_t>(byte(rng)),
                                  static_cast<std::uint8_t>(byte(rng))};
    palette.push_back(c);
    s.table.setCell(cellIndex(c[0], c[1], c[2]),
                    sets[static_cast<std::size_t>(small(rng)) % std::size(sets)]);
  }
  // For YUYV, pairs share chroma: colours are (Y, Cb, Cr) with chroma per pair.
  std::vector<int> index(static_cast<std::size_t>(w) * h, 0);
  const int rects = small(rng) % 8;
  for (int r = 0; r < rects; ++r) {
    const int x0 = small(rng) % w, y0 = small(rng) % h;
    const int x1 = std::min(w, x0 + 1 + small(rng) % w), y1 = std::min(h, y0 + 1 + small(rng) % h);
    const int k = small(rng) % paletteSize;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        index[static_cast<std::size_t>(y) * w + x] = k;
  }
  const int noise = small(rng) % 30;
  for (auto& k : index)
    if (small(rng) < noise) k = small(rng) % paletteSize;
  if (format == PixelFormat::Yuyv422)  // chroma per pair: the pair takes its left colour's
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; x += 2)
        if (small(rng) < 50)
          index[static_cast<std::size_t>(y) * w + x + 1] =
              index[static_cast<std::size_t>(y) * w + x];
  const int stride = rowBytes(format, w) + small(rng) % 5;  // padded rows too
  s.bytes.assign(static_cast<std::size_t>(stride) * h, 0xEE);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto& c = palette[static_cast<std::size_t>(index[static_cast<std::size_t>(y) * w + x])];
      std::uint8_t* row = &s.bytes[static_cast<std::size_t>(y) * stride];
      switch (format) {
        case PixelFormat::Ycbcr444:
          std::copy(c.begin(), c.end(), row + 3 * x);
          break;
        case PixelFormat::Yuyv422:
          row[2 * x] = c[0];
          if (x % 2 == 0) {
            row[2 * x + 1] = c[1];
            row[2 * x + 3] = c[2];
          }
          break;
        case PixelFormat::YuyvMacroPixel:
          row[4 * x] = c[0];
          row[4 * x + 1] = c[1];
          row[4 * x + 2] = static_cast<std::uint8_t>(byte(rng));  // Y1: ignored
          row[4 * x + 3] = c[2];
          break;
      }
    }
  s.view = {format, s.bytes.data(), w, h, stride};
  return s;
}

void expectBlobsEqual(const std::vector<Blob>& got, const std::vector<Blob>& want,
                      const std::string& context) {
  ASSERT_EQ(got.size(), want.size()) << context;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const Blob &g = got[i], &e = want[i];
    EXPECT_EQ(g.cls, e.cls) << context << " blob " << i;
    EXPECT_EQ(g.area, e.area) << context << " blob " << i;
    EXPECT_EQ(std::tie(g.x0, g.y0, g.x1, g.y1), std::tie(e.x0, e.y0, e.x1, e.y1)) << context;
    EXPECT_EQ(g.cx, e.cx) << context << " blob " << i;
    EXPECT_EQ(g.cy, e.cy) << context << " blob " << i;
    EXPECT_EQ(g.runs, e.runs) << context << " blob " << i;
  }
}

// The property tests take the modes in turn.
constexpr SegmentationMode kAllModes[] = {SegmentationMode::Ambiguous, SegmentationMode::Plain,
                                          SegmentationMode::ModeFilter};

TEST(SegmentationProperty, EqualsThePixelReferenceOnThousandsOfRandomScenes) {
  std::mt19937 rng(2007);
  const PixelFormat formats[] = {PixelFormat::Ycbcr444, PixelFormat::Yuyv422,
                                 PixelFormat::YuyvMacroPixel};
  Segmentation seg;  // reused, as a camera loop would
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const PixelFormat format = formats[trial % 3];
    const RandomScene scene = randomScene(rng, format);
    SegmenterOptions options;
    options.mode = kAllModes[(trial / 3) % 3];
    options.threshold = static_cast<int>(rng() % 4);
    options.connectivity = rng() % 2 ? 4 : 8;
    options.minArea = 1 + static_cast<int>(rng() % 3);
    const auto expected = test::referenceSegment(scene.view, scene.table, options);
    for (KernelChoice kernels : {KernelChoice::Portable, KernelChoice::Best}) {
      options.kernels = kernels;
      Segmenter segmenter(options);
      ASSERT_TRUE(segmenter.segment(scene.view, scene.table, seg).ok());
      const std::string context = "trial " + std::to_string(trial) + " " + modeName(options.mode) +
                                  " " + formatName(format) + " " + kernelName(kernels);
      ASSERT_EQ(seg.rawClasses, expected.raw) << context;
      ClassImage rawFromRuns;
      renderRuns(seg.rawRuns, seg.width, seg.height, rawFromRuns);
      ASSERT_EQ(rawFromRuns, expected.raw) << context;
      ASSERT_EQ(resolvedImage(seg), expected.resolved) << context;
      expectBlobsEqual(seg.blobs, expected.blobs, context);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6000);
}

// Speckle, as issue 10 met it: areas of single classes in which pixels at random
// take a neighbouring colour whose cell is ambiguous (the class with another),
// single pixels and short runs of it, so that ambiguous runs touch unambiguous ones
// on every side and regions of one or two pixels abound.
RandomScene speckleScene(std::mt19937& rng, int maxWidth = 64, int maxHeight = 48,
                         bool solidBlocks = false) {
  std::uniform_int_distribution<int> sizeW(1, maxWidth), sizeH(1, maxHeight), small(0, 99);
  RandomScene s;
  const int w = sizeW(rng), h = sizeH(rng);
  const ClassBits singles[] = {O, Y, S, R, 0x10, 0x20};
  const int classes = 2 + small(rng) % 5;
  // Colour k: class k alone; colour classes + k: class k with the next one.
  std::vector<std::array<std::uint8_t, 3>> palette;
  for (int k = 0; k < 2 * classes + 1; ++k) {
    palette.push_back(
        {static_cast<std::uint8_t>(16 + 8 * k), 128, static_cast<std::uint8_t>(64 + 4 * k)});
    ClassBits bits = 0;
    if (k < classes)
      bits = singles[k];
    else if (k < 2 * classes)
      bits = static_cast<ClassBits>(singles[k - classes] | singles[(k - classes + 1) % classes]);
    s.table.setCell(cellIndex(palette.back()[0], palette.back()[1], palette.back()[2]), bits);
  }
  const int none = 2 * classes;              // the last colour: none
  const int speckle = 20 + small(rng) % 60;  // percent of class pixels made ambiguous
  int blockW = 1 + small(rng) % 12;
  const int blockH = 1 + small(rng) % 8;
  if (solidBlocks) blockW += small(rng) * 2;  // up to ~200 pixels: runs longer than a window
  s.bytes.resize(static_cast<std::size_t>(w) * h * 3);
  std::vector<int> blockClass(static_cast<std::size_t>((w / blockW + 1) * (h / blockH + 1)));
  for (int& c : blockClass)
    c = small(rng) < 15 ? none : small(rng) % classes;
  // With solid blocks, some blocks keep their class unspeckled (long runs in dense rows).
  std::vector<bool> speckled(blockClass.size(), true);
  if (solidBlocks)
    for (std::size_t b = 0; b < speckled.size(); ++b)
      speckled[b] = small(rng) < 60;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto block = static_cast<std::size_t>((y / blockH) * (w / blockW + 1) + x / blockW);
      int k = blockClass[block];
      if (k != none && speckled[block] && small(rng) < speckle) k += classes;
      const auto& c = palette[static_cast<std::size_t>(k)];
      std::copy(c.begin(), c.end(), &s.bytes[(static_cast<std::size_t>(y) * w + x) * 3]);
    }
  s.view = {PixelFormat::Ycbcr444, s.bytes.data(), w, h, w * 3};
  return s;
}

TEST(SegmentationProperty, EqualsThePixelReferenceOnSpeckle) {
  std::mt19937 rng(2010);
  Segmentation seg;
  int ambiguousRuns = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const RandomScene scene = speckleScene(rng);
    SegmenterOptions options;
    options.mode = kAllModes[trial % 3];
    options.threshold = static_cast<int>(rng() % 4);
    options.connectivity = rng() % 2 ? 4 : 8;
    options.minArea = 1 + static_cast<int>(rng() % 2);
    const auto expected = test::referenceSegment(scene.view, scene.table, options);
    Segmenter segmenter(options);
    ASSERT_TRUE(segmenter.segment(scene.view, scene.table, seg).ok());
    const std::string context =
        "speckle trial " + std::to_string(trial) + " " + modeName(options.mode);
    ASSERT_EQ(seg.rawClasses, expected.raw) << context;
    ASSERT_EQ(resolvedImage(seg), expected.resolved) << context;
    expectBlobsEqual(seg.blobs, expected.blobs, context);
    for (const ctab::Run& r : seg.rawRuns.runs)
      ambiguousRuns += isAmbiguous(r.cls);
  }
  EXPECT_GT(ambiguousRuns, 100000);  // the scenes are speckled indeed
}

// Wide speckle with solid stretches: rows that the x86 sweep takes pixel-wise span
// several 64-pixel words and hold runs longer than its 56-pixel window, beside rows it
// walks, in every combination.
TEST(SegmentationProperty, EqualsThePixelReferenceOnWideSpeckle) {
  std::mt19937 rng(2016);
  Segmentation seg;
  int longRuns = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const RandomScene scene = speckleScene(rng, 400, 40, true);
    SegmenterOptions options;
    options.mode = kAllModes[trial % 3];
    options.threshold = static_cast<int>(rng() % 4);
    options.connectivity = trial % 4 == 3 ? 8 : 4;
    const auto expected = test::referenceSegment(scene.view, scene.table, options);
    for (KernelChoice kernels : {KernelChoice::Portable, KernelChoice::Best}) {
      options.kernels = kernels;
      Segmenter segmenter(options);
      ASSERT_TRUE(segmenter.segment(scene.view, scene.table, seg).ok());
      const std::string context = "wide speckle trial " + std::to_string(trial) + " " +
                                  modeName(options.mode) + " " + kernelName(kernels);
      ASSERT_EQ(resolvedImage(seg), expected.resolved) << context;
      expectBlobsEqual(seg.blobs, expected.blobs, context);
    }
    for (const ctab::Run& r : seg.runs.runs)
      longRuns += r.length() > 56;
  }
  EXPECT_GT(longRuns, 1000);  // runs longer than one window are common
}

TEST(SegmentationProperty, SuccessiveEqualRunsAreAlwaysJoined) {
  std::mt19937 rng(99);
  Segmentation seg;
  Segmenter segmenter;
  for (int trial = 0; trial < 300; ++trial) {
    const RandomScene scene = randomScene(rng, PixelFormat::Ycbcr444);
    ASSERT_TRUE(segmenter.segment(scene.view, scene.table, seg).ok());
    for (std::size_t i = 1; i < seg.runs.runs.size(); ++i) {
      const ctab::Run &a = seg.runs.runs[i - 1], &b = seg.runs.runs[i];
      if (a.y == b.y) {
        EXPECT_LE(a.x1, b.x0);
        EXPECT_FALSE(a.x1 == b.x0 && a.cls == b.cls) << "trial " << trial;
      }
    }
  }
}

TEST(SegmentationProperty, AWarmedUpSegmenterKeepsItsBuffers) {
  std::mt19937 rng(5);
  RandomScene scene = randomScene(rng, PixelFormat::Ycbcr444);
  Segmenter segmenter;
  Segmentation seg;
  ASSERT_TRUE(segmenter.segment(scene.view, scene.table, seg).ok());
  ASSERT_TRUE(segmenter.segment(scene.view, scene.table, seg).ok());
  const auto* raw = seg.rawClasses.pixels.data();
  const auto* runs = seg.rawRuns.runs.data();
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(segmenter.segment(scene.view, scene.table, seg).ok());
  EXPECT_EQ(seg.rawClasses.pixels.data(), raw);
  EXPECT_EQ(seg.rawRuns.runs.data(), runs);
}

}  // namespace
}  // namespace ctab

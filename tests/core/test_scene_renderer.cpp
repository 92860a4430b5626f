#include <gtest/gtest.h>

#include "ctab/image_io.h"
#include "ctab/scene_renderer.h"

#include "test_support.h"

namespace ctab {
namespace {

constexpr ClassBits kOrange = 1, kYellow = 2, kSkyblue = 4, kGreen = 32, kWhite = 64;

int count(const ClassImage& img, ClassBits v) {
  return static_cast<int>(std::count(img.pixels.begin(), img.pixels.end(), v));
}

TEST(SceneRenderer, TheSameSeedGivesTheSameFrame) {
  SceneParams p;
  p.seed = 42;
  const RenderedScene a = renderScene(p), b = renderScene(p);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.truth, b.truth);
  p.seed = 43;
  EXPECT_NE(renderScene(p).image.pixels, a.image.pixels);
}

TEST(SceneRenderer, TruthHoldsTheSceneObjects) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SceneParams p;
    p.seed = seed;
    const RenderedScene s = renderScene(p);
    ASSERT_EQ(s.image.width, 320);
    ASSERT_EQ(s.truth.height, 240);
    EXPECT_GT(count(s.truth, kOrange), 60) << "seed " << seed;  // the ball
    EXPECT_GT(count(s.truth, kGreen), 320 * 240 / 3) << "seed " << seed;
    EXPECT_GT(count(s.truth, kWhite), 1000) << "seed " << seed;
    EXPECT_GT(count(s.truth, kYellow) + count(s.truth, kSkyblue), 300) << "seed " << seed;
    for (ClassBits v : s.truth.pixels)
      ASSERT_FALSE(isAmbiguous(v));
  }
}

TEST(SceneRenderer, TheBallHasAHighlightAndAShadedSide) {
  SceneParams p;
  p.seed = 3;
  p.noise = 0;
  const RenderedScene s = renderScene(p);
  int darkest = 255, brightest = 0;
  for (std::size_t i = 0; i < s.truth.pixels.size(); ++i)
    if (s.truth.pixels[i] == kOrange) {
      darkest = std::min<int>(darkest, s.image.pixels[3 * i]);
      brightest = std::max<int>(brightest, s.image.pixels[3 * i]);
    }
  EXPECT_GT(brightest, 190);  // the highlight is near white
  EXPECT_LT(darkest, 90);     // the side away from the light
}

TEST(SceneRenderer, VignettingMakesCornersDarkerAndBluer) {
  SceneParams p;
  p.seed = 7;
  p.noise = 0;
  p.unevenLight = 0;
  p.vignetting = 0;
  const RenderedScene flat = renderScene(p);
  p.vignetting = 1;
  const RenderedScene vignetted = renderScene(p);
  const std::size_t corner = (239 * 320 + 319) * 3, centre = (120 * 320 + 160) * 3;
  EXPECT_LT(vignetted.image.pixels[corner], flat.image.pixels[corner]);          // Y
  EXPECT_GT(vignetted.image.pixels[corner + 1], flat.image.pixels[corner + 1]);  // Cb
  EXPECT_NEAR(vignetted.image.pixels[centre], flat.image.pixels[centre], 1);
}

TEST(SceneRenderer, RollingShutterSkewsImageAndTruthAlike) {
  SceneParams p;
  p.seed = 5;
  const RenderedScene straight = renderScene(p);
  p.rollingShutter = 16;
  const RenderedScene skewed = renderScene(p);
  EXPECT_EQ(skewed.truth.at(100, 0), straight.truth.at(100, 0));  // top row: no shift
  for (int x = 20; x < 300; ++x)
    ASSERT_EQ(skewed.truth.at(x, 239), straight.truth.at(x - 16, 239));
}

// The committed sample images are what the renderer makes with the parameters in
// sample_images/README.md: a changed renderer must regenerate them.
TEST(SceneRenderer, SampleImagesAreReproducible) {
  const std::string dir = std::string(CTAB_SOURCE_DIR) + "/sample_images";
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SceneParams p;
    p.seed = seed;
    if (seed == 5) p.rollingShutter = 16;
    const RenderedScene s = renderScene(p);
    char stem[32];
    std::snprintf(stem, sizeof stem, "scene_%03llu", static_cast<unsigned long long>(seed));
    auto truth = loadLabelImage(dir + "/truth/" + stem + ".pgm");
    ASSERT_TRUE(truth.ok()) << truth.error().message;
    EXPECT_EQ(truth.value(), s.truth) << stem;
    auto image = loadImageFile(dir + "/" + stem + ".png");
    ASSERT_TRUE(image.ok()) << image.error().message;
    const auto want = toRgb(s.image.view());
    const auto got = toRgb(image->view);  // the PNG's RGB, through the spec's equations
    ASSERT_EQ(got.size(), want.size());
    int off = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
      off += std::abs(got[i] - want[i]) > 2;
    EXPECT_EQ(off, 0) << stem << ": pixels differ from a fresh render";
  }
}

}  // namespace
}  // namespace ctab

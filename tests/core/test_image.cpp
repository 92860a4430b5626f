#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "ctab/image.h"
#include "ctab/image_io.h"

#include "test_support.h"

namespace ctab {
namespace {

TEST(Image, RgbToYcbcrIsTheSpecsEquationRoundedToNearest) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200000; ++i) {
    const int r = static_cast<int>(rng() % 256), g = static_cast<int>(rng() % 256),
              b = static_cast<int>(rng() % 256);
    const long double want[3] = {0.299L * r + 0.587L * g + 0.114L * b,
                                 128 - 0.168736L * r - 0.331264L * g + 0.5L * b,
                                 128 + 0.5L * r - 0.418688L * g - 0.081312L * b};
    std::uint8_t got[3];
    rgbToYcbcr(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
               static_cast<std::uint8_t>(b), got);
    for (int k = 0; k < 3; ++k) {
      const long double clamped = std::min<long double>(255, std::max<long double>(0, want[k]));
      ASSERT_LE(std::fabs(static_cast<long double>(got[k]) - clamped), 0.5L + 1e-9L)
          << r << " " << g << " " << b << " channel " << k;
    }
  }
  std::uint8_t p[3];
  rgbToYcbcr(255, 255, 255, p);
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 128);
  EXPECT_EQ(p[2], 128);
  rgbToYcbcr(0, 0, 255, p);  // Cb = 128 + 127.5 = 255.5 -> 256 -> clamped to 255
  EXPECT_EQ(p[1], 255);
}

TEST(Image, PixelAtReadsEachFormat) {
  const std::uint8_t yuyv[8] = {10, 20, 30, 40, 50, 60, 70, 80};
  std::uint8_t p[3];
  pixelAt({PixelFormat::Yuyv422, yuyv, 4, 1, 8}, 1, 0, p);
  EXPECT_EQ(std::vector<int>(p, p + 3), (std::vector<int>{30, 20, 40}));
  pixelAt({PixelFormat::Yuyv422, yuyv, 4, 1, 8}, 2, 0, p);
  EXPECT_EQ(std::vector<int>(p, p + 3), (std::vector<int>{50, 60, 80}));
  pixelAt({PixelFormat::YuyvMacroPixel, yuyv, 2, 1, 8}, 1, 0, p);
  EXPECT_EQ(std::vector<int>(p, p + 3), (std::vector<int>{50, 60, 80}));
}

TEST(ImageIo, PngRoundTripGivesTheSpecsYcbcr) {
  test::ScratchDir dir;
  const ClassSet classes = ClassSet::defaults();
  ClassImage img(5, 3);
  for (int i = 0; i < 15; ++i)
    img.pixels[static_cast<std::size_t>(i)] = static_cast<ClassBits>(1u << (i % 7));
  ASSERT_TRUE(writeClassPng(dir.file("c.png"), img, classes).ok());
  auto loaded = loadImageFile(dir.file("c.png"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->view.width, 5);
  ASSERT_EQ(loaded->view.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const Rgb c = classes.displayColor(img.at(x, y));
      std::uint8_t want[3], got[3];
      rgbToYcbcr(c.r, c.g, c.b, want);
      pixelAt(loaded->view, x, y, got);
      EXPECT_EQ(std::vector<int>(got, got + 3), std::vector<int>(want, want + 3));
    }
}

TEST(ImageIo, BadImagesAndRawSizesAreClearErrors) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("bad.png"), {'n', 'o', 't', ' ', 'p', 'n', 'g'});
  EXPECT_NE(loadImageFile(dir.file("bad.png")).error().message.find("bad.png: cannot decode image"),
            std::string::npos);
  test::writeBytes(dir.file("empty.png"), {});
  EXPECT_EQ(loadImageFile(dir.file("empty.png")).error().message,
            dir.file("empty.png") + ": file is empty");
  EXPECT_EQ(loadImageFile(dir.file("none.png")).error().message,
            dir.file("none.png") + ": no such file");
}

TEST(ImageIo, RawFramesOfTheRightSizeLoad) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("f.yuyv"), Bytes(100, 7));
  auto ok = loadRawImage(dir.file("f.yuyv"), PixelFormat::Yuyv422, 10, 5);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->view.stride, 20);
  auto wrong = loadRawImage(dir.file("f.yuyv"), PixelFormat::Yuyv422, 10, 4);
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().message, dir.file("f.yuyv") + ": is 100 bytes; a 10x4 yuyv frame has 80");
  auto odd = loadRawImage(dir.file("f.yuyv"), PixelFormat::Yuyv422, 5, 10);
  ASSERT_FALSE(odd.ok());
  EXPECT_NE(odd.error().message.find("even width"), std::string::npos);
}

}  // namespace
}  // namespace ctab

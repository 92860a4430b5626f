#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "ctab/cell_histogram.h"
#include "ctab/image.h"
#include "ctab/image_io.h"

#include "colour_row_kernels.h"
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

TEST(Image, TheFastRowConversionIsRgbToYcbcrForEveryColour) {
  // All 2^24 colours, one row per red value, in both channel orders and with an
  // alpha byte: live video and loaded files convert exactly as the spec's function.
  std::vector<std::uint8_t> rgb(256 * 256 * 3), bgra(256 * 256 * 4), fast(256 * 256 * 3),
      fromBgra(256 * 256 * 3);
  for (int r = 0; r < 256; ++r) {
    for (int i = 0; i < 256 * 256; ++i) {
      const std::uint8_t g = std::uint8_t(i >> 8), b = std::uint8_t(i & 255);
      rgb[3 * i] = std::uint8_t(r), rgb[3 * i + 1] = g, rgb[3 * i + 2] = b;
      bgra[4 * i] = b, bgra[4 * i + 1] = g, bgra[4 * i + 2] = std::uint8_t(r), bgra[4 * i + 3] = 77;
    }
    colourRowToYcbcr(rgb.data(), 256 * 256, 3, ChannelOrder::Rgb, fast.data());
    colourRowToYcbcr(bgra.data(), 256 * 256, 4, ChannelOrder::Bgr, fromBgra.data());
    for (int i = 0; i < 256 * 256; ++i) {
      std::uint8_t want[3];
      rgbToYcbcr(std::uint8_t(r), rgb[3 * i + 1], rgb[3 * i + 2], want);
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(fast[3 * i + k], want[k]) << r << " " << int(rgb[3 * i + 1]) << " "
                                            << int(rgb[3 * i + 2]) << " channel " << k;
        ASSERT_EQ(fromBgra[3 * i + k], want[k]);
      }
    }
  }
}

TEST(Image, TheRowConversionOfFourBytePixelsIsExactAtEveryLengthAndWritesOnlyItsRow) {
  // The vector path stores 16 bytes at a time and leaves a row's last pixels to the
  // tables: every length, both orders, output guarded by bytes that must stay.
  std::mt19937 rng(11);
  for (int pixels = 0; pixels <= 70; ++pixels)
    for (ChannelOrder order : {ChannelOrder::Bgr, ChannelOrder::Rgb}) {
      std::vector<std::uint8_t> quad(static_cast<std::size_t>(pixels) * 4 + 1);
      for (auto& v : quad) v = static_cast<std::uint8_t>(rng());
      const std::size_t bytes = static_cast<std::size_t>(pixels) * 3;
      std::vector<std::uint8_t> out(bytes + 32, 0xA5);
      colourRowToYcbcr(quad.data() + 1, pixels, 4, order, out.data());
      for (int i = 0; i < pixels; ++i) {
        const std::uint8_t* p = &quad[1 + 4 * static_cast<std::size_t>(i)];
        const int ri = order == ChannelOrder::Rgb ? 0 : 2;
        std::uint8_t want[3];
        rgbToYcbcr(p[ri], p[1], p[2 - ri], want);
        for (int k = 0; k < 3; ++k)
          ASSERT_EQ(out[3 * static_cast<std::size_t>(i) + k], want[k])
              << pixels << " pixels, pixel " << i << " channel " << k;
      }
      for (std::size_t k = bytes; k < out.size(); ++k)
        ASSERT_EQ(out[k], 0xA5) << pixels << " pixels: byte " << k << " past the row written";
    }
}

TEST(Image, ThePortableTablesAndTheDispatchedPathAgreeOnFourBytePixels) {
  // The tables are what a CPU without AVX2 runs (a Nao's Atom, an ARM board): checked
  // here against the path this machine dispatches to, on random rows of both orders.
  std::mt19937 rng(12);
  for (int round = 0; round < 40; ++round) {
    const int pixels = 1 + int(rng() % 300);
    std::vector<std::uint8_t> quad(std::size_t(pixels) * 4);
    for (auto& v : quad) v = std::uint8_t(rng());
    for (ChannelOrder order : {ChannelOrder::Bgr, ChannelOrder::Rgb}) {
      std::vector<std::uint8_t> tables(std::size_t(pixels) * 3), dispatched(tables.size());
      detail::colourRowToYcbcrTables(quad.data(), pixels, 4, order, tables.data());
      colourRowToYcbcr(quad.data(), pixels, 4, order, dispatched.data());
      ASSERT_EQ(tables, dispatched) << pixels << " pixels";
    }
  }
}

TEST(CellHistogram, CountsEveryPixelsCellInEachFormatAsPixelAtReadsIt) {
  std::mt19937 rng(5);
  for (PixelFormat format : {PixelFormat::Ycbcr444, PixelFormat::Yuyv422, PixelFormat::YuyvMacroPixel})
    for (int width : {1, 6, 37}) {
      const int height = 9, bytesPerPixel = format == PixelFormat::Ycbcr444 ? 3 : format == PixelFormat::Yuyv422 ? 2 : 4;
      const int stride = (width + 1) * bytesPerPixel + 5;  // padding that must not count
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(stride) * height);
      for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() % 24 * 11);  // cells shared
      const ImageView view{format, bytes.data(), width, height, stride};
      std::vector<std::uint32_t> want(kTableCells, 0);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          std::uint8_t p[3];
          pixelAt(view, x, y, p);
          ++want[cellIndex(p[0], p[1], p[2])];
        }
      EXPECT_EQ(cellHistogram(view), want) << int(format) << " width " << width;
      // One level's counts are that level's cells of the whole table's.
      for (int level : {0, 11, 22, 63}) {
        std::vector<std::uint32_t> counts(5, 3);
        levelHistogram(view, level, counts);
        const auto first = want.begin() + std::ptrdiff_t(level) * kTableSide * kTableSide;
        EXPECT_EQ(counts, std::vector<std::uint32_t>(first, first + kTableSide * kTableSide))
            << int(format) << " width " << width << " level " << level;
      }
    }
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

TEST(ImageIo, JpegDecodes) {
  // A 40x40 JPEG of one colour, RGB (30, 200, 10), as OpenCV's encoder wrote it.
  auto img = loadImageFile(std::string(CTAB_SOURCE_DIR) + "/tests/data/green_40x40.jpg");
  ASSERT_TRUE(img.ok()) << img.error().message;
  ASSERT_EQ(img->view.width, 40);
  std::uint8_t want[3], got[3];
  rgbToYcbcr(30, 200, 10, want);
  pixelAt(img->view, 20, 20, got);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], want[k], 3) << k;
}

// The codecs' own complaints become the one-line error; nothing reaches stderr.
TEST(ImageIo, DamagedPngJpegAndBmpAreOneLineErrors) {
  test::ScratchDir dir;
  ClassImage img(8, 8);
  ASSERT_TRUE(writeClassPng(dir.file("ok.png"), img, ClassSet::defaults()).ok());
  Bytes png = readFileBytes(dir.file("ok.png")).value();
  Bytes crc = png;
  crc[20] ^= 1;  // inside IHDR
  test::writeBytes(dir.file("crc.png"), crc);
  test::writeBytes(dir.file("cut.png"), Bytes(png.begin(), png.begin() + 40));
  test::writeBytes(dir.file("bad.jpg"),
                   {0xFF, 0xD8, 0xFF, 0xE0, 0, 16, 'J', 'F', 'I', 'F', 0, 1, 2});
  test::writeBytes(dir.file("cut.bmp"),
                   {'B', 'M', 0x46, 0, 0, 0, 0, 0, 0, 0, 0x36, 0, 0, 0, 40, 0});
  ::testing::internal::CaptureStderr();
  const auto a = loadImageFile(dir.file("crc.png"));
  const auto b = loadImageFile(dir.file("cut.png"));
  const auto c = loadImageFile(dir.file("bad.jpg"));
  const auto d = loadImageFile(dir.file("cut.bmp"));
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_EQ(a.error().message, dir.file("crc.png") + ": cannot decode PNG: IHDR: CRC error");
  EXPECT_EQ(b.error().message, dir.file("cut.png") + ": cannot decode PNG: the file ends early");
  EXPECT_NE(c.error().message.find("bad.jpg: cannot decode JPEG: "), std::string::npos);
  EXPECT_NE(d.error().message.find("cut.bmp: cannot decode image"), std::string::npos);
  for (const auto* r : {&a, &b, &c, &d})
    EXPECT_EQ(r->error().message.find('\n'), std::string::npos);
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

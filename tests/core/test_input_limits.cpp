// The readers' stated limits (issue 24), each a one-line error that names the file and
// comes before the memory is spent: images over 100 megapixels refused from their
// header, images without pixels, raw frames whose size does not match, more than 8
// classes, table and text files over their size, JSON nested too deep.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <zlib.h>

#include "ctab/class_set.h"
#include "ctab/click_samples.h"
#include "ctab/file_io.h"
#include "ctab/image_io.h"
#include "ctab/motion_file.h"
#include "ctab/table_io.h"

namespace {

using namespace ctab;
namespace fs = std::filesystem;

class InputLimits : public ::testing::Test {
 protected:
  fs::path dir_ = fs::temp_directory_path() /
                  ("ctab_limits_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   "_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const Bytes& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path;
  }
  static void expectOneLine(const Error& e, const std::string& path, const std::string& says) {
    EXPECT_NE(e.message.find(path), std::string::npos) << e.message;
    EXPECT_NE(e.message.find(says), std::string::npos) << e.message;
    EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
  }
};

void put32be(Bytes& b, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) b.push_back(std::uint8_t(v >> shift));
}
void put32le(Bytes& b, std::uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) b.push_back(std::uint8_t(v >> shift));
}

// A PNG whose header (with a valid CRC, so that libpng believes it) claims the size.
Bytes pngClaiming(std::uint32_t width, std::uint32_t height) {
  Bytes b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  put32be(b, 13);
  const std::size_t typeAt = b.size();
  for (char c : std::string("IHDR")) b.push_back(std::uint8_t(c));
  put32be(b, width);
  put32be(b, height);
  for (std::uint8_t v : {8, 2, 0, 0, 0}) b.push_back(v);  // 8-bit RGB
  put32be(b, static_cast<std::uint32_t>(::crc32(0, &b[typeAt], 17)));
  // An empty IDAT and the IEND: libpng reads the header up to the first IDAT. There
  // is no pixel data at all: decoding would fail later, the size first.
  for (const char* type : {"IDAT", "IEND"}) {
    put32be(b, 0);
    const std::size_t at = b.size();
    for (int i = 0; i < 4; ++i) b.push_back(std::uint8_t(type[i]));
    put32be(b, static_cast<std::uint32_t>(::crc32(0, &b[at], 4)));
  }
  return b;
}

Bytes bmpClaiming(std::int32_t width, std::int32_t height) {
  Bytes b = {'B', 'M'};
  put32le(b, 54);  // file size (a lie as well)
  put32le(b, 0);
  put32le(b, 54);  // pixel data offset
  put32le(b, 40);  // BITMAPINFOHEADER
  put32le(b, static_cast<std::uint32_t>(width));
  put32le(b, static_cast<std::uint32_t>(height));
  for (std::uint8_t v : {1, 0, 24, 0}) b.push_back(v);
  b.resize(54, 0);
  return b;
}

TEST_F(InputLimits, ImagesOverAHundredMegapixelsAreRefusedFromTheHeader) {
  for (const auto& [name, bytes] :
       {std::pair{std::string("huge.png"), pngClaiming(20000, 20000)},
        std::pair{std::string("huge.bmp"), bmpClaiming(20000, -20000)}}) {
    const std::string path = write(name, bytes);
    const auto start = std::chrono::steady_clock::now();
    auto loaded = loadImageFile(path);
    ASSERT_FALSE(loaded) << name;
    expectOneLine(loaded.error(), path, "20000x20000 is over the limit of 100 megapixels");
    // Refused before 1.2 GB were asked for and filled.
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1)) << name;
  }
  // 10000x10000 is exactly the limit: past the size check, it fails on the missing data.
  const std::string atLimit = write("limit.png", pngClaiming(10000, 10000));
  auto loaded = loadImageFile(atLimit);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message.find("megapixels"), std::string::npos) << loaded.error().message;
}

TEST_F(InputLimits, ImagesWithoutPixelsAreOneLine) {
  const std::string png = write("empty.png", pngClaiming(0, 240));
  auto a = loadImageFile(png);
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().message.find('\n'), std::string::npos);
  EXPECT_NE(a.error().message.find(png), std::string::npos);
  const std::string bmp = write("empty.bmp", bmpClaiming(320, 0));
  auto b = loadImageFile(bmp);
  ASSERT_FALSE(b);
  expectOneLine(b.error(), bmp, "has no pixels");
  const std::string header = "P5\n0 10\n255\n";
  const std::string pgm = write("empty.pgm", Bytes(header.begin(), header.end()));
  auto c = loadLabelImage(pgm);
  ASSERT_FALSE(c);
  expectOneLine(c.error(), pgm, "has no pixels");
}

TEST_F(InputLimits, FormatsOpenCvWouldDecodeAtAnySizeAreRefused) {
  // A TIFF header: OpenCV reads TIFF, but it is no camera format of ours.
  const std::string tiff = write("frame.bmp", Bytes{'I', 'I', 42, 0, 8, 0, 0, 0, 0, 0});
  auto loaded = loadImageFile(tiff);
  ASSERT_FALSE(loaded);
  expectOneLine(loaded.error(), tiff, "not a PNG, JPEG or BMP file");
}

TEST_F(InputLimits, RawFramesMustBeExactlyOneFrame) {
  const std::string path = write("frame.yuyv", Bytes(320 * 240 * 2 - 1, 128));
  auto loaded = loadRawImage(path, PixelFormat::Yuyv422, 320, 240);
  ASSERT_FALSE(loaded);
  expectOneLine(loaded.error(), path, std::to_string(320 * 240 * 2 - 1));
}

TEST_F(InputLimits, NoMoreThanEightClasses) {
  auto classes = ClassSet::fromList("a,b,c,d,e,f,g,h,i");
  ASSERT_FALSE(classes);
  EXPECT_NE(classes.error().message.find('8'), std::string::npos) << classes.error().message;
  EXPECT_TRUE(ClassSet::fromList("a,b,c,d,e,f,g,h"));
}

TEST_F(InputLimits, FilesOverTheirSizeAreRefusedBeforeTheyAreRead) {
  // Sparse files: their size is what the reader sees, no disk is spent on them.
  const std::string table = (dir_ / "huge.ctab").string();
  std::ofstream(table).close();
  fs::resize_file(table, kMaxTableFileBytes + 1);
  auto loaded = loadTable(table);
  ASSERT_FALSE(loaded);
  expectOneLine(loaded.error(), table, "over the 64 MiB this kind of file may have");
  const std::string motion = (dir_ / "motion.json").string();
  std::ofstream(motion).close();
  fs::resize_file(motion, kMaxTextFileBytes + 1);
  auto file = loadMotionFile(motion);
  ASSERT_FALSE(file);
  expectOneLine(file.error(), motion, "MiB");
  // At the limit it is read (and then judged by its content).
  fs::resize_file(table, 1000);
  auto small = loadTable(table);
  ASSERT_FALSE(small);
  EXPECT_EQ(small.error().message.find("MiB"), std::string::npos) << small.error().message;
}

TEST_F(InputLimits, JsonNestedDeeperThanTheLimitIsOneLine) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  auto samples = parseClickSamples(deep, "clicks.json");
  ASSERT_FALSE(samples);
  EXPECT_NE(samples.error().message.find("nested deeper than 64 levels"), std::string::npos)
      << samples.error().message;
  const std::string path = write("motion.json", Bytes(deep.begin(), deep.end()));
  auto motion = loadMotionFile(path);
  ASSERT_FALSE(motion);
  expectOneLine(motion.error(), path, "nested deeper than 64 levels");
  // 64 levels are fine as JSON (and then judged as samples).
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  auto shallow = parseClickSamples(ok, "clicks.json");
  ASSERT_FALSE(shallow);
  EXPECT_EQ(shallow.error().message.find("nested"), std::string::npos) << shallow.error().message;
}

}  // namespace

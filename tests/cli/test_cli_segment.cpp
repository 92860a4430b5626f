// ctab segment and ctab bench as scripts use them.
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <regex>

#include "ctab/image_io.h"
#include "ctab/segmentation.h"
#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::ScratchDir;

constexpr ClassBits kOrange = 1, kRed = 8, kGreen = 32;

// A frame drawn as class sets, saved as PNG in the classes' display colours, and a
// table that maps each display colour's cell back to its set.
struct Fixture {
  ScratchDir dir;
  ClassImage classes{24, 16};
  void write() {
    const ClassSet set = ClassSet::defaults();
    for (int y = 0; y < classes.height; ++y)
      for (int x = 0; x < classes.width; ++x)
        classes.at(x, y) = kGreen;
    for (int y = 4; y < 10; ++y)
      for (int x = 6; x < 12; ++x)
        classes.at(x, y) = kOrange;
    for (int y = 6; y < 8; ++y)
      for (int x = 8; x < 10; ++x)
        classes.at(x, y) = kOrange | kRed;  // resolves to orange
    ASSERT_TRUE(writeClassPng(dir.file("frame.png"), classes, set).ok());
    TableDocument doc;
    for (ClassBits bits : {kOrange, kGreen, static_cast<ClassBits>(kOrange | kRed)}) {
      const Rgb c = set.displayColor(bits);
      std::uint8_t ycc[3];
      rgbToYcbcr(c.r, c.g, c.b, ycc);
      doc.table.setCell(cellIndex(ycc[0], ycc[1], ycc[2]), bits);
    }
    ASSERT_TRUE(saveTable(dir.file("t.ctab"), doc).ok());
  }
};

std::string slurpFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CliSegment, WritesTheFourFilesWithTheResolvedResult) {
  Fixture f;
  f.write();
  const auto r = test::runCtab(f.dir, {"segment", "--table", f.dir.file("t.ctab"), "--out",
                                       f.dir.file("out"), f.dir.file("frame.png")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string labels = slurpFile(f.dir.file("out/frame.labels.pgm"));
  const std::string header = "P5\n24 16\n255\n";
  ASSERT_EQ(labels.substr(0, header.size()), header);
  ASSERT_EQ(labels.size(), header.size() + 24 * 16);
  EXPECT_EQ(static_cast<ClassBits>(labels[header.size() + 7 * 24 + 8]), kOrange);  // resolved
  const std::string raw = slurpFile(f.dir.file("out/frame.raw.pgm"));
  EXPECT_EQ(static_cast<ClassBits>(raw[header.size() + 7 * 24 + 8]), kOrange | kRed);
  const auto blobs = nlohmann::json::parse(slurpFile(f.dir.file("out/frame.blobs.json")));
  ASSERT_EQ(blobs.size(), 2u);  // the field with a hole, and the ball
  EXPECT_EQ(blobs[0]["class"], "green");
  EXPECT_EQ(blobs[1]["class"], "orange");
  EXPECT_EQ(blobs[1]["bits"], 1);
  EXPECT_EQ(blobs[1]["area"], 36);
  EXPECT_EQ(blobs[1]["x0"], 6);
  EXPECT_EQ(blobs[1]["y1"], 9);
  EXPECT_DOUBLE_EQ(blobs[1]["cx"].get<double>(), 8.5);
  EXPECT_DOUBLE_EQ(blobs[1]["cy"].get<double>(), 6.5);
  EXPECT_EQ(blobs[1]["runs"], 6);
  for (const char* key : {"class", "bits", "area", "x0", "y0", "x1", "y1", "cx", "cy", "runs"})
    EXPECT_TRUE(blobs[0].contains(key)) << key;
  EXPECT_TRUE(loadImageFile(f.dir.file("out/frame.png")).ok());

  // Plain mode keeps the ambiguous square as a blob of its own.
  const auto plain =
      test::runCtab(f.dir, {"segment", "--table", f.dir.file("t.ctab"), "--mode", "plain", "--out",
                            f.dir.file("plain"), f.dir.file("frame.png")});
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  const auto plainBlobs = nlohmann::json::parse(slurpFile(f.dir.file("plain/frame.blobs.json")));
  ASSERT_EQ(plainBlobs.size(), 3u);
  EXPECT_EQ(plainBlobs[2]["class"], "orange|red");
}

TEST(CliSegment, RawYuyvFramesAndABadInputAmongGoodOnes) {
  Fixture f;
  f.write();
  // A 4x2 YUYV frame: every pixel the orange display colour.
  const Rgb c = ClassSet::defaults().displayColor(kOrange);
  std::uint8_t ycc[3];
  rgbToYcbcr(c.r, c.g, c.b, ycc);
  Bytes frame(16);
  for (std::size_t i = 0; i < frame.size(); ++i)
    frame[i] = ycc[i % 4 == 3 ? 2 : i % 2 ? 1 : 0];
  test::writeBytes(f.dir.file("a.yuyv"), frame);
  test::writeBytes(f.dir.file("b.yuyv"), Bytes(15, 0));  // wrong size
  test::writeBytes(f.dir.file("c.yuyv"), frame);
  const auto r = test::runCtab(
      f.dir, {"segment", "--table", f.dir.file("t.ctab"), "--raw", "yuyv", "--size", "4x2", "--out",
              f.dir.file("out"), f.dir.file("a.yuyv"), f.dir.file("b.yuyv"), f.dir.file("c.yuyv")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find(f.dir.file("b.yuyv") + ": is 15 bytes; a 4x2 yuyv frame has 16"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("2/3 inputs done, 1 failed"), std::string::npos) << r.err;
  for (const char* stem : {"a", "c"}) {
    const auto blobs =
        nlohmann::json::parse(slurpFile(f.dir.file(std::string("out/") + stem + ".blobs.json")));
    ASSERT_EQ(blobs.size(), 1u);
    EXPECT_EQ(blobs[0]["area"], 8);
  }
  EXPECT_FALSE(std::filesystem::exists(f.dir.file("out/b.blobs.json")));
}

TEST(CliSegment, UsageErrorsExitTwoWithOneLine) {
  Fixture f;
  f.write();
  const std::string t = f.dir.file("t.ctab"), out = f.dir.file("out"),
                    png = f.dir.file("frame.png");
  const std::vector<std::vector<std::string>> bad = {
      {"segment", "--out", out, png},                                  // no table
      {"segment", "--table", t, png},                                  // no --out
      {"segment", "--table", t, "--out", out},                         // no input
      {"segment", "--table", t, "--out", out, "--mode", "fast", png},  // unknown mode
      {"segment", "--table", t, "--out", out, "--connectivity", "6", png},
      {"segment", "--table", t, "--out", out, "--raw", "yuyv", png},  // no --size
      {"segment", "--table", t, "--out", out, "--raw", "yuyv", "--size", "5x2", png},
      {"segment", "--table", t, "--out", out, "--size", "4x2", png},
      {"segment", "--table", f.dir.file("missing.ctab"), "--out", out, png},
      {"segment", "--table", t, "--out", out, png, f.dir.file("x/frame.png")},  // same stem
  };
  for (const auto& args : bad) {
    const auto r = test::runCtab(f.dir, args);
    EXPECT_EQ(r.exitCode, 2) << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(CliBench, EndsWithOneContractLinePerMode) {
  Fixture f;
  f.write();
  const auto r = test::runCtab(
      f.dir, {"bench", "--table", f.dir.file("t.ctab"), "--rounds", "3", f.dir.file("frame.png")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_GE(lines.size(), 3u);
  const std::regex contract(R"((\w+) total_ms=([0-9.]+) classify_ms=([0-9.]+) ratio=([0-9.]+))");
  const char* modes[] = {"ambiguous", "plain", "modefilter"};
  for (int m = 0; m < 3; ++m) {
    std::smatch match;
    const std::string& line = lines[lines.size() - 3 + static_cast<std::size_t>(m)];
    ASSERT_TRUE(std::regex_match(line, match, contract)) << line;
    EXPECT_EQ(match[1], modes[m]);
    const double total = std::stod(match[2]), classify = std::stod(match[3]);
    EXPECT_GT(total, 0);
    EXPECT_NEAR(std::stod(match[4]), total / classify, 0.01 + 0.01 * total / classify);
  }
  EXPECT_NE(r.out.find("classify-only"), std::string::npos);
}

}  // namespace
}  // namespace ctab

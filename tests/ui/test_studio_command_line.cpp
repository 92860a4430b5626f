// ctab-studio's command line as scripts use it: --screenshot in every view, and the
// one-line errors with exit code 2 that leave no file behind.
#include <gtest/gtest.h>

#include "ctab/image_io.h"
#include "ctab/table_io.h"

#include "cli/cli_runner.h"

namespace ctab::test {
namespace {

CliRun runStudio(const ScratchDir& dir, const std::vector<std::string>& args) {
  return runProgram(CTAB_STUDIO_BINARY, dir, args, "QT_QPA_PLATFORM=offscreen");
}

std::string source(const std::string& relative) {
  return std::string(CTAB_SOURCE_DIR) + "/" + relative;
}

class StudioScreenshot : public ::testing::TestWithParam<std::string> {};

TEST_P(StudioScreenshot, WritesAPngOfTheWindowSizeWithTheFrameInIt) {
  ScratchDir dir;
  const std::string out = dir.file("shot.png");
  const CliRun r =
      runStudio(dir, {"--screenshot", out, "--table", source("resources/default.ctab"), "--view",
                      GetParam(), "--window", "1280x800", source("sample_images/scene_001.png")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto shot = loadImageFile(out);
  ASSERT_TRUE(shot.ok()) << shot.error().message;
  EXPECT_EQ(shot->view.width, 1280);
  EXPECT_EQ(shot->view.height, 800);
  // The frame is in it: the field's green fills a good part of the window.
  int green = 0;
  for (int y = 0; y < 800; y += 4)
    for (int x = 0; x < 1280; x += 4) {
      std::uint8_t p[3];
      pixelAt(shot->view, x, y, p);
      green += p[1] < 110 && p[2] < 110 && p[0] > 40;  // low Cb and Cr: green
    }
  EXPECT_GT(green, 1280 * 800 / 16 / 10) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(EveryView, StudioScreenshot,
                         ::testing::Values("original", "raw", "resolved", "blobs", "split"));

// Issue 19: --help and --version aborted without a display (Qt's platform plugin).
TEST(StudioCommandLine, HelpAndVersionPrintWithoutADisplay) {
  ScratchDir dir;
  const std::string noDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM";
  const CliRun help = runProgram(CTAB_STUDIO_BINARY, dir, {"--help"}, noDisplay);
  EXPECT_EQ(help.exitCode, 0) << help.err;
  EXPECT_NE(help.out.find("--screenshot"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--table"), std::string::npos);
  const CliRun version = runProgram(CTAB_STUDIO_BINARY, dir, {"--version"}, noDisplay);
  EXPECT_EQ(version.exitCode, 0) << version.err;
  EXPECT_NE(version.out.find("ctab-studio 0.1.0"), std::string::npos) << version.out;
  // The window itself needs one, and says so in one line.
  const CliRun window = runProgram(CTAB_STUDIO_BINARY, dir, {}, noDisplay);
  EXPECT_EQ(window.exitCode, 2);
  EXPECT_NE(window.err.find("no display"), std::string::npos) << window.err;
}

// Issue 19: what users type, `ctab-studio mytable.ctab frames/`, opens the table as
// the table, not as an image that cannot be decoded.
TEST(StudioCommandLine, ATableAmongThePathsOpensAsTheTable) {
  ScratchDir dir;
  const std::string out = dir.file("shot.png");
  const CliRun r = runStudio(dir, {"--screenshot", out, "--view", "raw",
                                   source("resources/default.ctab"), source("sample_images")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The same picture as with --table.
  const std::string expected = dir.file("expected.png");
  const CliRun withOption =
      runStudio(dir, {"--screenshot", expected, "--view", "raw", "--table",
                      source("resources/default.ctab"), source("sample_images")});
  ASSERT_EQ(withOption.exitCode, 0) << withOption.err;
  EXPECT_EQ(readText(out), readText(expected));
  // Two tables are one too many, said in one line.
  const CliRun two = runStudio(dir, {"--screenshot", out, "--table", source("resources/default.ctab"),
                                     source("resources/default.ctab")});
  EXPECT_EQ(two.exitCode, 2);
  EXPECT_NE(two.err.find("a second table"), std::string::npos) << two.err;
}

TEST(StudioCommandLine, CorruptTableExitsTwoWithOneLineAndWritesNothing) {
  ScratchDir dir;
  const std::string bad = dir.file("bad.ctab"), out = dir.file("shot.png");
  writeBytes(bad, Bytes{'C', 'T', 'A', 'B', 1, 2, 3});
  const CliRun r =
      runStudio(dir, {"--screenshot", out, "--table", bad, source("sample_images/scene_001.png")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find(bad + ": "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(StudioCommandLine, CorruptImageExitsTwoAndWritesNothing) {
  ScratchDir dir;
  const std::string bad = dir.file("frame.png"), out = dir.file("shot.png");
  writeBytes(bad, Bytes{0x89, 'P', 'N', 'G', 0, 0});
  const CliRun r =
      runStudio(dir, {"--screenshot", out, "--table", source("resources/default.ctab"), bad});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(StudioCommandLine, RawFramesWithoutAFormatAreRefused) {
  ScratchDir dir;
  const std::string raw = dir.file("f.yuyv"), out = dir.file("shot.png");
  writeBytes(raw, Bytes(64 * 48 * 2, 128));
  const CliRun r = runStudio(dir, {"--screenshot", out, raw});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--raw FORMAT --size WxH"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const CliRun ok = runStudio(dir, {"--screenshot", out, "--raw", "yuyv", "--size", "64x48", raw});
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(StudioCommandLine, OpensTheRealNaoFramesAsMacroPixels) {
  CTAB_REQUIRE_SHARED("data/bhuman2009-nao/frames");
  ScratchDir dir;
  const std::string out = dir.file("nao.png");
  const CliRun r = runStudio(
      dir, {"--screenshot", out, "--table",
            (sharedDir() / "data/bhuman2009-nao/coltable.c64").string(), "--raw", "yuyv-macro",
            "--size", "320x240", (sharedDir() / "data/bhuman2009-nao/frames").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(StudioCommandLine, TableFileColonNameShowsThatTableOfASet) {
  ScratchDir dir;
  auto doc = loadTable(source("resources/default.ctab"));
  ASSERT_TRUE(doc.ok());
  TableSet set;
  set.classes = doc->classes;
  set.tables.push_back({"top", ColorTable(), {}});
  set.tables.push_back({"bottom", doc->table, {}});
  const std::string robot = dir.file("robot.ctab");
  ASSERT_TRUE(saveTableSet(robot, set).ok());
  auto shotOf = [&](const std::string& spec) {
    const std::string out = dir.file("shot.png");
    const CliRun r = runStudio(dir, {"--screenshot", out, "--table", spec, "--view", "raw",
                                     source("sample_images/scene_001.png")});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    auto shot = loadImageFile(out);
    EXPECT_TRUE(shot.ok());
    return shot.ok() ? shot->bytes : Bytes{};
  };
  // The share of pixels two screenshots differ in (the statistics' timings always do).
  auto differing = [](const Bytes& a, const Bytes& b) {
    if (a.size() != b.size() || a.empty()) return 1.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); i += 3)
      n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
    return double(n) / double(a.size() / 3);
  };
  // The empty top table classifies nothing, bottom's default cells most of the frame.
  const Bytes first = shotOf(robot), top = shotOf(robot + ":top"),
              bottom = shotOf(robot + ":bottom");
  EXPECT_LT(differing(first, top), 0.01);
  EXPECT_GT(differing(top, bottom), 0.10);
  const CliRun bad =
      runStudio(dir, {"--screenshot", dir.file("x.png"), "--table", robot + ":side"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find(robot + ": has no table 'side' (its tables: top, bottom)"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
}

TEST(StudioCommandLine, BadViewIsAUsageError) {
  ScratchDir dir;
  const CliRun r = runStudio(dir, {"--screenshot", dir.file("x.png"), "--view", "sideways"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--view"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
}

}  // namespace
}  // namespace ctab::test

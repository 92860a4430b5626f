// ctab render, eval and learn as scripts use them.
#include <gtest/gtest.h>
#include <regex>

#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::ScratchDir;

std::vector<std::string> lastLines(const std::string& out, std::size_t n) {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  if (lines.size() > n) lines.erase(lines.begin(), lines.end() - static_cast<long>(n));
  return lines;
}

TEST(CliQuality, RenderLearnAndEvalEndToEnd) {
  ScratchDir dir;
  auto r =
      test::runCtab(dir, {"render", "--out", dir.file("train"), "--seed", "100", "--count", "6"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = test::runCtab(dir, {"render", "--out", dir.file("test"), "--seed", "1", "--count", "2",
                          "--size", "160x120"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("test/scene_002.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("test/truth/scene_002.pgm")));

  std::vector<std::string> learn = {"learn", "--truth", dir.file("train/truth"), "--out",
                                    dir.file("l.ctab")};
  for (int s = 100; s < 106; ++s)
    learn.push_back(dir.file("train/scene_" + std::to_string(s) + ".png"));
  r = test::runCtab(dir, learn);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto learned = loadTable(dir.file("l.ctab"));
  ASSERT_TRUE(learned.ok()) << learned.error().message;
  EXPECT_GT(computeStats(learned->table).exact[5], 500u);  // green cells

  r = test::runCtab(dir, {"eval", "--table", dir.file("l.ctab"), "--truth", dir.file("test/truth"),
                          dir.file("test/scene_001.png"), dir.file("test/scene_002.png")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::regex contract(
      R"((\w+) accuracy=([0-9.]+) mean_iou=([0-9.]+) ball_found=(\d+)/(\d+) ball_error_px=([0-9.]+))");
  const auto lines = lastLines(r.out, 3);
  const char* modes[] = {"ambiguous", "plain", "modefilter"};
  for (int m = 0; m < 3; ++m) {
    std::smatch match;
    ASSERT_TRUE(std::regex_match(lines[static_cast<std::size_t>(m)], match, contract))
        << lines[static_cast<std::size_t>(m)];
    EXPECT_EQ(match[1], modes[m]);
    EXPECT_GT(std::stod(match[2]), 0.85) << "a table learned on renders segments renders";
    EXPECT_EQ(match[5], "2");
  }
  EXPECT_NE(r.out.find("precision"), std::string::npos);
}

TEST(CliQuality, BadTruthIsAOneLineError) {
  ScratchDir dir;
  ASSERT_EQ(test::runCtab(dir, {"render", "--out", dir.file("f")}).exitCode, 0);
  std::filesystem::remove(dir.file("f/truth/scene_001.pgm"));
  auto r = test::runCtab(
      dir, {"eval", "--table", std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab", "--truth",
            dir.file("f/truth"), dir.file("f/scene_001.png")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("scene_001.pgm: no such truth file"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  test::writeBytes(dir.file("bad.map"), {'x', '\n'});
  r = test::runCtab(
      dir, {"learn", "--truth", dir.file("f/truth"), "--truth-map", dir.file("bad.map"), "--out",
            dir.file("o.ctab"), dir.file("f/scene_001.png")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.map:1:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.ctab")));
}

}  // namespace
}  // namespace ctab

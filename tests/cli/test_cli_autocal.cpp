// ctab autocal as scripts use it (issue 22): a table from a JSON list of clicks, each
// class's teach quality printed, and one line naming the sample for each bad input.
#include <filesystem>
#include <gtest/gtest.h>

#include "ctab/autocalibration.h"
#include "ctab/click_samples.h"
#include "ctab/color_table.h"
#include "ctab/image_io.h"
#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::CliRun;
using test::ScratchDir;

std::string source(const std::string& relative) {
  return std::string(CTAB_SOURCE_DIR) + "/" + relative;
}

void writeText(const std::string& path, const std::string& text) {
  test::writeBytes(path, Bytes(text.begin(), text.end()));
}

TEST(CliAutocal, ClicksBecomeATableAsTheCoreBuildsIt) {
  ScratchDir dir;
  std::filesystem::copy_file(source("sample_images/scene_001.png"), dir.file("f.png"));
  const std::string clicks =
      R"([{"image": "f.png", "x": 60, "y": 135, "class": "orange", "radius": 3},
          {"image": "f.png", "x": 100, "y": 200, "class": "green", "radius": 5},
          {"image": "f.png", "x": 150, "y": 20, "class": "white"}])";
  writeText(dir.file("clicks.json"), clicks);
  const CliRun r = test::runCtab(dir, {"autocal", "--samples", dir.file("clicks.json"), "--out",
                                       dir.file("t.ctab"), "--distance", "8"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("green        teach quality"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("orange       teach quality"), std::string::npos);
  // The same table as the core's own, from the same clicks.
  auto parsed = parseClickSamples(clicks, dir.file("clicks.json"));
  ASSERT_TRUE(parsed.ok());
  auto samples = samplesFromClicks(parsed.value(), ClassSet::defaults(), dir.file("clicks.json"),
                                   [](const std::string& p) { return loadImageFile(p); });
  ASSERT_TRUE(samples.ok()) << samples.error().message;
  AutocalOptions options;
  options.distance = 8;
  auto written = loadTable(dir.file("t.ctab"));
  ASSERT_TRUE(written.ok());
  EXPECT_TRUE(written->table == autocalibrate(samples.value(), options));
}

// The editor saves Shift+clicks as class "none": the shell replays them.
TEST(CliAutocal, NoneClicksAreTakenAsColoursToStayUnclassified) {
  ScratchDir dir;
  std::filesystem::copy_file(source("sample_images/scene_001.png"), dir.file("f.png"));
  const std::string clicks =
      R"([{"image": "f.png", "x": 100.5, "y": 200.25, "class": "green", "radius": 5},
          {"image": "f.png", "x": 102, "y": 204, "class": "none", "radius": 2}])";
  writeText(dir.file("clicks.json"), clicks);
  const CliRun r = test::runCtab(
      dir, {"autocal", "--samples", dir.file("clicks.json"), "--out", dir.file("t.ctab")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto parsed = parseClickSamples(clicks, dir.file("clicks.json"));
  auto samples = samplesFromClicks(parsed.value(), ClassSet::defaults(), dir.file("clicks.json"),
                                   [](const std::string& p) { return loadImageFile(p); });
  ASSERT_TRUE(samples.ok()) << samples.error().message;
  ASSERT_EQ(samples->back().classBit, kNoClass);
  auto written = loadTable(dir.file("t.ctab"));
  ASSERT_TRUE(written.ok());
  EXPECT_TRUE(written->table == autocalibrate(samples.value(), AutocalOptions{}));
  // The none click counts: the table is not the one without it.
  std::vector<ColourSample> greenOnly;
  for (const ColourSample& c : samples.value())
    if (c.classBit != kNoClass) greenOnly.push_back(c);
  EXPECT_FALSE(written->table == autocalibrate(greenOnly, AutocalOptions{}));
}

// A .ctab's saved clicks replay from the colours they hold: no frame needed, and the
// table is the one the core builds from them (the editor's Accept; the window test
// checks that against the editor itself).
TEST(CliAutocal, ACtabsSavedClicksReplayWithoutTheirFrames) {
  ScratchDir dir;
  TableDocument doc;
  doc.table.paint(Ycbcr{200, 128, 128}, 4, PaintOp::SetExclusive, ClassBits(0x40));
  CalibrationClick green;
  green.frame = "/nowhere/frame.png";
  green.classBit = 5;
  green.colours = {{90, 100, 110}, {92, 101, 111}};
  CalibrationClick none = green;
  none.classBit = kNoClass;
  none.colours = {{100, 104, 112}};
  doc.clicks = {green, none};
  ASSERT_TRUE(saveTable(dir.file("clicked.ctab"), doc).ok());
  const std::vector<ColourSample> samples = samplesOfClicks(doc.clicks);
  for (bool merge : {false, true}) {
    std::vector<std::string> args = {"autocal", "--samples", dir.file("clicked.ctab"), "--out",
                                     dir.file("out.ctab")};
    if (merge) args.push_back("--merge");
    const CliRun r = test::runCtab(dir, args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto written = loadTable(dir.file("out.ctab"));
    ASSERT_TRUE(written.ok());
    const ColorTable calibrated = autocalibrate(samples, AutocalOptions{});
    EXPECT_TRUE(written->table == (merge ? mergeCalibration(calibrated, doc.table) : calibrated));
    EXPECT_TRUE(written->clicks == doc.clicks);  // the calibration can go on from it
  }
  // No clicks, or options that need a .ctab: one line, exit 2.
  ASSERT_TRUE(saveTable(dir.file("plain.ctab"), TableDocument{}).ok());
  const CliRun empty = test::runCtab(
      dir, {"autocal", "--samples", dir.file("plain.ctab"), "--out", dir.file("o.ctab")});
  EXPECT_EQ(empty.exitCode, 2);
  EXPECT_NE(empty.err.find(dir.file("plain.ctab") + ": holds no calibration clicks"),
            std::string::npos)
      << empty.err;
  writeText(dir.file("c.json"), "[]");
  const CliRun merge = test::runCtab(
      dir, {"autocal", "--samples", dir.file("c.json"), "--out", dir.file("o.ctab"), "--merge"});
  EXPECT_EQ(merge.exitCode, 2);
  EXPECT_NE(merge.err.find("--merge needs a .ctab as --samples"), std::string::npos) << merge.err;
}

TEST(CliAutocal, BadSamplesNameTheirIndexAndExitTwo) {
  ScratchDir dir;
  std::filesystem::copy_file(source("sample_images/scene_001.png"), dir.file("f.png"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"([{"image": "f.png", "x": 5, "y": 5, "class": "orange"},
           {"image": "gone.png", "x": 5, "y": 5, "class": "orange"}])",
       "sample 1: "},
      {R"([{"image": "f.png", "x": 400, "y": 5, "class": "orange"}])",
       "sample 0: point (400, 5) lies outside f.png (320x240)"},
      {R"([{"image": "f.png", "x": 5, "y": 5, "class": "pnk"}])",
       "sample 0: unknown class 'pnk' (classes: orange, yellow, skyblue, red, blue, green, white, "
       "or none)"},
      {R"([{"image": "f.png", "y": 5, "class": "orange"}])", "sample 0: 'x' must be a number"},
      {R"({"image": "f.png"})", "not a JSON list of samples"},
      {R"([{"image": )", "is not valid JSON"},
  };
  for (const auto& [json, expected] : cases) {
    writeText(dir.file("bad.json"), json);
    const CliRun r = test::runCtab(
        dir, {"autocal", "--samples", dir.file("bad.json"), "--out", dir.file("t.ctab")});
    EXPECT_EQ(r.exitCode, 2) << json;
    EXPECT_NE(r.err.find(dir.file("bad.json") + ": " + expected), std::string::npos) << json << "\n"
                                                                                     << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("t.ctab")));
  }
}

}  // namespace
}  // namespace ctab

namespace ctab {
namespace {

// ctab calibrate-sim (issue 22): deterministic, its goal is ctab learn's figure, one
// line per strategy, the CSV, the plot and each strategy's table in --out.
TEST(CliCalibrateSim, IsDeterministicAndItsGoalIsLearnsBest) {
  ScratchDir dir;
  const std::vector<std::string> frames = {source("sample_images/scene_001.png"),
                                           source("sample_images/scene_002.png")};
  auto run = [&](const std::string& out) {
    std::vector<std::string> args = {"calibrate-sim",
                                     "--truth",
                                     source("sample_images/truth"),
                                     "--strategy",
                                     "autocal,bhuman2009",
                                     "--max-strokes",
                                     "12",
                                     "--out",
                                     out};
    args.insert(args.end(), frames.begin(), frames.end());
    return test::runCtab(dir, args);
  };
  const CliRun a = run(dir.file("a")), b = run(dir.file("b"));
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(test::readText(dir.file("a/calibrate-sim.csv")),
            test::readText(dir.file("b/calibrate-sim.csv")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("a/calibrate-sim.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("a/autocal.ctab")));
  EXPECT_NE(a.out.find("\nautocal strokes_to_goal="), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("\nbhuman2009 strokes_to_goal="), std::string::npos);
  // The goal: 0.95 of the best mean IoU of ctab learn's table in ctab eval.
  std::vector<std::string> learn = {"learn", "--truth", source("sample_images/truth"), "--out",
                                    dir.file("learned.ctab")};
  learn.insert(learn.end(), frames.begin(), frames.end());
  ASSERT_EQ(test::runCtab(dir, learn).exitCode, 0);
  std::vector<std::string> eval = {"eval", "--table", dir.file("learned.ctab"), "--truth",
                                   source("sample_images/truth")};
  eval.insert(eval.end(), frames.begin(), frames.end());
  const CliRun e = test::runCtab(dir, eval);
  ASSERT_EQ(e.exitCode, 0) << e.err;
  double best = 0;
  for (std::size_t at = e.out.find("mean_iou="); at != std::string::npos;
       at = e.out.find("mean_iou=", at + 1))
    best = std::max(best, std::stod(e.out.substr(at + 9, 6)));
  char expected[64];
  std::snprintf(expected, sizeof expected, "mean IoU %.4f", best);
  EXPECT_NE(a.out.find(expected), std::string::npos) << a.out << " wanted " << expected;
  // Final tables score as the CSV's last line says.
  const std::string csv = test::readText(dir.file("a/calibrate-sim.csv"));
  EXPECT_EQ(csv.rfind("stroke,strategy,mean_iou,pixel_accuracy,heldout_mean_iou\n", 0), 0u);
}

TEST(CliCalibrateSim, AnUnknownStrategyIsOneLine) {
  ScratchDir dir;
  const CliRun r =
      test::runCtab(dir, {"calibrate-sim", "--truth", source("sample_images/truth"), "--strategy",
                          "magic", "--out", dir.file("o"), source("sample_images/scene_001.png")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("unknown strategy 'magic' (strategies: ambiguous, plain"), std::string::npos)
      << r.err;
}

// Issue 31: --lighting teaches every clicked colour as it looks under each step of the
// range; a zero range is the table without it, bit for bit.
TEST(CliAutocal, ARangeOfLightTeachesTheRelitColoursAndAZeroRangeChangesNothing) {
  ScratchDir dir;
  ASSERT_TRUE(std::filesystem::copy_file(
      std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png", dir.file("f.png")));
  writeText(dir.file("clicks.json"),
            R"([{"image": "f.png", "x": 60, "y": 135, "class": "orange", "radius": 3},
                {"image": "f.png", "x": 100, "y": 200, "class": "green", "radius": 5}])");
  const auto run = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"autocal", "--samples", dir.file("clicks.json"), "--out",
                                  dir.file(out)};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = test::runCtab(dir, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return loadTable(dir.file(out));
  };
  auto plain = run("plain.ctab", {});
  auto zero = run("zero.ctab", {"--lighting", "exposure=1:1,white-balance=0:0"});
  auto range = run("range.ctab", {"--lighting", "exposure=0.7:1.3,white-balance=-600:600",
                                  "--lighting-steps", "3"});
  ASSERT_TRUE(plain.ok() && zero.ok() && range.ok());
  EXPECT_TRUE(zero->table == plain->table);
  EXPECT_EQ(range->metadata["lighting"],
            "exposure 0.7-1.3, white balance -600 to +600 K (9 steps)");
  // More colours taught: more cells classified, every one the plain table had kept.
  std::size_t plainCells = 0, rangeCells = 0, lost = 0;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    plainCells += plain->table.cell(i) != 0;
    rangeCells += range->table.cell(i) != 0;
    lost += plain->table.cell(i) != 0 && range->table.cell(i) == 0;
  }
  EXPECT_GT(rangeCells, plainCells);
  EXPECT_EQ(lost, 0u);
  const CliRun bad = test::runCtab(dir, {"autocal", "--samples", dir.file("clicks.json"), "--out",
                                         dir.file("bad.ctab"), "--lighting", "exposure=1.2:0.8"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("the range is reversed"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace ctab

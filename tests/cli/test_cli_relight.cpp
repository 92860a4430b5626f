// Issue 31, section 1: ctab relight writes the frames under other light with the same
// names and formats, as the core's lighting model gives them; the original light
// leaves them as they were; bad settings are one line and exit 2.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ctab/file_io.h"
#include "ctab/image_io.h"
#include "ctab/lighting.h"
#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::CliRun;
using test::ScratchDir;

const std::string kScene = std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_002.png";

TEST(CliRelight, APngIsRelitAsTheModelSaysAndKeepsItsNameAndFormat) {
  ScratchDir dir;
  const CliRun r = test::runCtab(dir, {"relight", "--exposure", "0.8", "--white-balance", "-700",
                                       "--gradient", "0.2", "--out", dir.file("out"), kScene});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "relit 1 frame (exposure 0.8, white balance -700 K, gradient 0.2) into " +
                       dir.file("out") + "\n");
  EXPECT_EQ(readFileBytes(dir.file("out/scene_002.png")).value()[1], 'P');  // still a PNG
  // The same through the model, exactly: the PNG's own pixels relit.
  cv::Mat original = cv::imread(kScene, cv::IMREAD_COLOR),
          relit = cv::imread(dir.file("out/scene_002.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(original.empty());
  ASSERT_EQ(relit.size(), original.size());
  Lighting l;
  l.exposure = 0.8, l.whiteBalance = -700, l.gradient = 0.2;
  cv::Mat want = original.clone();
  relightRgb(want.data, want.cols, want.rows, int(want.step), 3, ChannelOrder::Bgr, l);
  EXPECT_EQ(cv::countNonZero(want.reshape(1) != relit.reshape(1)), 0);
  EXPECT_GT(cv::countNonZero(original.reshape(1) != relit.reshape(1)), original.total());
}

TEST(CliRelight, TheOriginalLightLeavesPixelsAndRawFramesAsTheyWere) {
  ScratchDir dir;
  ASSERT_EQ(test::runCtab(dir, {"relight", "--out", dir.file("same"), kScene}).exitCode, 0);
  EXPECT_EQ(loadImageFile(dir.file("same/scene_002.png"))->bytes, loadImageFile(kScene)->bytes);
  // A raw YUYV frame: relit as relightFrame gives it, unchanged at the original light.
  Bytes raw(64 * 8 * 2);
  for (std::size_t i = 0; i < raw.size(); ++i)
    raw[i] = std::uint8_t(i * 37 + 11);
  test::writeBytes(dir.file("f.yuyv"), raw);
  ASSERT_EQ(test::runCtab(dir, {"relight", "--raw", "yuyv", "--size", "64x8", "--out",
                                dir.file("same"), dir.file("f.yuyv")})
                .exitCode,
            0);
  EXPECT_EQ(readFileBytes(dir.file("same/f.yuyv")).value(), raw);
  ASSERT_EQ(test::runCtab(dir, {"relight", "--raw", "yuyv", "--size", "64x8", "--exposure", "1.2",
                                "--out", dir.file("bright"), dir.file("f.yuyv")})
                .exitCode,
            0);
  Lighting l;
  l.exposure = 1.2;
  const auto want = relightFrame({PixelFormat::Yuyv422, raw.data(), 64, 8, 128}, l);
  EXPECT_EQ(readFileBytes(dir.file("bright/f.yuyv")).value(), Bytes(want.begin(), want.end()));
}

TEST(CliRelight, BadSettingsAreOneLineAndExitTwo) {
  ScratchDir dir;
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--exposure", "0"},
                                              {"--exposure", "-1"},
                                              {"--white-balance", "99999"},
                                              {"--gradient", "1.5"}}) {
    std::vector<std::string> args{"relight"};
    args.insert(args.end(), bad.begin(), bad.end());
    args.insert(args.end(), {"--out", dir.file("o"), kScene});
    const CliRun r = test::runCtab(dir, args);
    EXPECT_EQ(r.exitCode, 2) << bad[0] << " " << bad[1];
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // Over its own frames: refused, the frame kept.
  const Bytes before = readFileBytes(kScene).value();
  const std::string folder = std::string(CTAB_SOURCE_DIR) + "/sample_images";
  const CliRun self = test::runCtab(dir, {"relight", "--exposure", "0.5", "--out", folder, kScene});
  EXPECT_EQ(self.exitCode, 2);
  EXPECT_NE(self.err.find("the frame's own folder"), std::string::npos) << self.err;
  EXPECT_EQ(readFileBytes(kScene).value(), before);
}

// The sweep's row for a step is what ctab eval says of ctab relight's frames at that
// step, mode by mode.
TEST(CliRelight, TheSweepsCsvMatchesEvalOnRelitFrames) {
  ScratchDir dir;
  const std::string table = std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab";
  const std::string truth = std::string(CTAB_SOURCE_DIR) + "/sample_images/truth";
  const std::vector<std::string> frames = {
      std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png",
      std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_004.png"};
  std::vector<std::string> args{"eval",
                                "--table",
                                table,
                                "--truth",
                                truth,
                                "--sweep",
                                "exposure=0.8:1.2:0.2,white-balance=-500:500:1000",
                                "--out",
                                dir.file("sweep")};
  args.insert(args.end(), frames.begin(), frames.end());
  const CliRun sweep = test::runCtab(dir, args);
  ASSERT_EQ(sweep.exitCode, 0) << sweep.err;
  EXPECT_NE(sweep.out.find("ambiguous sweep: worst mean_iou="), std::string::npos) << sweep.out;
  const Bytes csvBytes = readFileBytes(dir.file("sweep/sweep.csv")).value();
  const std::string csv(csvBytes.begin(), csvBytes.end());
  EXPECT_EQ(
      csv.rfind("exposure,white_balance,mode,accuracy,mean_iou,ball_found,frames_with_ball\n", 0),
      0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 3 * 3);  // 0.8, 1, 1.2 x -500, 0, 500
  EXPECT_TRUE(readFileBytes(dir.file("sweep/sweep.png")).ok());
  for (const auto& [exposure, balance] :
       {std::pair<const char*, const char*>{"0.8", "-500"}, {"1.2", "500"}}) {
    const std::string out = dir.file(std::string("relit") + exposure);
    std::vector<std::string> relight{"relight", "--exposure", exposure, "--white-balance",
                                     balance,   "--out",      out};
    relight.insert(relight.end(), frames.begin(), frames.end());
    ASSERT_EQ(test::runCtab(dir, relight).exitCode, 0);
    std::vector<std::string> eval{
        "eval", "--table", table, "--truth", truth, out + "/scene_001.png", out + "/scene_004.png"};
    const CliRun scored = test::runCtab(dir, eval);
    ASSERT_EQ(scored.exitCode, 0) << scored.err;
    for (const char* mode : {"ambiguous", "plain", "modefilter"}) {
      // "MODE accuracy=A mean_iou=M ball_found=F/N" against "E,W,MODE,A,M,F,N".
      const auto line = scored.out.find(std::string(mode) + " accuracy=");
      ASSERT_NE(line, std::string::npos) << scored.out;
      const std::string rest = scored.out.substr(line);
      const std::string accuracy = rest.substr(rest.find("accuracy=") + 9, 6);
      const std::string iou = rest.substr(rest.find("mean_iou=") + 9, 6);
      const std::string row =
          std::string(exposure) + "," + balance + "," + mode + "," + accuracy + "," + iou + ",";
      EXPECT_NE(csv.find("\n" + row), std::string::npos) << row << " not in\n" << csv;
    }
  }
  // Bad specs: one line, exit 2, nothing written.
  for (const char* bad : {"exposure=1.4:0.6:0.1", "exposure=0.6:1.4:0", "shade=1:2:1"}) {
    const CliRun r = test::runCtab(dir, {"eval", "--table", table, "--truth", truth, "--sweep", bad,
                                         "--out", dir.file("bad"), frames[0]});
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(readFileBytes(dir.file("bad/sweep.csv")).ok());
  }
}

// ctab learn --lighting: a zero range is today's table bit for bit; a real range keeps
// more of the frames at its worst light than the table made at one light.
TEST(CliRelight, ATableLearnedForARangeOfLightHoldsOverIt) {
  ScratchDir dir;
  const std::string samples = std::string(CTAB_SOURCE_DIR) + "/sample_images";
  std::vector<std::string> frames;
  for (int i = 1; i <= 5; ++i)
    frames.push_back(samples + "/scene_00" + std::to_string(i) + ".png");
  const auto learn = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"learn", "--truth", samples + "/truth", "--out", dir.file(out)};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), frames.begin(), frames.end());
    const CliRun r = test::runCtab(dir, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return loadTable(dir.file(out));
  };
  auto today = learn("today.ctab", {});
  auto zero = learn("zero.ctab", {"--lighting", "exposure=1:1,white-balance=0:0"});
  auto range = learn("range.ctab", {"--lighting", "exposure=0.6:1.4,white-balance=-1000:1000"});
  ASSERT_TRUE(today.ok() && zero.ok() && range.ok());
  EXPECT_TRUE(zero->table == today->table);
  EXPECT_FALSE(range->table == today->table);
  EXPECT_EQ(range->metadata["lighting"],
            "exposure 0.6-1.4, white balance -1000 to +1000 K (25 steps)");
  // The worst step of the range, in the ambiguous mode, for each table.
  const auto worst = [&](const std::string& table) {
    std::vector<std::string> args{"eval",
                                  "--table",
                                  dir.file(table),
                                  "--truth",
                                  samples + "/truth",
                                  "--sweep",
                                  "exposure=0.6:1.4:0.4,white-balance=-1000:1000:1000",
                                  "--out",
                                  dir.file(table + ".sweep")};
    args.insert(args.end(), frames.begin(), frames.end());
    const CliRun r = test::runCtab(dir, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const auto at = r.out.find("ambiguous sweep: worst mean_iou=");
    EXPECT_NE(at, std::string::npos) << r.out;
    return std::stod(r.out.substr(at + 32, 6));
  };
  EXPECT_GT(worst("range.ctab"), worst("today.ctab") + 0.2);
  // Bad ranges: one line, exit 2.
  for (const char* bad : {"exposure=1.3:0.7", "tint=1:2"}) {
    std::vector<std::string> args{
        "learn",      "--truth", samples + "/truth", "--out", dir.file("bad.ctab"),
        "--lighting", bad,       frames[0]};
    const CliRun r = test::runCtab(dir, args);
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// --truth @table: a table judged against its own result at the original light, for
// frames without labels (B-Human's real ones): 1 there, less as the light moves.
TEST(CliRelight, ATableIsSweptAgainstItsOwnResultWithoutLabels) {
  ScratchDir dir;
  const std::string table = std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab";
  const std::string frame = std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_003.png";
  const CliRun r = test::runCtab(dir, {"eval", "--table", table, "--truth", "@table", "--sweep",
                                       "exposure=0.7:1:0.3", "--out", dir.file("own"), frame});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("ambiguous accuracy=1.0000 mean_iou=1.0000"), std::string::npos) << r.out;
  const Bytes csvBytes = readFileBytes(dir.file("own/sweep.csv")).value();
  const std::string csv(csvBytes.begin(), csvBytes.end());
  EXPECT_NE(csv.find("\n1,0,ambiguous,1.0000,1.0000,"), std::string::npos) << csv;
  const auto dark = csv.find("\n0.7,0,ambiguous,");
  ASSERT_NE(dark, std::string::npos) << csv;
  EXPECT_LT(std::stod(csv.substr(csv.find(',', dark + 18) + 1, 6)), 0.99) << csv;
}

}  // namespace
}  // namespace ctab

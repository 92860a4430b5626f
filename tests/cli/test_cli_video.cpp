// ctab segment --video as a script uses it (issue 23): one JSON line per segmented
// frame, the same blobs as the same decoded frames saved as PNG and segmented, --every
// and --max-frames, and a source that cannot be read as one line and exit 2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "cli/cli_runner.h"
#include "live_test_support.h"

namespace ctab::test {
namespace {

std::vector<nlohmann::json> jsonLines(const std::string& path) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(readText(path));
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(CliVideo, EachFrameGivesTheBlobsItsPngGives) {
  ScratchDir dir;
  const std::string video = dir.file("match.avi");
  ASSERT_TRUE(writeSampleVideo(video, 5, 10));
  const std::string table = std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab";
  const auto r = runCtab(dir, {"segment", "--table", table, "--video", video, "--out", dir.file("v")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("MJPG is lossy"), std::string::npos) << r.err;
  const auto lines = jsonLines(dir.file("v/blobs.jsonl"));
  ASSERT_EQ(lines.size(), 5u);
  // The same frames as OpenCV decodes them, saved losslessly and segmented as files.
  cv::VideoCapture direct(video, cv::CAP_FFMPEG);
  std::vector<std::string> pngs;
  for (int i = 0; i < 5; ++i) {
    cv::Mat frame;
    ASSERT_TRUE(direct.read(frame));
    pngs.push_back(dir.file("f" + std::to_string(i) + ".png"));
    ASSERT_TRUE(cv::imwrite(pngs.back(), frame));
  }
  std::vector<std::string> args = {"segment", "--table", table, "--out", dir.file("p")};
  args.insert(args.end(), pngs.begin(), pngs.end());
  ASSERT_EQ(runCtab(dir, args).exitCode, 0);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(lines[std::size_t(i)]["frame"], i);
    EXPECT_NEAR(lines[std::size_t(i)]["time_ms"].get<double>(), i * 100.0, 1.0);
    const auto blobs = nlohmann::json::parse(readText(dir.file("p/f" + std::to_string(i) + ".blobs.json")));
    EXPECT_FALSE(blobs.empty());
    EXPECT_EQ(lines[std::size_t(i)]["blobs"], blobs) << "frame " << i;
  }
  // Every second frame, at most two of them, and their files on request.
  const auto some = runCtab(dir, {"segment", "--table", table, "--video", video, "--every", "2",
                                  "--max-frames", "2", "--write-frames", "--out", dir.file("s")});
  ASSERT_EQ(some.exitCode, 0) << some.err;
  const auto chosen = jsonLines(dir.file("s/blobs.jsonl"));
  ASSERT_EQ(chosen.size(), 2u);
  EXPECT_EQ(chosen[0]["frame"], 0);
  EXPECT_EQ(chosen[1]["frame"], 2);
  EXPECT_EQ(nlohmann::json::parse(readText(dir.file("s/frame_000002.blobs.json"))), chosen[1]["blobs"]);
  EXPECT_FALSE(fs::exists(dir.file("s/frame_000001.png")));
}

TEST(CliVideo, ASourceThatCannotBeReadIsOneLine) {
  ScratchDir dir;
  const std::string table = std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab";
  const std::string missing = dir.file("none.mp4");
  const std::vector<std::vector<std::string>> bad = {
      {"segment", "--table", table, "--video", missing, "--out", dir.file("o")},
      {"segment", "--table", table, "--video", "/dev/video97", "--out", dir.file("o")},
      {"segment", "--table", table, "--video", missing, "--out", dir.file("o"), dir.file("a.png")},
      {"segment", "--table", table, "--video", missing, "--every", "0", "--out", dir.file("o")},
  };
  for (const auto& args : bad) {
    const auto r = runCtab(dir, args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_NE(runCtab(dir, bad[0]).err.find(missing + ": no such file"), std::string::npos);
}

}  // namespace
}  // namespace ctab::test

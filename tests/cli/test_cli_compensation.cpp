// ctab compensate and ctab experiment rolling-shutter, run as scripts run them.
#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "ctab/compensation.h"

#include "cli_runner.h"

namespace ctab::test {
namespace {

std::string matrixFlag(const Eigen::Matrix3d& m) {
  std::string s;
  char buf[40];
  for (int i = 0; i < 9; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? "," : "", m(i / 3, i % 3));
    s += buf;
  }
  return s;
}

struct Case {
  MotionSpec spec;
  std::vector<std::string> args(const std::string& model) const {
    char cam[128], dt[40];
    std::snprintf(cam, sizeof cam, "%.17g,%.17g,%.17g,%d,%d", spec.camera.f, spec.camera.cx,
                  spec.camera.cy, spec.camera.width, spec.camera.height);
    std::snprintf(dt, sizeof dt, "%.17g", spec.dt);
    return {"compensate",
            "--camera",
            cam,
            "--dt",
            dt,
            "--r-prev",
            matrixFlag(spec.rPrev),
            "--r-cur",
            matrixFlag(spec.rCur),
            "--model",
            model};
  }
};

Case nodding() {
  Case c;
  c.spec.camera = {289, 160, 120, 320, 240};
  c.spec.rCur = rotationFromPanTiltRoll(0.3, 0.2, 0.05);
  c.spec.rPrev = rotationFromPanTiltRoll(0.4, 0.15, 0.02);
  c.spec.dt = 1.0 / 30;
  return c;
}

std::vector<Point2> readPoints(const std::string& text) {
  std::istringstream in(text);
  std::vector<Point2> points;
  Point2 p;
  while (in >> p.x >> p.y)
    points.push_back(p);
  return points;
}

TEST(CliCompensate, CorrectsEveryLineInOrderWithFullPrecision) {
  ScratchDir dir;
  const Case c = nodding();
  const auto motion = RollingShutterMotion::create(c.spec).value();
  const std::vector<Point2> input{{0, 0}, {319.5, 239.25}, {160, 120}, {12.125, 200}};
  std::string text;
  for (const Point2& p : input)
    text += std::to_string(p.x) + " " + std::to_string(p.y) + "\n";
  for (const char* model : {"paper", "exact"}) {
    const auto m = *parseCompensationModel(model);
    auto r = runCtabWithInput(dir, c.args(model), text + "\n");  // a blank line is skipped
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto out = readPoints(r.out);
    ASSERT_EQ(out.size(), input.size());
    for (std::size_t i = 0; i < input.size(); ++i) {
      const Point2 expected = motion.correct(input[i], m).value();
      EXPECT_EQ(out[i].x, expected.x);  // %.17g round-trips doubles exactly
      EXPECT_EQ(out[i].y, expected.y);
    }
    // --inverse takes them back.
    auto args = c.args(model);
    args.push_back("--inverse");
    auto back = runCtabWithInput(dir, args, r.out);
    ASSERT_EQ(back.exitCode, 0) << back.err;
    const auto recorded = readPoints(back.out);
    ASSERT_EQ(recorded.size(), input.size());
    for (std::size_t i = 0; i < input.size(); ++i) {
      EXPECT_NEAR(recorded[i].x, input[i].x, 1e-6);
      EXPECT_NEAR(recorded[i].y, input[i].y, 1e-6);
    }
  }
}

TEST(CliCompensate, AMalformedLineIsExitTwoWithItsNumberAndNoOutput) {
  ScratchDir dir;
  for (const char* bad : {"1 2\n3\n", "1 2\n3 4\n5 x\n", "1 2 3\n", "nan 1\n", "1,2\n"}) {
    auto r = runCtabWithInput(dir, nodding().args("paper"), bad);
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
    EXPECT_NE(r.err.find("stdin line "), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  auto r = runCtabWithInput(dir, nodding().args("paper"), "1 2\n3 4\n5 x\n");
  EXPECT_NE(r.err.find("stdin line 3"), std::string::npos) << r.err;
}

TEST(CliCompensate, BadParametersAreExitTwoWithOneLine) {
  ScratchDir dir;
  auto withFlag = [](const std::string& flag, const std::string& value) {
    auto args = nodding().args("paper");
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == flag) args[i + 1] = value;
    return args;
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {withFlag("--camera", "0,160,120,320,240"), "focal length"},
      {withFlag("--camera", "289,160,120,320"), "--camera"},
      {withFlag("--camera", "289,160,120,320.5,240"), "whole numbers"},
      {withFlag("--dt", "-1"), "dt"},
      {withFlag("--r-prev", "1,0,0,0,1,0,0,0,2"), "r_prev"},
      {withFlag("--r-cur", "1,0,0,0,1,0,0,0"), "--r-cur"},
      {withFlag("--r-cur", "1,0,0,0,1,0,0,0,nan"), "--r-cur"},
      {withFlag("--model", "linear"), "--model"},
  };
  for (const auto& [args, mentions] : cases) {
    auto r = runCtabWithInput(dir, args, "1 2\n");
    EXPECT_EQ(r.exitCode, 2) << mentions;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  auto rate = nodding().args("paper");
  rate.insert(rate.end(), {"--rate", "0"});
  EXPECT_EQ(runCtabWithInput(dir, rate, "1 2\n").exitCode, 2);
  auto ref = nodding().args("paper");
  ref.insert(ref.end(), {"--ref-fraction", "1.5"});
  EXPECT_EQ(runCtabWithInput(dir, ref, "1 2\n").exitCode, 2);
}

std::string sourceFile(const std::string& relative) {
  return std::string(CTAB_SOURCE_DIR) + "/" + relative;
}

std::string motionJson(const Case& c, const std::string& frameName, const std::string& model) {
  nlohmann::json j;
  j["camera"] = {{"f", c.spec.camera.f},
                 {"cx", c.spec.camera.cx},
                 {"cy", c.spec.camera.cy},
                 {"width", c.spec.camera.width},
                 {"height", c.spec.camera.height}};
  j["model"] = model;
  auto flat = [](const Eigen::Matrix3d& m) {
    std::vector<double> v;
    for (int i = 0; i < 9; ++i)
      v.push_back(m(i / 3, i % 3));
    return v;
  };
  j["frames"][frameName] = {
      {"r_prev", flat(c.spec.rPrev)}, {"r_cur", flat(c.spec.rCur)}, {"dt", c.spec.dt}};
  return j.dump(1);
}

TEST(CliSegment, MotionAddsCorrectedCentroidsAndNamesFramesWithout) {
  ScratchDir dir;
  const Case c = nodding();
  const auto motion = RollingShutterMotion::create(c.spec).value();
  std::ofstream(dir.file("motion.json")) << motionJson(c, "scene_001.png", "exact");
  auto r = runCtab(
      dir, {"segment", "--table", sourceFile("resources/default.ctab"), "--out", dir.file("out"),
            "--motion", dir.file("motion.json"), sourceFile("sample_images/scene_001.png"),
            sourceFile("sample_images/scene_002.png")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene_002.png"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("scene_001.png"), std::string::npos) << r.err;
  const auto with = nlohmann::json::parse(readText(dir.file("out/scene_001.blobs.json")));
  ASSERT_FALSE(with.empty());
  for (const auto& b : with) {
    ASSERT_TRUE(b.contains("ccx") && b.contains("ccy")) << b.dump();
    const Point2 expected =
        motion.correct({b["cx"].get<double>(), b["cy"].get<double>()}, CompensationModel::Exact)
            .value();
    EXPECT_DOUBLE_EQ(b["ccx"].get<double>(), expected.x);
    EXPECT_DOUBLE_EQ(b["ccy"].get<double>(), expected.y);
  }
  for (const auto& b : nlohmann::json::parse(readText(dir.file("out/scene_002.blobs.json"))))
    EXPECT_FALSE(b.contains("ccx"));
}

TEST(CliSegment, ABadMotionFileIsExitTwoNamingIt) {
  ScratchDir dir;
  const Case c = nodding();
  std::string bad = motionJson(c, "scene_001.png", "paper");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{not json", "not valid JSON"},
      {"{\"frames\": {}}", "camera"},
      {std::string(bad).replace(bad.find("\"paper\""), 7, "\"cubic\""), "model"},
      {std::string(bad).replace(bad.find("\"dt\""), 4, "\"dx\""), "scene_001.png"},
  };
  for (const auto& [text, mentions] : cases) {
    std::ofstream(dir.file("motion.json")) << text;
    auto r = runCtab(
        dir, {"segment", "--table", sourceFile("resources/default.ctab"), "--out", dir.file("out"),
              "--motion", dir.file("motion.json"), sourceFile("sample_images/scene_001.png")});
    EXPECT_EQ(r.exitCode, 2) << text;
    EXPECT_NE(r.err.find("motion.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
  }
}

TEST(CliExperiment, RollingShutterWritesItsFilesAndOneLinePerMethod) {
  ScratchDir dir;
  auto r = runCtab(dir, {"experiment", "rolling-shutter", "--out", dir.file("rs"), "--seed", "3",
                         "--rate", "200"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::regex line(
      R"(^(none|centre-paper|edges-paper|centre-exact|edges-exact) std_deg=([0-9.]+) nostop_std_deg=([0-9.]+)$)");
  std::istringstream out(r.out);
  std::string l;
  std::vector<double> stds;
  while (std::getline(out, l)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(l, m, line)) << l;
    stds.push_back(std::stod(m[2]));
  }
  ASSERT_EQ(stds.size(), 5u);
  EXPECT_GT(stds[0], stds[2]);  // compensation helps
  EXPECT_TRUE(std::filesystem::file_size(dir.file("rs/rolling_shutter.csv")) > 1000);
  EXPECT_TRUE(std::filesystem::file_size(dir.file("rs/rolling_shutter.png")) > 1000);
  auto bad =
      runCtab(dir, {"experiment", "rolling-shutter", "--out", dir.file("rs2"), "--rate", "0"});
  EXPECT_EQ(bad.exitCode, 2);
}

}  // namespace
}  // namespace ctab::test

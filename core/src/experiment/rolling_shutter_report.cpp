// The experiment's outputs: the per-frame CSV and a plot like the paper's Fig. 6,
// drawn with OpenCV and written atomically.
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ctab/file_io.h"
#include "ctab/rolling_shutter_experiment.h"

namespace ctab {
namespace {

std::string formatNumber(double v, const char* format = "%.6f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const cv::Scalar kMethodColours[kBearingMethods] = {
    {40, 40, 220},   // none: red
    {0, 160, 240},   // centre-paper: orange
    {200, 120, 0},   // edges-paper: blue
    {0, 170, 60},    // centre-exact: green
    {160, 40, 160},  // edges-exact: purple
};

void drawPanel(cv::Mat& img, cv::Rect area, const ExperimentRun& run, double yRange,
               const std::string& title) {
  const cv::Scalar black(0, 0, 0), grey(200, 200, 200);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  // The legend sits right of the plot, so that it never hides a line.
  const int left = area.x + 70, right = area.x + area.width - 270, top = area.y + 55,
            bottom = area.y + area.height - 50;
  int lastFrame = 1;
  for (const ExperimentFrame& f : run.frames)
    lastFrame = std::max(lastFrame, f.frame);
  auto px = [&](double frame) {
    return left + int(std::lround((right - left) * frame / lastFrame));
  };
  auto py = [&](double err) {
    const double v = std::clamp(err, -yRange, yRange);
    return top + int(std::lround((bottom - top) * (yRange - v) / (2 * yRange)));
  };
  cv::putText(img, title, {area.x + 10, area.y + 24}, font, 0.6, black, 1, cv::LINE_AA);
  // Grid and axes.
  const double step = yRange > 8 ? 4 : yRange > 4 ? 2 : 1;
  for (double v = -std::floor(yRange / step) * step; v <= yRange + 1e-9; v += step) {
    cv::line(img, {left, py(v)}, {right, py(v)}, v == 0 ? cv::Scalar(120, 120, 120) : grey, 1);
    cv::putText(img, formatNumber(v, "%+.0f"), {left - 40, py(v) + 5}, font, 0.45, black, 1,
                cv::LINE_AA);
  }
  const int frameStep = lastFrame > 400 ? 100 : lastFrame > 200 ? 50 : 20;
  for (int fr = 0; fr <= lastFrame; fr += frameStep) {
    cv::line(img, {px(fr), bottom}, {px(fr), bottom + 5}, black, 1);
    cv::putText(img, std::to_string(fr), {px(fr) - 10, bottom + 20}, font, 0.45, black, 1,
                cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {right, bottom}, black, 1);
  cv::putText(img, "frame", {(left + right) / 2 - 20, bottom + 42}, font, 0.5, black, 1,
              cv::LINE_AA);
  cv::putText(img, "bearing error (deg)", {area.x + 5, top - 10}, font, 0.45, black, 1,
              cv::LINE_AA);
  // One polyline per method through its measured frames (gaps where the ball was out of view).
  for (int m = 0; m < kBearingMethods; ++m) {
    const ExperimentFrame* previous = nullptr;
    for (const ExperimentFrame& f : run.frames) {
      const auto& b = f.bearingDeg[std::size_t(m)];
      if (!b) {
        previous = nullptr;
        continue;
      }
      const cv::Point here(px(f.frame), py(*b - f.trueBearingDeg));
      if (previous)
        cv::line(img,
                 {px(previous->frame),
                  py(*previous->bearingDeg[std::size_t(m)] - previous->trueBearingDeg)},
                 here, kMethodColours[m], 1, cv::LINE_AA);
      cv::circle(img, here, 2, kMethodColours[m], cv::FILLED, cv::LINE_AA);
      previous = &f;
    }
  }
  // Legend with each method's standard deviation.
  int ly = top + 14;
  cv::putText(img, "method, std of the error", {right + 15, ly}, font, 0.45, black, 1, cv::LINE_AA);
  ly += 22;
  for (int m = 0; m < kBearingMethods; ++m, ly += 20) {
    cv::line(img, {right + 15, ly - 4}, {right + 40, ly - 4}, kMethodColours[m], 2, cv::LINE_AA);
    const std::string label = std::string(methodName(BearingMethod(m))) + "  " +
                              formatNumber(run.stdDeg[std::size_t(m)], "%.2f") + " deg";
    cv::putText(img, label, {right + 47, ly}, font, 0.45, black, 1, cv::LINE_AA);
  }
  cv::putText(img, std::to_string(run.measured) + " frames measured", {right + 15, ly + 10}, font,
              0.45, black, 1, cv::LINE_AA);
}

}  // namespace

Status writeExperimentCsv(const std::string& path, const ExperimentResult& result) {
  std::string csv = "motion,frame,time_s,pan_deg,pan_rate_deg_s,true_bearing_deg";
  for (int m = 0; m < kBearingMethods; ++m)
    csv += std::string(",") + methodName(BearingMethod(m));
  csv += "\n";
  for (const ExperimentRun* run : {&result.withStop, &result.withoutStop})
    for (const ExperimentFrame& f : run->frames) {
      csv += run->motion + "," + std::to_string(f.frame) + "," + formatNumber(f.time) + "," +
             formatNumber(f.panDeg) + "," + formatNumber(f.panRateDegPerS, "%.3f") + "," +
             formatNumber(f.trueBearingDeg);
      for (const auto& b : f.bearingDeg)
        csv += "," + (b ? formatNumber(*b) : std::string());
      csv += "\n";
    }
  return writeFileAtomically(path, Bytes(csv.begin(), csv.end()));
}

Status writeExperimentPlot(const std::string& path, const ExperimentResult& result) {
  cv::Mat img(900, 1200, CV_8UC3, cv::Scalar(255, 255, 255));
  // One scale for both panels, so that they compare at a glance.
  double worst = 1;
  for (const ExperimentRun* run : {&result.withStop, &result.withoutStop})
    for (const ExperimentFrame& f : run->frames)
      for (const auto& b : f.bearingDeg)
        if (b) worst = std::max(worst, std::abs(*b - f.trueBearingDeg));
  const double range = std::min(20.0, std::ceil(worst));
  const std::string rate = formatNumber(result.params.panRateDegPerS, "%.0f");
  drawPanel(
      img, {0, 0, 1200, 450}, result.withStop, range,
      "Bearing error, head panning at " + rate + " deg/s with a stop in the middle of each sweep");
  drawPanel(img, {0, 450, 1200, 450}, result.withoutStop, range,
            "Bearing error, head panning at " + rate + " deg/s without a stop");
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) return fileError(path, "cannot encode the plot as PNG");
  return writeFileAtomically(path, Bytes(png.begin(), png.end()));
}

}  // namespace ctab

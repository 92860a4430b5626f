// The simulated user's outputs: a CSV of every step, and IoU against strokes as a plot
// drawn with OpenCV, both written atomically.
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ctab/calibration_sim.h"
#include "ctab/file_io.h"

namespace ctab {
namespace {

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

const cv::Scalar kColours[] = {
    {40, 40, 220},  {0, 150, 240}, {0, 190, 190}, {200, 110, 0},
    {160, 40, 160}, {0, 160, 60},  {90, 90, 90},
};

}  // namespace

Status writeSimCsv(const std::string& path, const std::vector<SimRun>& runs) {
  std::string csv = "stroke,strategy,mean_iou,pixel_accuracy,heldout_mean_iou\n";
  for (const SimRun& run : runs)
    for (const SimStep& s : run.steps)
      csv += std::to_string(s.strokes) + "," + strategyName(run.strategy) + "," +
             fixed(s.training.meanIou, 6) + "," + fixed(s.training.accuracy, 6) + "," +
             (s.heldout ? fixed(s.heldout->meanIou, 6) : std::string()) + "\n";
  return writeFileAtomically(path, Bytes(csv.begin(), csv.end()));
}

Status writeSimPlot(const std::string& path, const std::vector<SimRun>& runs, double goalIou) {
  const int width = 1000, height = 560;
  const int left = 70, right = width - 200, top = 50, bottom = height - 60;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar black(0, 0, 0), grey(210, 210, 210);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  int lastStroke = 1;
  for (const SimRun& run : runs)
    if (!run.steps.empty()) lastStroke = std::max(lastStroke, run.steps.back().strokes);
  auto px = [&](double stroke) { return left + int(std::lround((right - left) * stroke / lastStroke)); };
  auto py = [&](double iou) {
    return bottom - int(std::lround((bottom - top) * std::clamp(iou, 0.0, 1.0)));
  };
  cv::putText(img, "mean IoU against strokes (simulated user)", {left, 30}, font, 0.6, black, 1,
              cv::LINE_AA);
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    cv::line(img, {left, py(v)}, {right, py(v)}, grey, 1);
    cv::putText(img, fixed(v, 1), {left - 40, py(v) + 5}, font, 0.45, black, 1, cv::LINE_AA);
  }
  const int step = lastStroke > 100 ? 20 : lastStroke > 40 ? 10 : 5;
  for (int s = 0; s <= lastStroke; s += step) {
    cv::line(img, {px(s), bottom}, {px(s), bottom + 5}, black, 1);
    cv::putText(img, std::to_string(s), {px(s) - 8, bottom + 20}, font, 0.45, black, 1, cv::LINE_AA);
  }
  cv::putText(img, "strokes", {(left + right) / 2 - 30, bottom + 45}, font, 0.5, black, 1, cv::LINE_AA);
  cv::rectangle(img, {left, top}, {right, bottom}, black, 1);
  // The goal, dashed.
  for (int x = left; x < right; x += 12) cv::line(img, {x, py(goalIou)}, {std::min(x + 6, right), py(goalIou)}, black, 1);
  cv::putText(img, "goal " + fixed(goalIou, 3), {left + 6, py(goalIou) - 6}, font, 0.45, black, 1,
              cv::LINE_AA);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const cv::Scalar colour = kColours[r % (sizeof kColours / sizeof kColours[0])];
    const auto& steps = runs[r].steps;
    for (std::size_t k = 1; k < steps.size(); ++k)
      cv::line(img, {px(steps[k - 1].strokes), py(steps[k - 1].training.meanIou)},
               {px(steps[k].strokes), py(steps[k].training.meanIou)}, colour, 2, cv::LINE_AA);
    const int ly = top + 20 + int(r) * 22;
    cv::line(img, {right + 10, ly}, {right + 35, ly}, colour, 2, cv::LINE_AA);
    cv::putText(img, strategyName(runs[r].strategy), {right + 42, ly + 5}, font, 0.45, black, 1,
                cv::LINE_AA);
  }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) return fileError(path, "cannot encode the plot as PNG");
  return writeFileAtomically(path, Bytes(png.begin(), png.end()));
}

}  // namespace ctab

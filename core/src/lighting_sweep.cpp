// The lighting sweep's spec and outputs: sweep.csv, and the plot drawn with OpenCV.
#include "ctab/lighting_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ctab/file_io.h"

namespace ctab {

namespace {

constexpr int kMaxAxisSteps = 200;

std::string number(double v, const char* format = "%g") {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

bool parseNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// "LO:HI:STEP" as its steps, the original light added when the range leaves it out.
Result<std::vector<double>> parseAxis(const std::string& name, const std::string& range,
                                      double original) {
  const std::string part = name + "=" + range;
  const auto first = range.find(':'), second = range.find(':', first + 1);
  double lo = 0, hi = 0, step = 0;
  if (first == std::string::npos || second == std::string::npos ||
      range.find(':', second + 1) != std::string::npos ||
      !parseNumber(range.substr(0, first), lo) ||
      !parseNumber(range.substr(first + 1, second - first - 1), hi) ||
      !parseNumber(range.substr(second + 1), step))
    return Error{"--sweep " + part + ": not LO:HI:STEP"};
  if (lo > hi)
    return Error{"--sweep " + part + ": the range is reversed (" + number(lo) + " > " + number(hi) +
                 ")"};
  if (!(step > 0)) return Error{"--sweep " + part + ": the step must be above 0"};
  const double count = std::floor((hi - lo) / step + 1e-9) + 1;
  if (count > kMaxAxisSteps)
    return Error{"--sweep " + part + ": " + number(count) + " steps, more than " +
                 std::to_string(kMaxAxisSteps)};
  std::vector<double> steps;
  for (int i = 0; i < int(count); ++i) {
    // Rounded to the step's own decimals, so that 0.6 + 4 * 0.1 is 1 exactly.
    const double v = std::round((lo + i * step) * 1e9) / 1e9;
    steps.push_back(v);
  }
  if (std::find(steps.begin(), steps.end(), original) == steps.end()) {
    steps.push_back(original);
    std::sort(steps.begin(), steps.end());
  }
  return steps;
}

// Both specs are `AXIS=VALUES[,AXIS=VALUES]`, each axis exposure or white-balance at
// most once: calls `take(axis, values, part)` for each, stopping at its first error.
template <typename Take>
Status forEachAxis(const std::string& spec, const std::string& flag, Take take) {
  bool seenExposure = false, seenBalance = false;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const auto comma = spec.find(',', start);
    const std::string part =
        spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto equals = part.find('=');
    const std::string name = part.substr(0, equals);
    if (equals == std::string::npos || (name != "exposure" && name != "white-balance"))
      return Error{flag + " " + part + ": unknown axis '" + name + "' (exposure or white-balance)"};
    bool& seen = name == "exposure" ? seenExposure : seenBalance;
    if (seen) return Error{flag + ": " + name + " given twice"};
    seen = true;
    if (Status s = take(name, part.substr(equals + 1), part); !s) return s;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return {};
}

// Every value of an axis a valid light (lighting.h).
Status checkLight(const std::string& flag, const std::string& axis, const std::string& part,
                  const std::vector<double>& values) {
  for (double v : values) {
    Lighting l;
    (axis == "exposure" ? l.exposure : l.whiteBalance) = v;
    if (const Status ok = validate(l); !ok)
      return Error{flag + " " + part + ": " + ok.error().message};
  }
  return {};
}

}  // namespace

std::vector<Lighting> LightingSweep::steps() const {
  std::vector<Lighting> out;
  for (double e : exposures)
    for (double w : whiteBalances) {
      Lighting l;
      l.exposure = e;
      l.whiteBalance = w;
      out.push_back(l);
    }
  return out;
}

Result<LightingSweep> parseLightingSweep(const std::string& spec) {
  LightingSweep sweep;
  if (spec.empty()) return Error{"--sweep: empty (e.g. exposure=0.6:1.4:0.1)"};
  const Status parsed = forEachAxis(
      spec, "--sweep",
      [&](const std::string& axis, const std::string& values, const std::string& part) -> Status {
        auto steps = parseAxis(axis, values, axis == "exposure" ? 1.0 : 0.0);
        if (!steps) return steps.error();
        if (Status s = checkLight("--sweep", axis, part, steps.value()); !s) return s;
        (axis == "exposure" ? sweep.exposures : sweep.whiteBalances) = std::move(steps.value());
        return {};
      });
  if (!parsed) return parsed.error();
  return sweep;
}

std::vector<Lighting> LightingRange::steps(int stepsPerAxis) const {
  const auto axis = [&](double lo, double hi) {
    std::vector<double> values;
    const int n = lo == hi ? 1 : std::max(2, stepsPerAxis);
    for (int i = 0; i < n; ++i)
      values.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
    return values;
  };
  std::vector<Lighting> out;
  for (double e : axis(exposureLo, exposureHi))
    for (double w : axis(whiteBalanceLo, whiteBalanceHi)) {
      Lighting l;
      l.exposure = e;
      l.whiteBalance = w;
      out.push_back(l);
    }
  return out;
}

std::string LightingRange::describe() const {
  return "exposure " + number(exposureLo) + "-" + number(exposureHi) + ", white balance " +
         number(whiteBalanceLo, "%+.0f") + " to " + number(whiteBalanceHi, "%+.0f") + " K";
}

Result<LightingRange> parseLightingRange(const std::string& spec) {
  LightingRange range;
  if (spec.empty())
    return Error{"--lighting: empty (e.g. exposure=0.7:1.3,white-balance=-600:600)"};
  const Status parsed = forEachAxis(
      spec, "--lighting",
      [&](const std::string& axis, const std::string& values, const std::string& part) -> Status {
        const auto colon = values.find(':');
        double lo = 0, hi = 0;
        if (colon == std::string::npos || !parseNumber(values.substr(0, colon), lo) ||
            !parseNumber(values.substr(colon + 1), hi))
          return Error{"--lighting " + part + ": not LO:HI"};
        if (lo > hi)
          return Error{"--lighting " + part + ": the range is reversed (" + number(lo) + " > " +
                       number(hi) + ")"};
        if (Status s = checkLight("--lighting", axis, part, {lo, hi}); !s) return s;
        if (axis == "exposure")
          range.exposureLo = lo, range.exposureHi = hi;
        else
          range.whiteBalanceLo = lo, range.whiteBalanceHi = hi;
        return {};
      });
  if (!parsed) return parsed.error();
  return range;
}

Status writeSweepCsv(const std::string& path, const std::vector<SweepScore>& scores) {
  std::string text = "exposure,white_balance,mode,accuracy,mean_iou,ball_found,frames_with_ball\n";
  for (const SweepScore& s : scores)
    text += number(s.lighting.exposure) + "," + number(s.lighting.whiteBalance) + "," + s.mode +
            "," + number(s.accuracy, "%.4f") + "," + number(s.meanIou, "%.4f") + "," +
            std::to_string(s.ballFound) + "," + std::to_string(s.framesWithBall) + "\n";
  return writeFileAtomically(path, Bytes(text.begin(), text.end()));
}

namespace {

const cv::Scalar kModeColours[] = {{200, 120, 0}, {40, 40, 220}, {0, 160, 60}, {160, 40, 160}};

// One panel: mean IoU (0-1) against one axis, one curve per mode, the original light
// a dashed vertical line.
void drawPanel(cv::Mat& img, cv::Rect area, const std::string& title, const std::string& unit,
               const std::map<std::string, std::vector<std::pair<double, double>>>& curves,
               double original) {
  const cv::Scalar black(0, 0, 0), grey(215, 215, 215);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const int left = area.x + 60, right = area.x + area.width - 20, top = area.y + 45,
            bottom = area.y + area.height - 55;
  double lo = original, hi = original;
  for (const auto& [mode, points] : curves)
    for (const auto& [x, y] : points)
      lo = std::min(lo, x), hi = std::max(hi, x);
  if (hi == lo) hi = lo + 1;
  const auto px = [&](double x) {
    return left + int(std::lround((right - left) * (x - lo) / (hi - lo)));
  };
  const auto py = [&](double v) {
    return bottom - int(std::lround((bottom - top) * std::clamp(v, 0.0, 1.0)));
  };
  cv::putText(img, title, {area.x + 10, area.y + 24}, font, 0.6, black, 1, cv::LINE_AA);
  for (int i = 0; i <= 10; ++i) {
    const double v = i / 10.0;
    cv::line(img, {left, py(v)}, {right, py(v)}, grey, 1);
    if (i % 2 == 0)
      cv::putText(img, number(v, "%.1f"), {left - 35, py(v) + 5}, font, 0.4, black, 1, cv::LINE_AA);
  }
  std::vector<double> ticks;
  for (const auto& [mode, points] : curves)
    for (const auto& [x, y] : points)
      ticks.push_back(x);
  std::sort(ticks.begin(), ticks.end());
  ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
  const std::size_t every = std::max<std::size_t>(1, ticks.size() / 9);
  for (std::size_t i = 0; i < ticks.size(); i += every) {
    cv::line(img, {px(ticks[i]), bottom}, {px(ticks[i]), bottom + 5}, black, 1);
    const std::string label = number(ticks[i]);
    cv::putText(img, label, {px(ticks[i]) - 4 * int(label.size()), bottom + 20}, font, 0.4, black,
                1, cv::LINE_AA);
  }
  // The original light: dashed.
  for (int y = top; y < bottom; y += 8)
    cv::line(img, {px(original), y}, {px(original), std::min(bottom, y + 4)}, black, 1);
  cv::putText(img, "original light", {px(original) + 4, top + 14}, font, 0.4, black, 1,
              cv::LINE_AA);
  cv::rectangle(img, {left, top}, {right, bottom}, black, 1);
  cv::putText(img, unit, {(left + right) / 2 - 4 * int(unit.size()), bottom + 42}, font, 0.5, black,
              1, cv::LINE_AA);
  int m = 0, legendY = bottom - 12 - 18 * int(curves.size() - 1);
  for (const auto& [mode, points] : curves) {
    const cv::Scalar colour = kModeColours[m++ % 4];
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      cv::line(img, {px(points[i].first), py(points[i].second)},
               {px(points[i + 1].first), py(points[i + 1].second)}, colour, 2, cv::LINE_AA);
    for (const auto& [x, y] : points)
      cv::circle(img, {px(x), py(y)}, 3, colour, cv::FILLED, cv::LINE_AA);
    cv::line(img, {right - 140, legendY - 4}, {right - 115, legendY - 4}, colour, 2, cv::LINE_AA);
    cv::putText(img, mode, {right - 108, legendY}, font, 0.45, black, 1, cv::LINE_AA);
    legendY += 18;
  }
}

}  // namespace

Status writeSweepPlot(const std::string& path, const std::vector<SweepScore>& scores) {
  // Each axis's slice through the grid: at the other axis's step nearest the original.
  double nearestBalance = 1e9, nearestExposure = 1e9;
  for (const SweepScore& s : scores) {
    if (std::abs(s.lighting.whiteBalance) < std::abs(nearestBalance))
      nearestBalance = s.lighting.whiteBalance;
    if (std::abs(s.lighting.exposure - 1) < std::abs(nearestExposure - 1))
      nearestExposure = s.lighting.exposure;
  }
  std::map<std::string, std::vector<std::pair<double, double>>> byExposure, byBalance;
  for (const SweepScore& s : scores) {
    if (s.lighting.whiteBalance == nearestBalance)
      byExposure[s.mode].push_back({s.lighting.exposure, s.meanIou});
    if (s.lighting.exposure == nearestExposure)
      byBalance[s.mode].push_back({s.lighting.whiteBalance, s.meanIou});
  }
  for (auto* curves : {&byExposure, &byBalance})
    for (auto& [mode, points] : *curves)
      std::sort(points.begin(), points.end());
  const bool exposureAxis = !byExposure.empty() && byExposure.begin()->second.size() > 1;
  const bool balanceAxis = !byBalance.empty() && byBalance.begin()->second.size() > 1;
  const int panels = std::max(1, int(exposureAxis) + int(balanceAxis));
  cv::Mat img(420, 560 * panels, CV_8UC3, cv::Scalar(255, 255, 255));
  int x = 0;
  if (exposureAxis || !balanceAxis) {
    drawPanel(img, {x, 0, 560, 420},
              "mean IoU against exposure (white balance " + number(nearestBalance, "%+.0f") + " K)",
              "exposure", byExposure, 1.0);
    x += 560;
  }
  if (balanceAxis)
    drawPanel(img, {x, 0, 560, 420},
              "mean IoU against white balance (exposure " + number(nearestExposure) + ")",
              "white balance (K)", byBalance, 0.0);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) return fileError(path, "cannot encode the plot as PNG");
  return writeFileAtomically(path, Bytes(png.begin(), png.end()));
}

}  // namespace ctab

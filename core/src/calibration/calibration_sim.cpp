// The simulated user's loop: score, find the largest wrong region, stroke there.
#include "ctab/calibration_sim.h"

#include <algorithm>
#include <deque>

#include "ctab/evaluation.h"
#include "ctab/table_learning.h"

namespace ctab {

const std::vector<CalibrationStrategy>& allStrategies() {
  static const std::vector<CalibrationStrategy> all = {
      CalibrationStrategy::Ambiguous, CalibrationStrategy::Plain,     CalibrationStrategy::ModeFilter,
      CalibrationStrategy::Autocal,   CalibrationStrategy::SslVision, CalibrationStrategy::Runswift,
      CalibrationStrategy::Bhuman2009};
  return all;
}

const char* strategyName(CalibrationStrategy s) {
  switch (s) {
    case CalibrationStrategy::Ambiguous:
      return "ambiguous";
    case CalibrationStrategy::Plain:
      return "plain";
    case CalibrationStrategy::ModeFilter:
      return "modefilter";
    case CalibrationStrategy::Autocal:
      return "autocal";
    case CalibrationStrategy::SslVision:
      return "ssl-vision";
    case CalibrationStrategy::Runswift:
      return "runswift";
    case CalibrationStrategy::Bhuman2009:
      return "bhuman2009";
  }
  return "?";
}

std::optional<CalibrationStrategy> strategyNamed(const std::string& name) {
  for (CalibrationStrategy s : allStrategies())
    if (name == strategyName(s)) return s;
  return std::nullopt;
}

namespace {

// The frames' resolved classes under a table and a mode, and their scores.
Evaluation evaluateAll(const ColorTable& table, SegmentationMode mode,
                       const std::vector<LabelledView>& frames, std::vector<ClassImage>* predicted) {
  SegmenterOptions options;
  options.mode = mode;
  Segmenter segmenter(options);
  Segmentation seg;
  Evaluation evaluation;
  ClassImage image;
  if (predicted) predicted->resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!segmenter.segment(frames[i].frame, table, seg)) continue;  // checked views: cannot fail
    renderRuns(seg.runs, seg.width, seg.height, image);
    evaluation.add(image, frames[i].truth, seg.blobs, -1);
    if (predicted) (*predicted)[i] = image;
  }
  return evaluation;
}

Score segmentAll(const ColorTable& table, SegmentationMode mode,
                 const std::vector<LabelledView>& frames, std::vector<ClassImage>* predicted) {
  const Evaluation e = evaluateAll(table, mode, frames, predicted);
  return {e.meanIou(), e.accuracy()};
}

}  // namespace

Score scoreTable(const ColorTable& table, SegmentationMode mode,
                 const std::vector<LabelledView>& frames) {
  return segmentAll(table, mode, frames, nullptr);
}

Evaluation evaluateTable(const ColorTable& table, SegmentationMode mode,
                         const std::vector<LabelledView>& frames) {
  return evaluateAll(table, mode, frames, nullptr);
}

ColorTable learnTable(const std::vector<LabelledView>& frames, const LearnOptions& options) {
  ColourStatistics statistics;
  for (const LabelledView& f : frames) (void)statistics.add(f.frame, f.truth);
  return statistics.learn(options);
}

std::optional<NextStroke> largestWrongRegion(
    const std::vector<LabelledView>& frames, const std::vector<ClassImage>& predicted,
    const std::set<std::pair<std::size_t, std::size_t>>& stroked) {
  std::optional<NextStroke> best;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const ClassImage& truth = frames[f].truth;
    const ClassImage& pred = predicted[f];
    const int w = truth.width, h = truth.height;
    // Wrong: a class pixel predicted otherwise, or a none pixel given a class (truth of
    // several classes is not judged).
    auto wrong = [&](int x, int y) {
      const ClassBits t = truth.at(x, y);
      return !(t & (t - 1)) && pred.at(x, y) != t;
    };
    std::vector<int> region(std::size_t(w) * std::size_t(h), -1);
    int next = 0;
    for (int y0 = 0; y0 < h; ++y0)
      for (int x0 = 0; x0 < w; ++x0) {
        if (region[std::size_t(y0) * w + x0] >= 0 || !wrong(x0, y0)) continue;
        // The region: its pixels by flood fill, then each one's distance to its edge
        // (a pixel next to another label or the border is at 1) by a second fill.
        const ClassBits label = truth.at(x0, y0);
        std::vector<std::pair<int, int>> pixels{{x0, y0}};
        region[std::size_t(y0) * w + x0] = next;
        for (std::size_t k = 0; k < pixels.size(); ++k) {
          const auto [x, y] = pixels[k];
          for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x - 1, y}, std::pair{x, y + 1},
                                       std::pair{x, y - 1}}) {
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            int& r = region[std::size_t(ny) * w + nx];
            if (r >= 0 || !wrong(nx, ny) || truth.at(nx, ny) != label) continue;
            r = next;
            pixels.push_back({nx, ny});
          }
        }
        const int id = next++;
        if (best && pixels.size() <= best->regionPixels) continue;
        std::vector<int> depth(pixels.size(), 0);
        std::vector<int> depthAt(std::size_t(w) * std::size_t(h), 0);
        std::deque<std::size_t> queue;
        for (std::size_t k = 0; k < pixels.size(); ++k) {
          const auto [x, y] = pixels[k];
          bool edge = false;
          for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x - 1, y}, std::pair{x, y + 1},
                                       std::pair{x, y - 1}})
            edge = edge || nx < 0 || ny < 0 || nx >= w || ny >= h || region[std::size_t(ny) * w + nx] != id;
          if (edge) {
            depthAt[std::size_t(y) * w + x] = 1;
            queue.push_back(k);
          }
        }
        std::vector<std::size_t> indexAt;  // pixel index by position, for the inner fill
        indexAt.assign(std::size_t(w) * std::size_t(h), 0);
        for (std::size_t k = 0; k < pixels.size(); ++k)
          indexAt[std::size_t(pixels[k].second) * w + pixels[k].first] = k;
        while (!queue.empty()) {
          const auto [x, y] = pixels[queue.front()];
          queue.pop_front();
          const int d = depthAt[std::size_t(y) * w + x];
          for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x - 1, y}, std::pair{x, y + 1},
                                       std::pair{x, y - 1}}) {
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const std::size_t at = std::size_t(ny) * w + nx;
            if (region[at] != id || depthAt[at]) continue;
            depthAt[at] = d + 1;
            queue.push_back(indexAt[at]);
          }
        }
        // The innermost pixel not stroked yet; of equals, the first in row order.
        std::optional<std::size_t> inner;
        for (std::size_t k = 0; k < pixels.size(); ++k) {
          const auto [x, y] = pixels[k];
          if (stroked.count({f, std::size_t(y) * std::size_t(w) + std::size_t(x)})) continue;
          if (!inner) {
            inner = k;
            continue;
          }
          const auto [bx, by] = pixels[*inner];
          const int dk = depthAt[std::size_t(y) * w + x], db = depthAt[std::size_t(by) * w + bx];
          if (dk > db || (dk == db && (y < by || (y == by && x < bx)))) inner = k;
        }
        if (!inner) continue;
        best = NextStroke{f, pixels[*inner].first, pixels[*inner].second,
                          label ? __builtin_ctz(label) : kNoClass, pixels.size()};
      }
  }
  return best;
}

SimRun simulateCalibration(CalibrationStrategy strategy, const std::vector<LabelledView>& frames,
                           const std::vector<LabelledView>& heldout, const SimOptions& options,
                           double goalIou, int maxStrokes) {
  SimRun run{strategy, {}, std::nullopt, ColorTable()};
  auto method = makeCalibrationMethod(strategy, options);
  std::vector<ClassImage> predicted;
  std::set<std::pair<std::size_t, std::size_t>> stroked;
  for (int strokes = 0;; ++strokes) {
    SimStep step;
    step.strokes = strokes;
    step.training = segmentAll(method->table(), method->mode(), frames, &predicted);
    if (!heldout.empty()) step.heldout = scoreTable(method->table(), method->mode(), heldout);
    run.steps.push_back(step);
    run.table = method->table();
    if (step.training.meanIou >= goalIou) {
      run.strokesToGoal = strokes;
      break;
    }
    if (strokes >= maxStrokes) break;
    const auto next = largestWrongRegion(frames, predicted, stroked);
    if (!next) break;  // nothing left wrong that a stroke of a class could mend
    stroked.insert({next->frame, std::size_t(next->y) * std::size_t(frames[next->frame].frame.width) +
                                     std::size_t(next->x)});
    method->stroke(frames[next->frame].frame, next->x, next->y, next->classBit);
  }
  return run;
}

LearnedBest learnedBestMeanIou(const std::vector<LabelledView>& frames) {
  const ColorTable learned = learnTable(frames);
  LearnedBest best;
  for (SegmentationMode mode :
       {SegmentationMode::Ambiguous, SegmentationMode::Plain, SegmentationMode::ModeFilter}) {
    const double iou = scoreTable(learned, mode, frames).meanIou;
    if (iou > best.meanIou) best = {iou, mode};
  }
  return best;
}

}  // namespace ctab

// Strokes to calibrate (issue 22): a deterministic simulated user who, starting from an
// empty table on labelled frames, repeats: segment the frames in the method's mode;
// find the largest connected region whose resolved class is wrong against the truth;
// make one stroke of the region's true class at its innermost pixel; until the mean
// IoU (ctab eval's) reaches the goal or the stroke limit. Each method's stroke is a
// real call of the core's paint or sample code, or a re-implementation, from their
// published behaviour, of another team's tool (../shared/spec/anchor-calibrators.md).
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ctab/autocalibration.h"
#include "ctab/color_table.h"
#include "ctab/evaluation.h"
#include "ctab/image.h"
#include "ctab/table_learning.h"
#include "ctab/segmentation.h"

namespace ctab {

enum class CalibrationStrategy {
  Ambiguous,   ///< our brush in add mode (a colour of two classes becomes their set), regions resolved
  Plain,       ///< our brush in replace mode, no resolution
  ModeFilter,  ///< replace mode, 3x3 mode filter
  Autocal,     ///< each stroke one click of the first table from clicks
  SslVision,   ///< SSL-Vision's auto colour calibration: nearest clicked pixel, hue bonus
  Runswift,    ///< rUNSWift offnao: ellipsoid weight per click, argmax
  Bhuman2009,  ///< B-Human's 2009 editor: a cube of +-2 cells around the clicked colour
};

/// @brief All strategies, in the order above; their names as --strategy takes them.
const std::vector<CalibrationStrategy>& allStrategies();
const char* strategyName(CalibrationStrategy strategy);
std::optional<CalibrationStrategy> strategyNamed(const std::string& name);

struct SimOptions {
  double radius = 3;     ///< R: the dab's image radius, pixels (ours and autocal)
  int colourRadius = 1;  ///< C: the brush's colour radius, cells
  AutocalOptions autocal;
};

/// @brief A method's table and its strokes: what one user action does.
class CalibrationMethod {
 public:
  virtual ~CalibrationMethod() = default;
  /// The segmentation mode the method's tables are meant for.
  virtual SegmentationMode mode() const = 0;
  /// One stroke of class `classBit` (kNoClass: none, the method's erasing) at pixel
  /// (x, y) of `frame`.
  virtual void stroke(const ImageView& frame, int x, int y, int classBit) = 0;
  virtual const ColorTable& table() const = 0;
};

std::unique_ptr<CalibrationMethod> makeCalibrationMethod(CalibrationStrategy strategy,
                                                         const SimOptions& options);

/// @brief A frame and its truth (class bitsets; 0: no label), of one size.
struct LabelledView {
  ImageView frame;
  ClassImage truth;
};

/// @brief The mean IoU of a table on labelled frames, by ctab eval's code, and its
/// pixel accuracy.
struct Score {
  double meanIou = 0, accuracy = 0;
};
Score scoreTable(const ColorTable& table, SegmentationMode mode,
                 const std::vector<LabelledView>& frames);
/// @brief The same with every class's scores (ctab eval's Evaluation).
Evaluation evaluateTable(const ColorTable& table, SegmentationMode mode,
                         const std::vector<LabelledView>& frames);
/// @brief ctab learn's table from the frames' truth (its default options unless given).
ColorTable learnTable(const std::vector<LabelledView>& frames, const LearnOptions& options = {});

/// @brief Where the simulated user strokes next: the innermost pixel of the largest
/// 4-connected region of pixels of one true class that the prediction gets wrong (a
/// class pixel classified otherwise, or a none pixel given a class: the user strokes
/// it as none, erasing), over all frames (ties: the first frame, then the first pixel
/// in row order).
/// A user whose stroke left a region wrong strokes it elsewhere next time: pixels in
/// `stroked` (frame, y * width + x) are passed over for the next-innermost one, and a
/// region with every pixel stroked is left.
struct NextStroke {
  std::size_t frame = 0;
  int x = 0, y = 0;
  int classBit = 0;  ///< kNoClass for a region that should be none
  std::size_t regionPixels = 0;
};
std::optional<NextStroke> largestWrongRegion(
    const std::vector<LabelledView>& frames, const std::vector<ClassImage>& predicted,
    const std::set<std::pair<std::size_t, std::size_t>>& stroked = {});

struct SimStep {
  int strokes = 0;
  Score training;
  std::optional<Score> heldout;
};

struct SimRun {
  CalibrationStrategy strategy;
  std::vector<SimStep> steps;          ///< after 0, 1, 2, ... strokes
  std::optional<int> strokesToGoal;    ///< none when the limit came first
  ColorTable table;                    ///< the table the strokes made
  double finalIou() const { return steps.empty() ? 0 : steps.back().training.meanIou; }
};

/// @brief The simulated user of one strategy, from an empty table.
SimRun simulateCalibration(CalibrationStrategy strategy, const std::vector<LabelledView>& frames,
                           const std::vector<LabelledView>& heldout, const SimOptions& options,
                           double goalIou, int maxStrokes);

/// @brief The best mean IoU that ctab learn's table, learned from all the frames' truth
/// with its default options, reaches over the three modes, and in which mode.
struct LearnedBest {
  double meanIou = 0;
  SegmentationMode mode = SegmentationMode::Ambiguous;
};
LearnedBest learnedBestMeanIou(const std::vector<LabelledView>& frames);

/// @brief The runs as a CSV (stroke,strategy,mean_iou,pixel_accuracy,heldout_mean_iou)
/// and as a PNG plot of IoU against strokes with the goal line, both written atomically.
Status writeSimCsv(const std::string& path, const std::vector<SimRun>& runs);
Status writeSimPlot(const std::string& path, const std::vector<SimRun>& runs, double goalIou);

}  // namespace ctab

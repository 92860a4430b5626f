// How good a table is on labelled images: pixel precision, recall and IoU per class,
// pixel accuracy, and whether the ball is found where it is.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "ctab/class_set.h"
#include "ctab/image.h"
#include "ctab/segmentation.h"

namespace ctab {

struct ClassScore {
  std::uint64_t truePositives = 0, falsePositives = 0, falseNegatives = 0;
  double precision() const { return ratio(truePositives, truePositives + falsePositives); }
  double recall() const { return ratio(truePositives, truePositives + falseNegatives); }
  double iou() const {
    return ratio(truePositives, truePositives + falsePositives + falseNegatives);
  }
  bool present() const { return truePositives + falsePositives + falseNegatives > 0; }

 private:
  static double ratio(std::uint64_t a, std::uint64_t b) {
    return b ? static_cast<double>(a) / b : 0.0;
  }
};

struct BallScore {
  int framesWithBall = 0;  ///< frames whose truth has ball pixels
  int found = 0;           ///< ... where the largest ball-class blob lies on the ball
  double errorSum = 0;     ///< centre error in px, summed over the found frames
  int falseAlarms = 0;     ///< frames without a ball where a ball-class blob was seen
  double meanError() const { return found ? errorSum / found : 0.0; }
};

/// @brief Scores of predicted class images against ground truth, summed over frames.
/// Truth and prediction are class bitsets; a predicted ambiguous set matches no class.
struct Evaluation {
  std::array<ClassScore, kMaxClasses> perClass{};
  std::uint64_t pixels = 0, correct = 0;  ///< pixel accuracy = correct / pixels
  BallScore ball;

  /// @brief Adds one frame. blobs are the frame's blobs (for ball detection); the ball
  /// is class bit ballClass (none when negative).
  void add(const ClassImage& predicted, const ClassImage& truth, const std::vector<Blob>& blobs,
           int ballClass);

  double accuracy() const { return pixels ? static_cast<double>(correct) / pixels : 0.0; }
  /// Mean IoU over the classes present in truth or prediction.
  double meanIou() const;
};

/// @brief How to read label images of other datasets: label value -> class set, and
/// how a label file's name follows from its image's. Text, one rule per line:
///   `VALUE CLASS` (CLASS a name of the class set, or none), e.g. `127 white`
///   `suffix FROM TO`: the label's stem is the image's with suffix FROM replaced by TO
/// Without a mapping, label values are class bitsets and stems are equal.
struct TruthMapping {
  std::map<int, ClassBits> values;
  std::string fromSuffix, toSuffix;

  static Result<TruthMapping> parse(const std::string& text, const std::string& path,
                                    const ClassSet& classes);
  std::string truthStem(const std::string& imageStem) const;
  /// Maps a label image in place; the error names an unmapped value and a pixel.
  Status apply(ClassImage& labels, const std::string& path) const;
};

/// @brief Finds and reads the truth of an image: DIR/STEM.pgm or DIR/STEM.png, mapped.
Result<ClassImage> loadTruth(const std::string& dir, const std::string& imageStem,
                             const std::optional<TruthMapping>& mapping);

}  // namespace ctab

// Clicks on frames as calibration samples (issue 22): a JSON list of
// `{"image": ..., "x": ..., "y": ..., "class": ..., "radius": ...}`, images relative to
// the JSON file, each click taking the pixels the editor's default dab of that radius
// takes (the pixels of its disc joined to the clicked one through similar colours).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ctab/autocalibration.h"
#include "ctab/brush_sampling.h"
#include "ctab/class_set.h"
#include "ctab/image_io.h"
#include "ctab/table_document.h"

namespace ctab {

struct ClickSample {
  std::string image;  ///< as written in the file
  double x = 0, y = 0;
  std::string className;
  double radius = 3;
};

/// @brief Parses the JSON list; errors name the file and the sample's index (0 first).
Result<std::vector<ClickSample>> parseClickSamples(const std::string& text, const std::string& path);

/// @brief Reads a frame by its path (image files, or raw frames of a given layout).
using FrameLoader = std::function<Result<LoadedImage>(const std::string& path)>;

/// @brief The pixels each click's dab takes, as colour samples of its class. Images are
/// read once each, relative to the folder of `jsonPath`. Errors (an image that cannot
/// be read, a point outside it, a class not in `classes`) name the file and the
/// sample's index.
Result<std::vector<ColourSample>> samplesFromClicks(const std::vector<ClickSample>& clicks,
                                                    const ClassSet& classes,
                                                    const std::string& jsonPath,
                                                    const FrameLoader& load);

/// @brief One colour sample of class `classBit` per pixel of the mask.
std::vector<ColourSample> colourSamplesOf(const ImageView& image, const PixelMask& pixels,
                                          int classBit);

/// @brief Every colour of every click as a sample of the click's class (none included).
std::vector<ColourSample> samplesOfClicks(const std::vector<CalibrationClick>& clicks);

/// @brief Whether a click made on `clickFrame` is on the open frame `frame`: the same
/// path, or, when no open frame has the click's path (a folder moved to another
/// laptop), the first open frame of the same file name. `openFrames`: every open
/// frame's path, `frame` among them.
bool clickIsOn(const std::string& clickFrame, const std::string& frame,
               const std::vector<std::string>& openFrames);

/// @brief Whether any open frame is the click's (as clickIsOn finds it).
bool clickFrameIsOpen(const std::string& clickFrame, const std::vector<std::string>& openFrames);

/// @brief The click on `frame` nearest to (x, y) within `reach` pixels, if any; a click
/// is on `frame` as clickIsOn says (with no `openFrames`, by its path alone).
std::optional<std::size_t> nearestClick(const std::vector<CalibrationClick>& clicks,
                                        const std::string& frame, double x, double y,
                                        double reach,
                                        const std::vector<std::string>& openFrames = {});

/// @brief A calibration merged into a table: the calibrated cells, and the table's own
/// where the calibration leaves a cell empty.
ColorTable mergeCalibration(const ColorTable& calibrated, const ColorTable& table);

/// @brief What a click would do, told before it is made (and said after it): the cells
/// whose classes it changes and the frame's pixels that hold them.
struct ClickEffect {
  ChangeList cells;  ///< of the table shown: the calibration, merged when merging
  PixelMask pixels;  ///< the frame's pixels whose cell is among them
  std::size_t framePixels = 0;
  double frameShare() const { return framePixels ? double(pixels.count()) / framePixels : 0; }
};

/// @brief The effect of adding `click` to the calibration's samples, on the table
/// shown (the calibration alone, or merged into `mergedInto`) and on `frame`'s pixels.
ClickEffect clickEffect(const Autocalibration& calibration, const ColorTable* mergedInto,
                        const std::vector<ColourSample>& click, const ImageView& frame);

}  // namespace ctab

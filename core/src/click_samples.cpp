#include "ctab/click_samples.h"

#include "json_input.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ctab {
namespace {
std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

Result<std::vector<ClickSample>> parseClickSamples(const std::string& text, const std::string& path) {
  auto parsed = detail::parseJsonText(text, path);
  if (!parsed) return parsed.error();
  const nlohmann::json list = std::move(parsed.value());
  if (!list.is_array()) return fileError(path, "not a JSON list of samples");
  std::vector<ClickSample> clicks;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& s = list[i];
    const std::string at = "sample " + std::to_string(i) + ": ";
    if (!s.is_object()) return fileError(path, at + "not an object");
    ClickSample c;
    for (const char* key : {"image", "class"})
      if (!s.contains(key) || !s[key].is_string())
        return fileError(path, at + "'" + key + "' must be a string");
    for (const char* key : {"x", "y"})
      if (!s.contains(key) || !s[key].is_number())
        return fileError(path, at + "'" + key + "' must be a number");
    c.image = s["image"].get<std::string>();
    c.className = s["class"].get<std::string>();
    c.x = s["x"].get<double>();
    c.y = s["y"].get<double>();
    if (s.contains("radius")) {
      if (!s["radius"].is_number() || s["radius"].get<double>() < 0 || s["radius"].get<double>() > 64)
        return fileError(path, at + "'radius' must be a number from 0 to 64");
      c.radius = s["radius"].get<double>();
    }
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) return fileError(path, at + "x and y must be finite");
    clicks.push_back(std::move(c));
  }
  return clicks;
}

std::vector<ColourSample> colourSamplesOf(const ImageView& image, const PixelMask& pixels,
                                          int classBit) {
  std::vector<ColourSample> out;
  out.reserve(pixels.count());
  for (int y = pixels.top(); y < pixels.top() + pixels.height(); ++y)
    for (int x = pixels.left(); x < pixels.left() + pixels.width(); ++x) {
      if (!pixels.contains(x, y)) continue;
      std::uint8_t p[3];
      pixelAt(image, x, y, p);
      out.push_back({Ycbcr{p[0], p[1], p[2]}, classBit});
    }
  return out;
}

Result<std::vector<ColourSample>> samplesFromClicks(const std::vector<ClickSample>& clicks,
                                                    const ClassSet& classes,
                                                    const std::string& jsonPath,
                                                    const FrameLoader& load) {
  const std::filesystem::path base = std::filesystem::path(jsonPath).parent_path();
  std::map<std::string, LoadedImage> frames;
  std::vector<ColourSample> samples;
  for (std::size_t i = 0; i < clicks.size(); ++i) {
    const ClickSample& c = clicks[i];
    const std::string at = "sample " + std::to_string(i) + ": ";
    // "none": colours to stay unclassified, as the editor's Shift+clicks save them.
    const auto bit = c.className == "none" ? std::optional<int>(kNoClass) : classes.indexOf(c.className);
    if (!bit) {
      std::string names;
      for (const BaseClass& b : classes.all()) names += (names.empty() ? "" : ", ") + b.name;
      return fileError(jsonPath, at + "unknown class '" + c.className + "' (classes: " + names +
                                     ", or none)");
    }
    const std::string image = (std::filesystem::path(c.image).is_absolute() ? std::filesystem::path(c.image)
                                                                             : base / c.image).string();
    auto found = frames.find(image);
    if (found == frames.end()) {
      auto loaded = load(image);
      if (!loaded) return fileError(jsonPath, at + loaded.error().message);
      found = frames.emplace(image, std::move(loaded.value())).first;
    }
    const ImageView& view = found->second.view;
    if (c.x < 0 || c.y < 0 || c.x >= view.width || c.y >= view.height)
      return fileError(jsonPath, at + "point (" + number(c.x) + ", " + number(c.y) +
                                     ") lies outside " + c.image + " (" + std::to_string(view.width) +
                                     "x" + std::to_string(view.height) + ")");
    DabOptions dab;
    dab.radius = c.radius;
    const PixelMask pixels = selectDab(view, c.x, c.y, dab);
    const auto taken = colourSamplesOf(view, pixels, *bit);
    samples.insert(samples.end(), taken.begin(), taken.end());
  }
  return samples;
}

std::vector<ColourSample> samplesOfClicks(const std::vector<CalibrationClick>& clicks) {
  std::vector<ColourSample> samples;
  for (const CalibrationClick& c : clicks)
    for (const Ycbcr& colour : c.colours) samples.push_back({colour, c.classBit});
  return samples;
}

namespace {
std::string fileNameOf(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}
}  // namespace

bool clickIsOn(const std::string& clickFrame, const std::string& frame,
               const std::vector<std::string>& openFrames) {
  if (clickFrame == frame) return true;
  const std::string name = fileNameOf(clickFrame);
  if (name.empty() || name != fileNameOf(frame)) return false;
  for (const std::string& open : openFrames) {
    if (open == clickFrame) return false;  // its own frame is open: not this one
  }
  for (const std::string& open : openFrames)
    if (fileNameOf(open) == name) return open == frame;  // the first of that name
  return false;
}

bool clickFrameIsOpen(const std::string& clickFrame, const std::vector<std::string>& openFrames) {
  for (const std::string& open : openFrames)
    if (clickIsOn(clickFrame, open, openFrames)) return true;
  return false;
}

std::optional<std::size_t> nearestClick(const std::vector<CalibrationClick>& clicks,
                                        const std::string& frame, double x, double y,
                                        double reach, const std::vector<std::string>& openFrames) {
  std::optional<std::size_t> nearest;
  double best = reach;
  for (std::size_t i = 0; i < clicks.size(); ++i) {
    if (!clickIsOn(clicks[i].frame, frame, openFrames)) continue;
    const double d = std::hypot(clicks[i].x - x, clicks[i].y - y);
    if (d <= best) best = d, nearest = i;
  }
  return nearest;
}

ColorTable mergeCalibration(const ColorTable& calibrated, const ColorTable& table) {
  std::vector<ClassBits> cells(calibrated.data(), calibrated.data() + kTableCells);
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (!cells[i]) cells[i] = table.cell(static_cast<std::uint32_t>(i));
  return ColorTable(std::move(cells));
}

ClickEffect clickEffect(const Autocalibration& calibration, const ColorTable* mergedInto,
                        const std::vector<ColourSample>& click, const ImageView& frame) {
  ClickEffect effect;
  for (CellChange c : calibration.changesWith(click)) {
    if (mergedInto) {  // cells the calibration leaves empty show the table's own
      const ClassBits own = mergedInto->cell(c.index);
      c.before = c.before ? c.before : own;
      c.after = c.after ? c.after : own;
      if (c.before == c.after) continue;
    }
    effect.cells.push_back(c);
  }
  effect.framePixels = std::size_t(frame.width) * std::size_t(frame.height);
  effect.pixels = PixelMask(0, 0, frame.width, frame.height);
  if (effect.cells.empty()) return effect;
  std::vector<std::uint8_t> changed(std::size_t(kTableCells), 0);
  for (const CellChange& c : effect.cells) changed[c.index] = 1;
  for (int y = 0; y < frame.height; ++y) {
    if (frame.format == PixelFormat::Ycbcr444) {  // the editor's frames: read in place
      const std::uint8_t* p = frame.row(y);
      for (int x = 0; x < frame.width; ++x, p += 3)
        if (changed[cellIndex(p[0], p[1], p[2])]) effect.pixels.insert(x, y);
      continue;
    }
    for (int x = 0; x < frame.width; ++x) {
      std::uint8_t p[3];
      pixelAt(frame, x, y, p);
      if (changed[cellIndex(p[0], p[1], p[2])]) effect.pixels.insert(x, y);
    }
  }
  return effect;
}

}  // namespace ctab

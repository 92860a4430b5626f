#include "ctab/motion_file.h"

#include "json_input.h"

#include <nlohmann/json.hpp>

#include "ctab/file_io.h"

namespace ctab {
namespace {

using Json = nlohmann::json;

bool number(const Json& j, double& out) {
  if (!j.is_number()) return false;
  out = j.get<double>();
  return std::isfinite(out);
}

Result<Eigen::Matrix3d> matrix(const Json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 9)
    return Error{what + ": expected an array of 9 numbers (row-major)"};
  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i)
    if (!number(j[std::size_t(i)], m(i / 3, i % 3)))
      return Error{what + ": entry " + std::to_string(i) + " is not a finite number"};
  return m;
}

Result<PinholeCamera> camera(const Json& j) {
  PinholeCamera c;
  double w = 0, h = 0;
  bool ok;
  if (j.is_array())
    ok = j.size() == 5 && number(j[0], c.f) && number(j[1], c.cx) && number(j[2], c.cy) &&
         number(j[3], w) && number(j[4], h);
  else
    ok = j.is_object() && j.contains("f") && j.contains("cx") && j.contains("cy") &&
         j.contains("width") && j.contains("height") && number(j["f"], c.f) &&
         number(j["cx"], c.cx) && number(j["cy"], c.cy) && number(j["width"], w) &&
         number(j["height"], h);
  if (!ok)
    return Error{
        "camera: expected {\"f\", \"cx\", \"cy\", \"width\", \"height\"} or [f, cx, cy, W, H]"};
  if (w != std::floor(w) || h != std::floor(h) || std::abs(w) > 1e6 || std::abs(h) > 1e6)
    return Error{"camera: width and height must be whole numbers of pixels"};
  c.width = int(w);
  c.height = int(h);
  return c;
}

}  // namespace

const RollingShutterMotion* MotionFile::find(const std::string& path) const {
  auto it = frames.find(path);
  if (it == frames.end()) {
    const std::size_t slash = path.find_last_of('/');
    it = frames.find(slash == std::string::npos ? path : path.substr(slash + 1));
  }
  return it == frames.end() ? nullptr : &it->second;
}

Result<MotionFile> loadMotionFile(const std::string& path) {
  auto bytes = readFileBytes(path, kMaxTextFileBytes);
  if (!bytes) return bytes.error();
  auto parsed = detail::parseJsonText(std::string(bytes->begin(), bytes->end()), path);
  if (!parsed) return parsed.error();
  Json doc = std::move(parsed.value());
  if (!doc.is_object()) return fileError(path, "must hold a JSON object");
  if (!doc.contains("camera")) return fileError(path, "has no \"camera\"");
  MotionFile file;
  auto cam = camera(doc["camera"]);
  if (!cam) return fileError(path, cam.error().message);
  file.camera = cam.value();
  if (doc.contains("rate") && !number(doc["rate"], file.frameRate))
    return fileError(path, "rate: not a finite number");
  if (doc.contains("ref_fraction") && !number(doc["ref_fraction"], file.refFraction))
    return fileError(path, "ref_fraction: not a finite number");
  if (doc.contains("model")) {
    const auto model = doc["model"].is_string()
                           ? parseCompensationModel(doc["model"].get<std::string>())
                           : std::nullopt;
    if (!model) return fileError(path, "model: must be \"paper\" or \"exact\"");
    file.model = *model;
  }
  // Frames: the "frames" object, and any other top-level object keyed by a file name.
  std::vector<std::pair<std::string, const Json*>> entries;
  if (doc.contains("frames")) {
    if (!doc["frames"].is_object())
      return fileError(path, "frames: must be an object keyed by file name");
    for (const auto& [name, value] : doc["frames"].items())
      entries.emplace_back(name, &value);
  }
  for (const auto& [name, value] : doc.items())
    if (value.is_object() && name != "camera" && name != "frames")
      entries.emplace_back(name, &value);
  for (const auto& [name, value] : entries) {
    const Json& e = *value;
    if (!e.is_object() || !e.contains("r_prev") || !e.contains("r_cur") || !e.contains("dt"))
      return fileError(path, name + ": needs \"r_prev\", \"r_cur\" and \"dt\"");
    MotionSpec spec;
    spec.camera = file.camera;
    spec.frameRate = file.frameRate;
    spec.refFraction = file.refFraction;
    auto prev = matrix(e["r_prev"], "r_prev");
    if (!prev) return fileError(path, name + ": " + prev.error().message);
    auto cur = matrix(e["r_cur"], "r_cur");
    if (!cur) return fileError(path, name + ": " + cur.error().message);
    if (!number(e["dt"], spec.dt)) return fileError(path, name + ": dt: not a finite number");
    spec.rPrev = prev.value();
    spec.rCur = cur.value();
    auto motion = RollingShutterMotion::create(spec);
    if (!motion) return fileError(path, name + ": " + motion.error().message);
    file.frames.emplace(name, motion.value());
  }
  return file;
}

}  // namespace ctab

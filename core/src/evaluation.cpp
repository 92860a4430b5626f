#include "ctab/evaluation.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "ctab/image_io.h"

namespace ctab {

void Evaluation::add(const ClassImage& predicted, const ClassImage& truth,
                     const std::vector<Blob>& blobs, int ballClass) {
  std::uint64_t ballPixels = 0;
  double ballX = 0, ballY = 0;
  int ballX0 = truth.width, ballX1 = -1, ballY0 = truth.height, ballY1 = -1;
  const ClassBits ballBit = ballClass >= 0 ? static_cast<ClassBits>(1u << ballClass) : ClassBits{0};
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x) {
      const ClassBits t = truth.at(x, y), p = predicted.at(x, y);
      ++pixels;
      correct += t == p;
      for (int c = 0; c < kMaxClasses; ++c) {
        const ClassBits bit = static_cast<ClassBits>(1u << c);
        const bool isT = t == bit, isP = p == bit;
        perClass[static_cast<std::size_t>(c)].truePositives += isT && isP;
        perClass[static_cast<std::size_t>(c)].falsePositives += isP && !isT;
        perClass[static_cast<std::size_t>(c)].falseNegatives += isT && !isP;
      }
      if (ballBit && t == ballBit) {
        ++ballPixels;
        ballX += x;
        ballY += y;
        ballX0 = std::min(ballX0, x);
        ballX1 = std::max(ballX1, x);
        ballY0 = std::min(ballY0, y);
        ballY1 = std::max(ballY1, y);
      }
    }
  if (!ballBit) return;
  const Blob* best = nullptr;
  for (const Blob& b : blobs)
    if (b.cls == ballBit && (!best || b.area > best->area)) best = &b;
  if (ballPixels == 0) {
    ball.falseAlarms += best != nullptr;
    return;
  }
  ++ball.framesWithBall;
  if (!best) return;
  const double cx = ballX / ballPixels, cy = ballY / ballPixels;
  // Found: the detected centre lies on the ball (within its bounding box).
  if (best->cx >= ballX0 - 0.5 && best->cx <= ballX1 + 0.5 && best->cy >= ballY0 - 0.5 &&
      best->cy <= ballY1 + 0.5) {
    ++ball.found;
    ball.errorSum +=
        std::sqrt((best->cx - cx) * (best->cx - cx) + (best->cy - cy) * (best->cy - cy));
  }
}

double Evaluation::meanIou() const {
  double sum = 0;
  int n = 0;
  for (const ClassScore& s : perClass)
    if (s.present()) {
      sum += s.iou();
      ++n;
    }
  return n ? sum / n : 0.0;
}

Result<TruthMapping> TruthMapping::parse(const std::string& text, const std::string& path,
                                         const ClassSet& classes) {
  TruthMapping mapping;
  std::istringstream in(text);
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string first, second, third, extra;
    if (!(words >> first)) continue;
    const std::string where = path + ":" + std::to_string(lineNumber);
    if (first == "suffix") {
      if (!(words >> second >> third) || (words >> extra))
        return fileError(where, "expected 'suffix FROM TO'");
      mapping.fromSuffix = second;
      mapping.toSuffix = third;
      continue;
    }
    if (!(words >> second) || (words >> extra)) return fileError(where, "expected 'VALUE CLASS'");
    int value = -1;
    try {
      std::size_t used = 0;
      value = std::stoi(first, &used);
      if (used != first.size()) value = -1;
    } catch (const std::exception&) {
    }
    if (value < 0 || value > 255)
      return fileError(where, "label value '" + first + "' is not 0..255");
    auto bits = classes.parse(second);
    if (!bits) return fileError(where, bits.error().message);
    mapping.values[value] = bits.value();
  }
  if (mapping.values.empty()) return fileError(path, "maps no label values");
  return mapping;
}

std::string TruthMapping::truthStem(const std::string& imageStem) const {
  if (fromSuffix.empty() || imageStem.size() < fromSuffix.size() ||
      imageStem.compare(imageStem.size() - fromSuffix.size(), fromSuffix.size(), fromSuffix) != 0)
    return imageStem;
  return imageStem.substr(0, imageStem.size() - fromSuffix.size()) + toSuffix;
}

Status TruthMapping::apply(ClassImage& labels, const std::string& path) const {
  ClassBits lut[256];
  bool known[256] = {};
  for (const auto& [value, bits] : values) {
    lut[value] = bits;
    known[value] = true;
  }
  for (int y = 0; y < labels.height; ++y)
    for (int x = 0; x < labels.width; ++x) {
      ClassBits& v = labels.at(x, y);
      if (!known[v])
        return fileError(path, "label value " + std::to_string(v) + " at (" + std::to_string(x) +
                                   ", " + std::to_string(y) + ") is not in the mapping");
      v = lut[v];
    }
  return {};
}

Result<ClassImage> loadTruth(const std::string& dir, const std::string& imageStem,
                             const std::optional<TruthMapping>& mapping) {
  const std::string stem = mapping ? mapping->truthStem(imageStem) : imageStem;
  std::string path;
  for (const char* ext : {".pgm", ".png"}) {
    const std::string candidate = dir + "/" + stem + ext;
    if (std::filesystem::exists(candidate)) {
      path = candidate;
      break;
    }
  }
  if (path.empty()) return fileError(dir + "/" + stem + ".pgm", "no such truth file (nor .png)");
  auto labels = loadLabelImage(path);
  if (!labels) return labels.error();
  if (mapping)
    if (Status s = mapping->apply(labels.value(), path); !s) return s.error();
  return labels;
}

}  // namespace ctab

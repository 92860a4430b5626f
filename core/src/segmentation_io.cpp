#include "ctab/segmentation_io.h"

#include <nlohmann/json.hpp>

#include "ctab/image_io.h"

namespace ctab {

namespace {

nlohmann::ordered_json blobsJson(const std::vector<Blob>& blobs, const ClassSet& classes,
                                 const std::vector<Point2>* corrected) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const Blob& b = blobs[i];
    out.push_back({{"class", classes.describe(b.cls)},
                   {"bits", b.cls},
                   {"area", b.area},
                   {"x0", b.x0},
                   {"y0", b.y0},
                   {"x1", b.x1},
                   {"y1", b.y1},
                   {"cx", b.cx},
                   {"cy", b.cy},
                   {"runs", b.runs}});
    if (corrected && i < corrected->size()) {
      out.back()["ccx"] = (*corrected)[i].x;
      out.back()["ccy"] = (*corrected)[i].y;
    }
  }
  return out;
}

}  // namespace

std::string blobsToJson(const std::vector<Blob>& blobs, const ClassSet& classes,
                        const std::vector<Point2>* corrected) {
  return blobsJson(blobs, classes, corrected).dump(1) + "\n";
}

std::string videoFrameJsonLine(std::uint64_t frame, double timeMs, const std::vector<Blob>& blobs,
                               const ClassSet& classes) {
  nlohmann::ordered_json line = {{"frame", frame},
                                 {"time_ms", timeMs},
                                 {"blobs", blobsJson(blobs, classes, nullptr)}};
  return line.dump() + "\n";
}

Status writeSegmentationFiles(const std::string& dir, const std::string& stem,
                              const Segmentation& seg, const ClassSet& classes,
                              const std::vector<Point2>* correctedCentroids) {
  const std::string base = dir + "/" + stem;
  ClassImage resolved;
  renderRuns(seg.runs, seg.width, seg.height, resolved);
  if (Status s = writePgm(base + ".labels.pgm", resolved); !s) return s;
  if (Status s = writePgm(base + ".raw.pgm", seg.rawClasses); !s) return s;
  const std::string json = blobsToJson(seg.blobs, classes, correctedCentroids);
  if (Status s = writeFileAtomically(base + ".blobs.json", Bytes(json.begin(), json.end())); !s)
    return s;
  return writeClassPng(base + ".png", resolved, classes);
}

}  // namespace ctab

#include "ctab/segmentation_io.h"

#include <nlohmann/json.hpp>

#include "ctab/image_io.h"

namespace ctab {

std::string blobsToJson(const std::vector<Blob>& blobs, const ClassSet& classes) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Blob& b : blobs)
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
  return out.dump(1) + "\n";
}

Status writeSegmentationFiles(const std::string& dir, const std::string& stem,
                              const Segmentation& seg, const ClassSet& classes) {
  const std::string base = dir + "/" + stem;
  ClassImage resolved;
  renderRuns(seg.runs, seg.width, seg.height, resolved);
  if (Status s = writePgm(base + ".labels.pgm", resolved); !s) return s;
  if (Status s = writePgm(base + ".raw.pgm", seg.rawClasses); !s) return s;
  const std::string json = blobsToJson(seg.blobs, classes);
  if (Status s = writeFileAtomically(base + ".blobs.json", Bytes(json.begin(), json.end())); !s)
    return s;
  return writeClassPng(base + ".png", resolved, classes);
}

}  // namespace ctab

// The files `ctab segment` writes for one frame (a contract scripts depend on):
//   S.labels.pgm  resolved class bitset per pixel (binary PGM, 0 = none)
//   S.raw.pgm     the raw classes before resolution
//   S.blobs.json  [{"class", "bits", "area", "x0", "y0", "x1", "y1", "cx", "cy", "runs"}],
//                 with "ccx", "ccy" (the centroid corrected for the rolling shutter)
//                 after them when the frame's motion is known
//   S.png         the resolved image in the classes' display colours
// and, for a video, one line per segmented frame of DIR/blobs.jsonl:
//   {"frame": N, "time_ms": T, "blobs": [the S.blobs.json objects]}
#pragma once

#include <string>

#include "ctab/class_set.h"
#include "ctab/compensation.h"
#include "ctab/segmentation.h"

namespace ctab {

/// @brief The blobs as a JSON array, one object per blob, in the segmenter's order;
/// `corrected` (one per blob) adds "ccx" and "ccy".
std::string blobsToJson(const std::vector<Blob>& blobs, const ClassSet& classes,
                        const std::vector<Point2>* corrected = nullptr);

/// @brief One line of blobs.jsonl (compact JSON, ending in a newline): the frame's
/// number in the source (0 first), its time stamp and its blobs.
std::string videoFrameJsonLine(std::uint64_t frame, double timeMs, const std::vector<Blob>& blobs,
                               const ClassSet& classes);

/// @brief Writes the four files of one frame into dir, each atomically.
Status writeSegmentationFiles(const std::string& dir, const std::string& stem,
                              const Segmentation& seg, const ClassSet& classes,
                              const std::vector<Point2>* correctedCentroids = nullptr);

}  // namespace ctab

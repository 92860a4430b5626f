// ctab segment --video FILE|URL: a video or stream segmented frame by frame, one JSON
// line per segmented frame in DIR/blobs.jsonl (and each frame's four files with
// --write-frames). Its frames are exactly those OpenCV's VideoCapture decodes.
#pragma once

#include <cstdint>
#include <string>

#include "ctab/table_document.h"
#include "segment_options.h"

namespace ctab::cli {

struct VideoSegmentOptions {
  std::string source;           ///< --video
  std::uint64_t every = 1;      ///< --every N: frames 0, N, 2N...
  std::uint64_t maxFrames = 0;  ///< --max-frames M: stop after M segmented (0: all)
  bool writeFrames = false;     ///< --write-frames
};

int runSegmentVideo(const VideoSegmentOptions& video, const TableDocument& table,
                    const SegmenterOptions& options, const std::string& out);

}  // namespace ctab::cli

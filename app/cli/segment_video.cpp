#include "segment_video.h"

#include <cstdio>

#include "ctab/file_io.h"
#include "ctab/live/video_reader.h"
#include "ctab/segmentation_io.h"

#include "command.h"

namespace ctab::cli {

int runSegmentVideo(const VideoSegmentOptions& video, const TableDocument& table,
                    const SegmenterOptions& options, const std::string& out) {
  if (video.every == 0) return fail("--every: must be at least 1");
  const SourceSpec spec = classifySource(video.source);
  if (spec.kind == SourceKind::Folder)
    return fail(video.source + ": is a folder; segment its frames as INPUT... instead");
  auto reader = openVideoSource(spec);
  if (!reader) return fail(reader.error().message);
  const SourceInfo& info = reader.value()->info();
  if (info.lossy)
    warn(video.source + ": " + info.codec +
         " is lossy: its colours are not the camera's raw ones; check the table on raw frames");
  const std::string jsonl = out + "/blobs.jsonl";
  // Lines are appended as frames are segmented, so that a long stream can be followed
  // (tail -f); the file is started afresh.
  std::FILE* lines = std::fopen(jsonl.c_str(), "wb");
  if (!lines) return fail(jsonl + ": cannot be written");
  Segmenter segmenter(options);
  Segmentation seg;
  std::uint64_t index = 0, segmented = 0;
  std::string stopped;
  bool failed = false;
  for (;; ++index) {
    if (video.maxFrames && segmented >= video.maxFrames) break;
    CapturedFrame frame;
    const ReadResult r = reader.value()->read(frame);
    if (r.outcome != ReadOutcome::Frame) {
      stopped = r.why;
      failed = r.outcome == ReadOutcome::Failed;
      break;
    }
    if (index % video.every != 0) continue;
    if (Status s = segmenter.segment(frame.view(), table.table, seg); !s) {
      std::fclose(lines);
      return fail(video.source + ": frame " + std::to_string(index) + ": " + s.error().message);
    }
    const std::string line = videoFrameJsonLine(index, frame.sourceMs, seg.blobs, table.classes);
    if (std::fwrite(line.data(), 1, line.size(), lines) != line.size() || std::fflush(lines) != 0) {
      std::fclose(lines);
      return fail(jsonl + ": cannot be written (disk full?)");
    }
    if (video.writeFrames) {
      char stem[32];
      std::snprintf(stem, sizeof stem, "frame_%06llu", static_cast<unsigned long long>(index));
      if (Status s = writeSegmentationFiles(out, stem, seg, table.classes); !s) {
        std::fclose(lines);
        return fail(s.error().message);
      }
    }
    ++segmented;
  }
  std::fclose(lines);
  std::fprintf(stderr, "ctab segment: %llu of %llu frames segmented into %s\n",
               static_cast<unsigned long long>(segmented), static_cast<unsigned long long>(index),
               jsonl.c_str());
  // A file's end is its natural end; a stream that drops before --max-frames is not.
  if (failed) return fail(stopped);
  return kExitOk;
}

}  // namespace ctab::cli

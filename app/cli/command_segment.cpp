// ctab segment: segment frames with a table and write, per input S, S.labels.pgm,
// S.raw.pgm, S.blobs.json and S.png into --out. Inputs run on all cores.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <unistd.h>

#include "ctab/motion_file.h"
#include "ctab/segmentation_io.h"
#include "ctab/table_io.h"

#include "command.h"
#include "frame_input.h"
#include "segment_options.h"
#include "segment_video.h"

namespace ctab::cli {
namespace {

struct SegmentCommandOptions {
  std::string table;
  std::string out;
  std::vector<std::string> inputs;
  SegmentFlags flags;
  FrameOptions frames;
  bool timings = false;
  unsigned jobs = 0;
  std::string motion;  ///< --motion FILE.json: adds corrected centroids
  VideoSegmentOptions video;
};

// The blob centroids of a frame corrected with its motion (nullopt: no motion known).
Result<std::vector<Point2>> correctedCentroids(const Segmentation& seg,
                                               const RollingShutterMotion& motion,
                                               CompensationModel model, const std::string& input) {
  const PinholeCamera& cam = motion.spec().camera;
  if (seg.width != cam.width || seg.height != cam.height)
    return Error{input + ": the frame is " + std::to_string(seg.width) + "x" +
                 std::to_string(seg.height) + ", the motion file's camera " +
                 std::to_string(cam.width) + "x" + std::to_string(cam.height)};
  std::vector<Point2> centroids;
  for (const Blob& b : seg.blobs)
    centroids.push_back({b.cx, b.cy});
  if (Status s = motion.correctAll(centroids, model); !s)
    return Error{input + ": " + s.error().message};
  return centroids;
}

// One line on stderr that counts finished inputs, redrawn in place on a terminal.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(::isatty(STDERR_FILENO) != 0) {}
  void step() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (tty_) std::fprintf(stderr, "\rctab segment: %zu/%zu", done_, total_);
  }
  // Errors and timing lines break the progress line without garbling it.
  void line(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::fprintf(stderr, "%s%s\n", tty_ && done_ ? "\r\033[K" : "", text.c_str());
  }
  void finish(std::size_t failed) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::fprintf(stderr, "%sctab segment: %zu/%zu inputs done, %zu failed\n",
                 tty_ ? "\r\033[K" : "", done_ - failed, total_, failed);
  }

 private:
  std::mutex mutex_;
  std::size_t total_, done_ = 0;
  bool tty_;
};

int runSegment(const SegmentCommandOptions& options) {
  const bool video = !options.video.source.empty();
  if (video && !options.inputs.empty())
    return fail("give frames as INPUT... or a --video, not both");
  if (!video && options.inputs.empty()) return fail("no frames: give INPUT... or --video");
  if (video && !options.motion.empty()) return fail("--motion is for frames given as INPUT...");
  auto format = parseFrameFormat(options.frames);
  if (!format) return fail(format.error().message);
  auto doc = loadTableSpec(options.table);
  if (!doc) return fail(doc.error().message);
  if (video) {
    std::error_code ec;
    std::filesystem::create_directories(options.out, ec);
    if (!std::filesystem::is_directory(options.out))
      return fail(options.out + ": cannot create the output directory" +
                  (ec ? ": " + ec.message() : std::string()));
    return runSegmentVideo(options.video, doc.value(), toOptions(options.flags), options.out);
  }
  // Two inputs with one stem would overwrite each other's outputs.
  std::map<std::string, std::string> stems;
  for (const std::string& input : options.inputs) {
    auto [it, fresh] = stems.emplace(stemOf(input), input);
    if (!fresh)
      return fail(input + ": has the same name as " + it->second + "; both would write " +
                  options.out + "/" + it->first + ".*");
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (!std::filesystem::is_directory(options.out))
    return fail(options.out + ": cannot create the output directory" +
                (ec ? ": " + ec.message() : std::string()));

  std::optional<MotionFile> motions;
  if (!options.motion.empty()) {
    auto file = loadMotionFile(options.motion);
    if (!file) return fail(file.error().message);
    motions = std::move(file.value());
  }
  std::mutex missingMutex;
  std::vector<std::string> missing;  // inputs the motion file has no entry for
  const SegmenterOptions segOptions = toOptions(options.flags);
  const TableDocument& table = doc.value();
  Progress progress(options.inputs.size());
  std::atomic<std::size_t> next{0}, failed{0};
  auto worker = [&] {
    Segmenter segmenter(segOptions);
    Segmentation seg;
    for (std::size_t i; (i = next.fetch_add(1)) < options.inputs.size();) {
      const std::string& input = options.inputs[i];
      Status status;
      auto frame = loadFrame(input, format.value());
      if (!frame) status = frame.error();
      if (status) status = segmenter.segment(frame->view, table.table, seg);
      std::optional<std::vector<Point2>> corrected;
      if (status && motions) {
        if (const RollingShutterMotion* motion = motions->find(input)) {
          auto c = correctedCentroids(seg, *motion, motions->model, input);
          if (c)
            corrected = std::move(c.value());
          else
            status = c.error();
        } else {
          std::lock_guard<std::mutex> lock(missingMutex);
          missing.push_back(input);
        }
      }
      if (status)
        status = writeSegmentationFiles(options.out, stemOf(input), seg, table.classes,
                                        corrected ? &*corrected : nullptr);
      if (!status) {
        ++failed;
        progress.line("ctab: " + status.error().message);
      } else if (options.timings) {
        std::string line = input + ":";
        const auto values = seg.timings.values();
        for (int s = 0; s < StageTimings::kStages; ++s)
          line += " " + std::string(StageTimings::names()[static_cast<std::size_t>(s)]) +
                  "_ms=" + std::to_string(values[static_cast<std::size_t>(s)]);
        line += " total_ms=" + std::to_string(seg.timings.total());
        progress.line(line);
      }
      progress.step();
    }
  };
  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, options.inputs.size()));
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j)
    threads.emplace_back(worker);
  worker();
  for (auto& t : threads)
    t.join();
  if (!missing.empty()) {
    std::sort(missing.begin(), missing.end());
    std::string names;
    for (const std::string& m : missing)
      names += (names.empty() ? "" : ", ") + m;
    progress.line("ctab: warning: " + options.motion + " has no motion for " +
                  std::to_string(missing.size()) +
                  " frame(s), segmented without ccx, ccy: " + names);
  }
  progress.finish(failed);
  return failed ? kExitFailure : kExitOk;
}

}  // namespace

Command addSegmentCommand(CLI::App& app) {
  auto options = std::make_shared<SegmentCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "segment",
      "Segment frames with a colour table. Writes, per input S, into --out: S.labels.pgm "
      "(resolved class bitsets), S.raw.pgm (raw classes), S.blobs.json and S.png. With "
      "--video, one JSON line per segmented frame into --out/blobs.jsonl.");
  sub->add_option("--table", options->table,
                  "Colour table (.ctab, .c64, .raw, .cdt, other teams'); FILE:NAME picks a table "
                  "of a .ctab set")
      ->required();
  sub->add_option("--out", options->out, "Output directory (created if missing)")->required();
  addSegmentFlags(*sub, options->flags, true);
  addFrameOptions(*sub, options->frames);
  sub->add_flag("--timings", options->timings, "Print each input's stage timings on stderr");
  sub->add_option(
      "--motion", options->motion,
      "Camera motion per frame (JSON, see docs/COMPENSATION.md): adds the blobs' centroids "
      "corrected for the rolling shutter, ccx and ccy, to S.blobs.json");
  sub->add_option("--jobs", options->jobs, "Threads (default: all cores)");
  sub->add_option("--video", options->video.source,
                  "A video file or stream URL (what OpenCV's FFmpeg back-end reads: AVI, MP4, "
                  "MKV, HTTP MJPEG, RTSP) instead of INPUT frames");
  sub->add_option("--every", options->video.every, "With --video: segment every Nth frame");
  sub->add_option("--max-frames", options->video.maxFrames,
                  "With --video: stop after M segmented frames (a stream's end)");
  sub->add_flag("--write-frames", options->video.writeFrames,
                "With --video: also write each segmented frame's four files, named "
                "frame_NNNNNN (its number in the video)");
  sub->add_option("INPUT", options->inputs, "Frames: PNG, JPEG, BMP, or raw with --raw");
  return {sub, [options]() { return runSegment(*options); }};
}

}  // namespace ctab::cli

// Recording a live source: every frame written as a lossless PNG of its decoded colours
// (NAME_000001.png, ...) by a thread of its own, so that the capture never waits for
// the disk. Frames wait in memory up to a budget; beyond it they are counted as
// dropped and said, never silently lost.
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "ctab/live/captured_frame.h"
#include "ctab/result.h"

namespace ctab {

/// @brief A frame as a PNG of exactly its decoded colours, written atomically.
Status writeCapturedFrame(const std::string& path, const CapturedFrame& frame);

/// @brief FOLDER/STEM_000042.png for number 42.
std::string numberedFramePath(const std::string& folder, const std::string& stem,
                              std::size_t number);
/// @brief One more than the highest STEM_N.png in the folder (1 when there is none), so
/// that new frames go on after earlier ones, never over them.
std::size_t nextFrameNumber(const std::string& folder, const std::string& stem);

class FrameRecorder {
 public:
  struct Report {
    std::size_t written = 0, dropped = 0;
    std::string firstError;  ///< the first write that failed, one line naming the file
  };

  /// @param folder  where the files go (created if missing)
  /// @param stem    the files' name before the number
  FrameRecorder(std::string folder, std::string stem, std::size_t budgetBytes = 512u << 20);
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// @brief Queues a frame (any thread).
  void add(FramePtr frame);
  /// @brief Writes what waits, ends the thread and says what was done.
  Report finish();
  Report progress() const;
  const std::string& folder() const { return folder_; }

 private:
  void run();
  std::string folder_, stem_;
  std::size_t budget_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<FramePtr> queue_;
  std::size_t queuedBytes_ = 0;
  std::size_t next_ = 1;
  bool finishing_ = false;
  Report report_;
  std::thread thread_;
};

}  // namespace ctab

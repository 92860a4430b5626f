// A live source read in its own thread. Each frame goes into the recorder's history,
// to the frame recorder when one records, and into a one-frame slot where the newest
// wins: the editor takes from it when it is ready for the next, so a slow display
// drops frames, never grows a queue, and the capture rate does not fall. A file is
// played at its own frame rate, paused on request and looped if asked.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ctab/live/frame_ring.h"
#include "ctab/live/video_reader.h"

namespace ctab {

class FrameRecorder;

class LiveCapture {
 public:
  struct Listener {
    /// A frame waits in the slot that was empty: wake the consumer (called on the
    /// capture thread; never after stop() has returned).
    std::function<void()> frameWaiting;
    /// The source ended or failed: one line saying which and why (capture thread).
    std::function<void(const std::string& why, bool failed)> stopped;
  };

  LiveCapture(std::unique_ptr<FrameReader> reader, Listener listener, std::size_t history = 250);
  ~LiveCapture();
  LiveCapture(const LiveCapture&) = delete;
  LiveCapture& operator=(const LiveCapture&) = delete;

  void start();
  /// @brief Ends the thread; no listener call starts after it returns. A reader stuck
  /// in a network read is left to end on its own timeout, not waited for.
  void stop();

  /// @brief The newest frame not yet taken, if any.
  std::optional<FramePtr> takeNewest();
  /// @brief A paced source (a file) waits while paused; a stream or camera goes on,
  /// its frames still recorded, as the world does not pause.
  void setPaused(bool paused);
  void setLooping(bool loop);
  /// @brief Every frame from now on also goes to `recorder` (nullptr: none).
  void setRecorder(std::shared_ptr<FrameRecorder> recorder);

  const SourceInfo& info() const;
  FrameRing& history();
  double captureRate() const;
  std::uint64_t captured() const;
  /// @brief Frames replaced in the slot before the consumer took them.
  std::uint64_t dropped() const;
  /// @brief Frames filled into the buffers of frames let go before (frame_pool.h):
  /// after the first few, all of them.
  std::uint64_t reusedBuffers() const;
  bool running() const;

  struct State;  // shared with the thread, which may outlive a stop() that did not wait

 private:
  std::shared_ptr<State> state_;
};

}  // namespace ctab

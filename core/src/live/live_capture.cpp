#include "ctab/live/live_capture.h"

#include <condition_variable>
#include <mutex>
#include <thread>

#include "ctab/live/frame_pool.h"
#include "ctab/live/frame_recorder.h"
#include "ctab/live/latest_slot.h"
#include "ctab/live/rate_meter.h"

namespace ctab {

struct LiveCapture::State {
  std::unique_ptr<FrameReader> reader;
  SourceInfo info;
  Listener listener;
  FrameRing history;
  std::shared_ptr<FramePool> pool = FramePool::create();
  LatestSlot<FramePtr> slot;
  RateMeter rate;
  std::atomic<std::uint64_t> captured{0};
  std::atomic<bool> running{false};

  std::mutex mutex;  // guards the fields below and every listener call
  std::condition_variable wake;
  bool stopRequested = false;
  bool paused = false;
  bool loop = false;
  bool finished = false;
  std::shared_ptr<FrameRecorder> recorder;
  std::thread thread;

  explicit State(std::size_t frames) : history(frames) {}

  // Calls the listener unless a stop was asked for: once stop() holds the mutex and
  // has set the flag, no call is running and none starts.
  template <class Call>
  void tell(Call&& call) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!stopRequested) call();
  }

  void run() {
    using Clock = std::chrono::steady_clock;
    const double fps = info.fps > 0 ? info.fps : 25.0;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps));
    Clock::time_point due = Clock::now();
    for (std::uint64_t sequence = 0;; ++sequence) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return stopRequested || !(paused && info.paced); });
        if (stopRequested) break;
      }
      std::unique_ptr<CapturedFrame> frame = pool->take();
      ReadResult r = reader->read(*frame);
      if (r.outcome == ReadOutcome::End) {
        bool again;
        {
          std::lock_guard<std::mutex> lock(mutex);
          again = loop;
        }
        if (again && reader->rewind()) {
          --sequence;
          continue;
        }
      }
      if (r.outcome != ReadOutcome::Frame) {
        tell([&] {
          if (listener.stopped) listener.stopped(r.why, r.outcome == ReadOutcome::Failed);
        });
        break;
      }
      frame->sequence = sequence;
      if (!info.paced)
        frame->sourceMs =
            std::chrono::duration<double, std::milli>(frame->decodedAt - startedAt).count();
      FramePtr shared = pool->share(std::move(frame));
      history.push(shared);
      std::shared_ptr<FrameRecorder> rec;
      {
        std::lock_guard<std::mutex> lock(mutex);
        rec = recorder;
      }
      if (rec) rec->add(shared);
      rate.tick(shared->decodedAt);
      ++captured;
      if (slot.put(shared)) tell([&] {
          if (listener.frameWaiting) listener.frameWaiting();
        });
      if (info.paced) {  // a file at its own rate; a late frame does not make the next early
        due = std::max(due + period, Clock::now() - period);
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait_until(lock, due, [&] { return stopRequested; });
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    finished = true;
    running = false;
    wake.notify_all();
  }

  std::chrono::steady_clock::time_point startedAt = std::chrono::steady_clock::now();
};

LiveCapture::LiveCapture(std::unique_ptr<FrameReader> reader, Listener listener, std::size_t history)
    : state_(std::make_shared<State>(history)) {
  state_->info = reader->info();
  state_->reader = std::move(reader);
  state_->listener = std::move(listener);
  state_->loop = state_->info.spec.loop;
}

LiveCapture::~LiveCapture() {
  stop();
}

void LiveCapture::start() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  if (state_->thread.joinable() || state_->finished) return;
  state_->running = true;
  state_->startedAt = std::chrono::steady_clock::now();
  // The thread keeps the state alive, so that a stop() that does not wait for a
  // blocked network read leaves it nothing dangling.
  std::shared_ptr<State> state = state_;
  state_->thread = std::thread([state] { state->run(); });
}

void LiveCapture::stop() {
  std::thread thread;
  bool finished = false;
  {
    std::unique_lock<std::mutex> lock(state_->mutex);
    state_->stopRequested = true;
    state_->wake.notify_all();
    if (!state_->thread.joinable()) return;
    // A frame being read finishes in milliseconds; a stalled stream's read only on its
    // timeout, which the user should not wait for.
    state_->wake.wait_for(lock, std::chrono::milliseconds(500), [&] { return state_->finished; });
    thread = std::move(state_->thread);
    finished = state_->finished;
  }
  if (finished)
    thread.join();
  else
    thread.detach();
}

std::optional<FramePtr> LiveCapture::takeNewest() {
  return state_->slot.take();
}

void LiveCapture::setPaused(bool paused) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->paused = paused;
  state_->wake.notify_all();
}

void LiveCapture::setLooping(bool loop) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->loop = loop;
}

void LiveCapture::setRecorder(std::shared_ptr<FrameRecorder> recorder) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->recorder = std::move(recorder);
}

const SourceInfo& LiveCapture::info() const {
  return state_->info;
}

FrameRing& LiveCapture::history() {
  return state_->history;
}

double LiveCapture::captureRate() const {
  return state_->rate.rate();
}

std::uint64_t LiveCapture::captured() const {
  return state_->captured;
}

std::uint64_t LiveCapture::dropped() const {
  return state_->slot.replaced();
}

std::uint64_t LiveCapture::reusedBuffers() const {
  return state_->pool->reused();
}

bool LiveCapture::running() const {
  return state_->running;
}

}  // namespace ctab

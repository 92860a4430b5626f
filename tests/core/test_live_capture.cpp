// The live capture's rules (issue 23): the newest frame wins the hand-over, so memory
// stays bounded however slow the consumer; the history keeps the last N; rates count
// what a clock says; a file plays at its own rate, pauses and loops.
#include <atomic>
#include <gtest/gtest.h>
#include <thread>

#include "ctab/live/frame_ring.h"
#include "ctab/live/latest_slot.h"
#include "ctab/live/live_capture.h"
#include "ctab/live/rate_meter.h"
#include "live_test_support.h"
#include "test_support.h"

namespace ctab::test {
namespace {

using namespace std::chrono_literals;

template <class Predicate>
bool waitFor(Predicate done, std::chrono::milliseconds limit = 5000ms) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

FramePtr frameNumbered(int n) {
  std::vector<std::uint8_t> rgb(4 * 4 * 3, 0);
  rgb[0] = std::uint8_t(n);
  return std::make_shared<const CapturedFrame>(captureFromPixels(rgb.data(), 4, 4, 12, 3, ChannelOrder::Rgb));
}

TEST(LatestSlot, TheNewestValueWinsAndOnlyAnEmptySlotWakes) {
  LatestSlot<int> slot;
  EXPECT_FALSE(slot.take());
  EXPECT_TRUE(slot.put(1));   // empty: wake the consumer
  EXPECT_FALSE(slot.put(2));  // replaces 1, which nobody took
  EXPECT_FALSE(slot.put(3));
  EXPECT_EQ(slot.take(), std::optional<int>(3));
  EXPECT_FALSE(slot.take());
  EXPECT_EQ(slot.replaced(), 2u);
  EXPECT_TRUE(slot.put(4));
}

TEST(FrameRing, KeepsTheLastFramesOldestFirstAndCountsTheirMemory) {
  FrameRing ring(3);
  for (int i = 0; i < 5; ++i) ring.push(frameNumbered(i));
  const auto frames = ring.snapshot();
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0]->rgb[0], 2);
  EXPECT_EQ(frames[2]->rgb[0], 4);
  EXPECT_EQ(ring.bytes(), 3 * frames[0]->bytes());
  ring.setCapacity(1);
  EXPECT_EQ(ring.snapshot().front()->rgb[0], 4);
  EXPECT_EQ(ring.bytes(), frames[0]->bytes());
  ring.setCapacity(0);
  ring.push(frameNumbered(9));
  EXPECT_EQ(ring.size(), 0u);
  EXPECT_EQ(ring.bytes(), 0u);
}

TEST(RateMeter, CountsTheIntervalsInTheLastSecond) {
  RateMeter meter;
  const auto t0 = RateMeter::Clock::time_point{} + 100s;
  EXPECT_EQ(meter.rate(t0), 0);
  for (int i = 0; i <= 30; ++i) meter.tick(t0 + i * 33333us);
  EXPECT_NEAR(meter.rate(t0 + 1s), 30.0, 0.01);
  // Ten frames a second later on: the window forgets the thirty.
  for (int i = 1; i <= 12; ++i) meter.tick(t0 + 1s + i * 100ms);
  EXPECT_NEAR(meter.rate(t0 + 2200ms), 10.0, 0.01);
  // A source that stopped falls to nothing.
  EXPECT_EQ(meter.rate(t0 + 10s), 0);
}

TEST(LiveCapture, TheConsumerAlwaysTakesTheNewestFrame) {
  auto reader = std::make_unique<GatedReader>(8, 6, false);
  GatedReader* gate = reader.get();
  std::atomic<int> wakes{0};
  LiveCapture capture(std::move(reader), {[&] { ++wakes; }, {}}, 4);
  capture.start();
  gate->allow(10);
  ASSERT_TRUE(waitFor([&] { return capture.captured() == 10; }));
  // Ten frames while nobody took one: one wake, nine replaced, the tenth waits.
  EXPECT_EQ(wakes, 1);
  EXPECT_EQ(capture.dropped(), 9u);
  auto taken = capture.takeNewest();
  ASSERT_TRUE(taken);
  EXPECT_EQ(GatedReader::numberOf(**taken), 9);
  EXPECT_EQ((*taken)->sequence, 9u);
  EXPECT_FALSE(capture.takeNewest());
  gate->allow(1);
  ASSERT_TRUE(waitFor([&] { return wakes == 2; }));
  EXPECT_EQ(GatedReader::numberOf(**capture.takeNewest()), 10);
  // The history holds the last four, oldest first.
  const auto history = capture.history().snapshot();
  ASSERT_EQ(history.size(), 4u);
  EXPECT_EQ(GatedReader::numberOf(*history.front()), 7);
  gate->end();
  capture.stop();
}

TEST(LiveCapture, ASourceFasterThanTheConsumerHoldsBoundedMemory) {
  auto reader = std::make_unique<GatedReader>(64, 48, true);  // as fast as it can
  std::atomic<int> wakes{0};
  LiveCapture capture(std::move(reader), {[&] { ++wakes; }, {}}, 5);
  capture.start();
  // A slow consumer: a take every 20 ms. Each frame it takes is newer than the last,
  // and (as the source runs on) usually one of the very newest.
  std::uint64_t last = 0;
  bool first = true;
  for (int i = 0; i < 15; ++i) {
    std::this_thread::sleep_for(20ms);
    const std::uint64_t before = capture.captured();
    auto frame = capture.takeNewest();
    ASSERT_TRUE(frame);
    EXPECT_GE((*frame)->sequence + 1, before);  // nothing older than what was there
    if (!first) {
      EXPECT_GT((*frame)->sequence, last);
    }
    last = (*frame)->sequence;
    first = false;
  }
  EXPECT_GT(capture.captured(), 100u);  // the capture did not wait for the consumer
  // Nothing but the history and the slot holds a frame: those the history dropped are
  // freed (a queue would keep them).
  std::vector<std::weak_ptr<const CapturedFrame>> watched;
  for (const FramePtr& f : capture.history().snapshot()) watched.push_back(f);
  const std::uint64_t at = capture.captured();
  ASSERT_TRUE(waitFor([&] { return capture.captured() > at + 20; }));
  capture.stop();
  capture.takeNewest();
  for (const auto& w : watched) EXPECT_TRUE(w.expired());
  EXPECT_LE(capture.history().size(), 5u);
}

TEST(LiveCapture, AFilePlaysAtItsOwnRatePausesAndLoops) {
  ScratchDir dir;
  const std::string video = dir.file("ten.avi");
  ASSERT_TRUE(writeSampleVideo(video, 5, 20));  // 5 frames at 20 fps: 0.25 s
  auto reader = openVideoSource(classifySource(video));
  ASSERT_TRUE(reader) << reader.error().message;
  std::atomic<bool> ended{false};
  std::string why;
  LiveCapture capture(std::move(reader.value()),
                      {{}, [&](const std::string& w, bool failed) {
                         why = w;
                         EXPECT_FALSE(failed);
                         ended = true;
                       }});
  const auto start = std::chrono::steady_clock::now();
  capture.start();
  ASSERT_TRUE(waitFor([&] { return ended.load(); }));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(capture.captured(), 5u);
  EXPECT_GE(seconds, 0.2);  // paced: four periods of 50 ms at least, not as fast as decoding
  EXPECT_NE(why.find("ended after 5 frames"), std::string::npos) << why;
  EXPECT_NE(why.find(video), std::string::npos);

  auto again = openVideoSource(classifySource(video));
  ASSERT_TRUE(again);
  LiveCapture looping(std::move(again.value()), {});
  looping.setLooping(true);
  looping.start();
  ASSERT_TRUE(waitFor([&] { return looping.captured() > 7; }));  // past the end, again
  looping.setPaused(true);
  std::this_thread::sleep_for(120ms);  // a frame in flight may still land
  const std::uint64_t paused = looping.captured();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(looping.captured(), paused);
  looping.setPaused(false);
  ASSERT_TRUE(waitFor([&] { return looping.captured() > paused; }));
  looping.stop();
  EXPECT_FALSE(looping.running());
}

}  // namespace
}  // namespace ctab::test

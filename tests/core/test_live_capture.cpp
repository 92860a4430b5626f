// The live capture's rules (issue 23): the newest frame wins the hand-over, so memory
// stays bounded however slow the consumer; the history keeps the last N; rates count
// what a clock says; a file plays at its own rate, pauses and loops.
#include <array>
#include <atomic>
#include <random>
#include <set>
#include <gtest/gtest.h>
#include <thread>

#include "ctab/live/frame_pool.h"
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

TEST(CapturedFrame, EveryLayoutGivesTheDecodersColoursAndTheirSpecYcbcr) {
  // Three or four channels, either order, any width, padded rows; filled into a frame
  // that held a larger one before (its buffers used again).
  std::mt19937 rng(8);
  CapturedFrame into = captureFromPixels(std::vector<std::uint8_t>(64 * 9 * 4, 1).data(), 64, 9,
                                         64 * 4, 4, ChannelOrder::Bgr);
  for (int channels : {3, 4})
    for (ChannelOrder order : {ChannelOrder::Bgr, ChannelOrder::Rgb})
      for (int width : {1, 5, 6, 7, 17, 33}) {
        const int height = 3, stride = width * channels + 3;
        std::vector<std::uint8_t> pixels(std::size_t(stride) * height);
        for (auto& v : pixels) v = std::uint8_t(rng());
        captureFromPixels(pixels.data(), width, height, stride, channels, order, into);
        ASSERT_EQ(into.bgrx.size(), std::size_t(width) * height * 4);
        ASSERT_EQ(into.ycbcr.size(), std::size_t(width) * height * 3);
        for (int y = 0; y < height; ++y)
          for (int x = 0; x < width; ++x) {
            const std::uint8_t* p = &pixels[std::size_t(y) * stride + std::size_t(x) * channels];
            const int ri = order == ChannelOrder::Rgb ? 0 : 2;
            const std::array<std::uint8_t, 3> rgb{p[ri], p[1], p[2 - ri]};
            ASSERT_EQ(into.rgbAt(x, y), rgb) << channels << " channels, width " << width;
            ASSERT_EQ(into.bgrx[(std::size_t(y) * width + x) * 4 + 3], 255);
            std::uint8_t want[3];
            rgbToYcbcr(rgb[0], rgb[1], rgb[2], want);
            const std::uint8_t* got = &into.ycbcr[(std::size_t(y) * width + x) * 3];
            ASSERT_EQ(std::vector<int>(got, got + 3), std::vector<int>(want, want + 3));
          }
      }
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
  EXPECT_EQ(frames[0]->rgbAt(0, 0)[0], 2);
  EXPECT_EQ(frames[2]->rgbAt(0, 0)[0], 4);
  EXPECT_EQ(ring.bytes(), 3 * frames[0]->bytes());
  ring.setCapacity(1);
  EXPECT_EQ(ring.snapshot().front()->rgbAt(0, 0)[0], 4);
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

TEST(FramePool, AFrameLetGoComesBackForTheNextAndOneThatOutlivesThePoolIsFreed) {
  auto pool = FramePool::create(2);
  std::unique_ptr<CapturedFrame> first = pool->take();
  first->bgrx.resize(1000);
  const std::uint8_t* memory = first->bgrx.data();
  FramePtr shared = pool->share(std::move(first));
  FramePtr alsoShown = shared;  // a second holder: nothing comes back yet
  shared.reset();
  EXPECT_EQ(pool->spare(), 0u);
  alsoShown.reset();
  EXPECT_EQ(pool->spare(), 1u);
  std::unique_ptr<CapturedFrame> again = pool->take();
  EXPECT_EQ(again->bgrx.data(), memory);
  EXPECT_EQ(pool->reused(), 1u);
  // No more spares than asked for: the rest are freed.
  std::vector<FramePtr> many;
  for (int i = 0; i < 5; ++i) many.push_back(pool->share(pool->take()));
  many.clear();
  EXPECT_EQ(pool->spare(), 2u);
  // A frame a canvas still shows after its source closed.
  FramePtr kept = pool->share(pool->take());
  pool.reset();
  kept.reset();  // freed, not given back to a pool that is gone (ASan checks)
}

TEST(LiveCapture, AFastSourceFillsTheBuffersOfDroppedFramesAgain) {
  auto reader = std::make_unique<GatedReader>(64, 48, true);
  LiveCapture capture(std::move(reader), {}, 3);
  capture.start();
  std::set<const std::uint8_t*> buffers;
  int taken = 0;
  const auto until = std::chrono::steady_clock::now() + 5s;
  while ((capture.captured() < 200 || taken < 50) && std::chrono::steady_clock::now() < until) {
    if (auto frame = capture.takeNewest()) {
      // A used buffer holds the new frame's pixels, not the old one's.
      ASSERT_EQ(GatedReader::numberOf(**frame), int((*frame)->sequence & 0xFFFF));
      buffers.insert((*frame)->bgrx.data());
      ++taken;
    }
    std::this_thread::sleep_for(1ms);
  }
  capture.stop();
  ASSERT_GE(capture.captured(), 200u);
  // The history's 3, the slot's one, the one shown, one being filled and the spares.
  EXPECT_LE(buffers.size(), 10u) << "of " << taken << " frames taken";
  EXPECT_GE(capture.reusedBuffers() + 10, capture.captured());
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

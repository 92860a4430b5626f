// A warmed-up segmenter allocates nothing per frame: counted by replacing the global
// operator new for this test binary (counting only while a test asks for it).
#include <atomic>
#include <cstdlib>
#include <gtest/gtest.h>
#include <new>

#include "ctab/segmentation.h"

#include "test_support.h"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

namespace {
void* countedAllocation(std::size_t size) noexcept {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size ? size : 1);
}
void* countedOrThrow(std::size_t size) {
  if (void* p = countedAllocation(size)) return p;
  throw std::bad_alloc();
}
}  // namespace

// Every replaceable form that the library may call, so that new and delete pair up.
void* operator new(std::size_t size) {
  return countedOrThrow(size);
}
void* operator new[](std::size_t size) {
  return countedOrThrow(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return countedAllocation(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return countedAllocation(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace ctab {
namespace {

TEST(SegmentationAllocations, TheCounterSeesAllocations) {
  allocations = 0;
  counting = true;
  std::vector<int> v(static_cast<std::size_t>(100 + std::rand() % 10));
  counting = false;
  EXPECT_EQ(allocations.load(), 1);
  EXPECT_GE(v.size(), 100u);
}

TEST(SegmentationAllocations, AWarmedUpSegmenterAllocatesNothingPerFrame) {
  // A noisy frame with ambiguous cells, so that every pass has work.
  std::mt19937 rng(12);
  const ColorTable table = test::randomTable(rng, 7, true, 0.6);
  YcbcrImage image;
  image.width = 160;
  image.height = 120;
  image.pixels.resize(160 * 120 * 3);
  for (auto& b : image.pixels)
    b = static_cast<std::uint8_t>(rng());
  for (SegmentationMode mode :
       {SegmentationMode::Ambiguous, SegmentationMode::Plain, SegmentationMode::ModeFilter}) {
    SegmenterOptions options;
    options.mode = mode;
    Segmenter segmenter(options);
    Segmentation seg;
    ASSERT_TRUE(segmenter.segment(image.view(), table, seg).ok());  // warm-up
    ASSERT_FALSE(seg.blobs.empty());
    allocations = 0;
    counting = true;
    for (int frame = 0; frame < 5; ++frame)
      (void)segmenter.segment(image.view(), table, seg);
    counting = false;
    EXPECT_EQ(allocations.load(), 0) << modeName(mode);
  }
}

}  // namespace
}  // namespace ctab

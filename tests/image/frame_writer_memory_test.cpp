// The FrameWriter's queue is bounded: however far the renderer runs ahead, at most
// queue_capacity + threads images are alive inside the writer, plus the one the caller holds.
// Counted independently of the writer by replacing operator new/delete in this executable and
// tracking live allocations of exactly one frame's pixel size.
#include "image/frame_writer.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

// 199x151x3: no other allocation in the encoder has this size (the odd dimensions keep the PNG
// output buffer's doubling sizes and libpng's row buffers away from it).
constexpr int kWidth = 199, kHeight = 151, kChannels = 3;
constexpr size_t kFrameBytes = size_t{kWidth} * kHeight * kChannels;

std::atomic<int> live_frames{0};
std::atomic<int> peak_frames{0};

// Each block carries its size in a header, so delete can tell frame buffers apart.
constexpr size_t kHeader = alignof(std::max_align_t);

void* counted_new(size_t size) {
  void* block = std::malloc(size + kHeader);
  if (!block) throw std::bad_alloc();
  *static_cast<size_t*>(block) = size;
  if (size == kFrameBytes) {
    const int now = ++live_frames;
    for (int peak = peak_frames.load(); now > peak && !peak_frames.compare_exchange_weak(peak, now);) {}
  }
  return static_cast<char*>(block) + kHeader;
}

void counted_delete(void* p) noexcept {
  if (!p) return;
  void* block = static_cast<char*>(p) - kHeader;
  if (*static_cast<size_t*>(block) == kFrameBytes) --live_frames;
  std::free(block);
}

}  // namespace

void* operator new(size_t size) { return counted_new(size); }
void* operator new[](size_t size) { return counted_new(size); }
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, size_t) noexcept { counted_delete(p); }

namespace flythrough {
namespace {

TEST(FrameWriterMemory, ImagesAliveNeverExceedQueueCapacityPlusThreads) {
  test::ScratchDir dir;
  const int threads = 2, capacity = 3, frames = 300;
  ASSERT_EQ(live_frames.load(), 0);
  {
    // Level 9 + Adaptive: encoding is far slower than making a frame, so the queue is full and
    // submit() blocks for most of the run, the case the bound is about.
    FrameWriter writer({.threads = threads, .queue_capacity = capacity, .png = {9, PngFilter::Adaptive}});
    for (int i = 0; i < frames; ++i) {
      Image image = make_image(kWidth, kHeight, kChannels, static_cast<uint8_t>(i));
      image.pixels[static_cast<size_t>(i) % image.pixels.size()] = 7;  // frames differ
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", i);
      ASSERT_TRUE(writer.submit(dir.file(name), std::move(image)).has_value());
    }
    ASSERT_TRUE(writer.finish().has_value());
    EXPECT_EQ(writer.counts().written, static_cast<uint64_t>(frames));
  }
  EXPECT_EQ(live_frames.load(), 0) << "every frame freed";
  // +1: the frame the caller has made and is blocked submitting.
  EXPECT_LE(peak_frames.load(), capacity + threads + 1);
  // The queue did fill up, so the bound above was actually exercised.
  EXPECT_GE(peak_frames.load(), capacity + 1);
  EXPECT_EQ(test::list_folder(dir.path()).size(), static_cast<size_t>(frames));
}

}  // namespace
}  // namespace flythrough

// FrameWriter: every submitted frame ends up as a complete, decodable file; the first failure stops
// the writer and is reported; limits imposed on the process fail frames cleanly.
#include "image/frame_writer.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <chrono>
#include <csignal>
#include <cstdio>

namespace flythrough {
namespace {

std::string frame_name(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", i);
  return name;
}

// Frame i's content, reproducible from i for checking the files afterwards.
Image frame_content(int i, int channels = 3) { return test::noisy_gradient(24 + i % 5, 16, channels, 1000u + i); }

// Polls `done` for up to 10 s: the failure is recorded by an encoder thread, asynchronously.
template <class F>
bool eventually(F done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

TEST(FrameWriter, TwoHundredFramesOnFourThreadsAllExistDecodeAndLeaveNoTemporaries) {
  test::ScratchDir dir;
  const int frames = 200;
  std::set<std::string> expected_names;
  {
    FrameWriter writer({.threads = 4});
    EXPECT_EQ(writer.threads(), 4);
    EXPECT_EQ(writer.queue_capacity(), 8);
    for (int i = 0; i < frames; ++i) {
      ASSERT_TRUE(writer.submit(dir.file(frame_name(i)), frame_content(i, i % 2 ? 4 : 3)).has_value());
      expected_names.insert(frame_name(i));
    }
    const Status done = writer.finish();
    EXPECT_TRUE(done.has_value()) << test::error_text(done);
    const FrameWriterCounts counts = writer.counts();
    EXPECT_EQ(counts.submitted, 200u);
    EXPECT_EQ(counts.written, 200u);
    EXPECT_EQ(counts.failed + counts.dropped, 0u);
  }
  EXPECT_EQ(test::list_folder(dir.path()), expected_names);
  for (int i = 0; i < frames; ++i) {
    const Result<Image> r = read_png(dir.file(frame_name(i)));
    ASSERT_TRUE(r.has_value()) << r.error().message();
    const Image expected = frame_content(i, i % 2 ? 4 : 3);
    ASSERT_EQ(r->channels, expected.channels) << frame_name(i);
    ASSERT_EQ(r->pixels, expected.pixels) << frame_name(i);
  }
}

TEST(FrameWriter, DefaultsFollowTheHardware) {
  FrameWriter writer;
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  EXPECT_EQ(writer.threads(), std::max(1, hardware));
  EXPECT_EQ(writer.queue_capacity(), 2 * writer.threads());
  EXPECT_TRUE(writer.finish().has_value());
}

TEST(FrameWriter, FirstFailureStopsLaterSubmitsAndIsWhatFinishReturns) {
  test::ScratchDir dir;
  FrameWriter writer({.threads = 2});
  ASSERT_TRUE(writer.submit(dir.file(frame_name(0)), frame_content(0)).has_value());
  const std::string bad = dir.file("missing_folder/" + frame_name(1));
  ASSERT_TRUE(writer.submit(bad, frame_content(1)).has_value());  // fails later, on an encoder thread
  ASSERT_TRUE(eventually([&] { return writer.counts().failed == 1; }));

  Image next = frame_content(2);
  const Status refused = writer.submit(dir.file(frame_name(2)), std::move(next));
  EXPECT_TRUE(test::starts_with_text(
      test::error_text(refused),
      "frame " + dir.file(frame_name(2)) + " not written: an earlier frame failed: " + bad + ": file: cannot write"))
      << test::error_text(refused);
  EXPECT_FALSE(next.pixels.empty()) << "a refused frame stays with the caller";

  const Status done = writer.finish();
  EXPECT_TRUE(
      test::starts_with_text(test::error_text(done), bad + ": file: cannot write: cannot create temporary file "))
      << test::error_text(done);
  EXPECT_NE(test::error_text(done).find("No such file or directory"), std::string::npos) << test::error_text(done);
  EXPECT_EQ(test::error_text(writer.finish()), test::error_text(done)) << "finish() is idempotent";
  EXPECT_EQ(writer.counts().written, 1u);
  EXPECT_EQ(test::list_folder(dir.path()), std::set<std::string>{frame_name(0)});
}

TEST(FrameWriter, SubmitAfterFinishAndMalformedImagesOrOptionsAreRefusedAtOnce) {
  test::ScratchDir dir;
  FrameWriter writer({.threads = 1});
  const std::string path = dir.file("bad.png");
  EXPECT_EQ(test::error_text(writer.submit(path, make_image(4, 4, 1))),
            path + ": file: cannot write: image has 1 channels, expected 3 (RGB) or 4 (RGBA)");
  ASSERT_TRUE(writer.submit(dir.file(frame_name(0)), frame_content(0)).has_value()) << "the writer goes on";
  FrameWriter bad_options({.threads = 1, .png = {.compression_level = 12}});
  EXPECT_EQ(test::error_text(bad_options.submit(path, frame_content(0))),
            path + ": file: cannot write: PNG compression level 12 is outside 0..9");
  ASSERT_TRUE(writer.finish().has_value());
  EXPECT_EQ(test::error_text(writer.submit(dir.file(frame_name(1)), frame_content(1))),
            "frame " + dir.file(frame_name(1)) + " not written: the frame writer was already finished");
  EXPECT_EQ(test::list_folder(dir.path()), std::set<std::string>{frame_name(0)});
}

TEST(FrameWriter, DestructorWritesWhatWasQueued) {
  test::ScratchDir dir;
  {
    FrameWriter writer({.threads = 2, .queue_capacity = 30});
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(writer.submit(dir.file(frame_name(i)), frame_content(i)).has_value());
  }
  EXPECT_EQ(test::list_folder(dir.path()).size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(read_png(dir.file(frame_name(i))).has_value()) << i;
}

TEST(FrameWriter, FileSizeLimitFailsTheRenderCleanly) {
  // In a child with RLIMIT_FSIZE: small frames fit, one large frame does not. The writer must report
  // that frame with the system's reason, refuse later frames, and leave only complete files.
  test::ScratchDir dir;
  const rlim_t limit = 64 * 1024;
  const int big_index = 12;
  const std::string report = test::run_in_child([&]() -> std::string {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit rl{limit, limit};
    if (::setrlimit(RLIMIT_FSIZE, &rl) != 0) return "setrlimit failed";
    FrameWriter writer({.threads = 2});
    int refused = 0;
    for (int i = 0; i < 40; ++i) {
      Image image = i == big_index ? test::noisy_gradient(400, 400, 4, 5) : frame_content(i);
      if (!writer.submit(dir.file(frame_name(i)), std::move(image)).has_value()) ++refused;
      if (i == big_index && !eventually([&] { return writer.counts().failed > 0; })) return "no failure";
    }
    const Status done = writer.finish();
    const FrameWriterCounts c = writer.counts();
    return test::error_text(done) + "\nrefused " + std::to_string(refused) + " submitted " +
           std::to_string(c.submitted) + " written " + std::to_string(c.written) + " failed " +
           std::to_string(c.failed) + " dropped " + std::to_string(c.dropped);
  });
  const std::string big = dir.file(frame_name(big_index));
  EXPECT_TRUE(test::starts_with_text(report, big + ": file: cannot write: writing ")) << report;
  // Frames before the large one left the FIFO queue before it, so they are all written; the 27
  // after it (submitted once the failure was recorded) are refused.
  EXPECT_NE(report.find(": File too large\nrefused 27 submitted 13 written 12 failed 1 dropped 0"), std::string::npos)
      << report;

  std::set<std::string> expected_names;
  for (int i = 0; i < big_index; ++i) expected_names.insert(frame_name(i));
  EXPECT_EQ(test::list_folder(dir.path()), expected_names);
  for (int i = 0; i < big_index; ++i) {
    const Result<Image> r = read_png(dir.file(frame_name(i)));
    ASSERT_TRUE(r.has_value()) << r.error().message();
    EXPECT_EQ(r->pixels, frame_content(i).pixels) << frame_name(i);
  }
}

}  // namespace
}  // namespace flythrough

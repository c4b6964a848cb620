// End-to-end: `flythrough encode FRAMES_DIR -o OUT.mp4` on a 64x36 PNG render (5 fps): the video
// holds every frame of the job at the job's fps, the poses go beside it, and a missing frame is
// exit 2 naming the first gap, before any file is written.
#include "video_tools.h"

#include "image/png_io.h"

#include <gtest/gtest.h>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

class Encode : public NeedsFfmpeg {};

TEST_F(Encode, FolderOfARenderBecomesAVideoOfItsFramesAtItsFps) {
  const fs::path dir = fresh_dir("ft_encode", "whole");
  const fs::path frames = dir / "frames", video = dir / "frames.mp4";
  ASSERT_TRUE(render_pngs(frames, "0-7"));
  const auto r = run_flythrough("encode " + frames.string() + " -o " + video.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = probe(video);
  EXPECT_EQ(info["codec_name"], "h264");
  EXPECT_EQ(info["nb_read_frames"], "8");
  EXPECT_EQ(info["r_frame_rate"], "5/1");  // sequence.json's fps
  EXPECT_NEAR(info["format_duration"].get<double>(), 1.6, 1e-3);
  EXPECT_EQ(slurp(dir / "frames.cameras.json"), slurp(frames / "cameras.json"));
  // Lossless: the last frame decodes to the PNG exactly.
  const fs::path lossless = dir / "frames.mkv";
  ASSERT_EQ(run_flythrough("encode " + frames.string() + " -o " + lossless.string() + " --codec ffv1 --fps 24 --quiet")
                .exit_code,
            0);
  EXPECT_EQ(probe(lossless)["r_frame_rate"], "24/1");
  const auto last = decode_frame(lossless, 7, 64, 36, false);
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->pixels, read_png((frames / "frame_00007.png").string())->pixels);
  fs::remove_all(dir);
}

TEST_F(Encode, MissingFrameIsExit2NamingTheFirstGap) {
  const fs::path dir = fresh_dir("ft_encode", "gap");
  const fs::path frames = dir / "frames", video = dir / "out.mp4";
  ASSERT_TRUE(render_pngs(frames, "0-7"));
  fs::remove(frames / "frame_00003.png");
  fs::remove(frames / "frame_00005.png");
  fs::remove(frames / "frame_00006.png");
  const auto r = run_flythrough("encode " + frames.string() + " -o " + video.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "flythrough: " + frames.string() + ": frames: frame_00003.png is missing, the first gap (3 of 8 " +
                       "frames missing: 3, 5-6); render them into " + frames.string() +
                       " with --frames and --skip-existing\n");
  EXPECT_FALSE(fs::exists(video));
  // Without sequence.json the folder's own frames, first to last, must have no gap either.
  fs::remove(frames / "sequence.json");
  const auto bare = run_flythrough("encode " + frames.string() + " -o " + video.string());
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_NE(bare.err.find("frame_00003.png is missing, the first gap"), std::string::npos) << bare.err;
  fs::remove_all(dir);
}

TEST_F(Encode, FolderWithoutSequenceJsonUsesItsFramesAndFps) {
  const fs::path dir = fresh_dir("ft_encode", "bare");
  const fs::path frames = dir / "frames", video = dir / "out.webm";
  ASSERT_TRUE(render_pngs(frames, "3-6"));
  fs::remove(frames / "sequence.json");
  const auto r = run_flythrough("encode " + frames.string() + " -o " + video.string() + " --fps 12.5 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = probe(video);
  EXPECT_EQ(info["codec_name"], "vp9");  // .webm's default
  EXPECT_EQ(info["nb_read_frames"], "4");
  EXPECT_EQ(info["r_frame_rate"], "25/2");
  EXPECT_NEAR(info["format_duration"].get<double>(), 0.32, 1e-3);
  fs::remove_all(dir);
}

TEST_F(Encode, BadInputsExit2WithOneLine) {
  const fs::path dir = fresh_dir("ft_encode", "bad");
  const fs::path frames = dir / "frames";
  ASSERT_TRUE(render_pngs(frames, "0-1"));
  fs::create_directories(dir / "empty");
  const fs::path alpha = dir / "alpha";
  ASSERT_EQ(run_flythrough("render -o " + alpha.string() + kTiny + " --frames 0 --background transparent").exit_code,
            0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir / "none").string() + " -o " + (dir / "x.mp4").string(), "not a folder of frames"},
      {(dir / "empty").string() + " -o " + (dir / "x.mp4").string(), "no frame_NNNNN.png to encode"},
      {frames.string() + " -o " + (dir / "x.avi").string(), "not a video name: expected .mp4, .mkv, .mov or .webm"},
      {frames.string() + " -o " + (dir / "x.mp4").string() + " --codec nope", "--codec: unknown codec \"nope\""},
      {frames.string() + " -o " + (dir / "x.mp4").string() + " --fps 0", "--fps"},
      {alpha.string() + " -o " + (dir / "x.mp4").string(), "has an alpha channel"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_flythrough("encode " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.mp4"));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

// End-to-end: `flythrough render -o OUT.mp4` and friends, checked the way a player reads the file
// (ffprobe counts frames by decoding) and against the PNG frames of the same render. Renders are
// 64x36 at 5 fps (the default path is then 151 frames), so the whole file runs in seconds.
#include "video_tools.h"

#include "image/png_io.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <iostream>
#include <thread>

extern char** environ;

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

class VideoRender : public NeedsFfmpeg {};

Image png(const fs::path& file) {
  auto image = read_png(file.string());
  EXPECT_TRUE(image.has_value()) << file;
  return image ? *image : Image{};
}

// The same frames rendered as PNGs into `frames` and as a video (with `options`) into `video`: the
// video's probe, or null (and a failure) when a render failed.
nlohmann::json render_pngs_and_video(const fs::path& frames, const fs::path& video, const std::string& spec,
                                     const std::string& options) {
  const auto r = run_flythrough("render -o " + video.string() + kTiny + " --frames " + spec + options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (!render_pngs(frames, spec) || r.exit_code != 0) return nlohmann::json();
  return probe(video);
}

// Lossy H.264 at CRF 18: the first and last frames decode to within 40 dB luma PSNR of the PNG frames
// of the same render (the bar; measured 43 and 48 dB). RGB PSNR is bounded by 4:2:0 chroma
// on a detailed 64x36 frame, not by the encoder: an RGB -> yuv420p -> RGB round trip without any
// encoding (CRF 0) measures 35-37 dB on these frames, CRF 18 gives 33.7 and 36.2 dB, so RGB is held
// to 32 dB. A wrong matrix or range would show as a bias: every channel's mean error stays within
// 1 level.
TEST_F(VideoRender, H264HasTheFramesRateDurationAndColorsAskedForAndMatchesThePngs) {
  const fs::path dir = fresh_dir("ft_video", "h264");
  const fs::path frames = dir / "frames", video = dir / "clip.mp4";
  const auto info = render_pngs_and_video(frames, video, "0-9", "");
  ASSERT_FALSE(info.is_null());
  EXPECT_EQ(info["codec_name"], "h264");
  EXPECT_EQ(info["pix_fmt"], "yuv420p");
  EXPECT_EQ(info["nb_read_frames"], "10");
  EXPECT_EQ(info["r_frame_rate"], "5/1");
  EXPECT_EQ(info["avg_frame_rate"], "5/1");
  EXPECT_NEAR(info["format_duration"].get<double>(), 2.0, 1e-3);  // 10 frames at 5 fps; ms rounding
  EXPECT_EQ(info["color_range"], "tv");
  EXPECT_EQ(info["color_space"], "bt709");
  EXPECT_EQ(info["color_primaries"], "bt709");
  EXPECT_EQ(info["color_transfer"], "bt709");
  for (const int k : {0, 9}) {
    const auto decoded = decode_frame(video, k, 64, 36, true);
    ASSERT_TRUE(decoded.has_value()) << k;
    const Image expected = png(frames / ("frame_0000" + std::to_string(k) + ".png"));
    EXPECT_GE(psnr(*decoded, expected), 32.0) << "frame " << k;
    for (int c = 0; c < 3; ++c) EXPECT_LT(std::abs(channel_bias(*decoded, expected, c)), 1.0) << "frame " << k;
    const auto luma = decode_luma(video, k, 64, 36);
    ASSERT_TRUE(luma.has_value()) << k;
    const double luma_db = psnr(*luma, luma_of(expected)), rgb_db = psnr(*decoded, expected);
    EXPECT_GE(luma_db, 40.0) << "frame " << k;
    std::cout << "frame " << k << ": luma PSNR " << luma_db << " dB, RGB PSNR " << rgb_db << " dB\n";
  }
  // The poses beside it: the same cameras.json as the PNG render of the same frames.
  EXPECT_EQ(slurp(dir / "clip.cameras.json"), slurp(frames / "cameras.json"));
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"clip.cameras.json", "clip.mp4", "frames"}));
  fs::remove_all(dir);
}

// Lossless ffv1 (RGB as bgr0): a clip (--frames 4-9) whose first and last frames are the PNG frames
// 4 and 9 byte for byte.
TEST_F(VideoRender, Ffv1ClipIsExactlyThePngFrames) {
  const fs::path dir = fresh_dir("ft_video", "ffv1");
  const fs::path frames = dir / "frames", video = dir / "clip.mkv";
  const auto info = render_pngs_and_video(frames, video, "4-9", " --codec ffv1");
  ASSERT_FALSE(info.is_null());
  EXPECT_EQ(info["codec_name"], "ffv1");
  EXPECT_EQ(info["pix_fmt"], "bgr0");
  EXPECT_EQ(info["nb_read_frames"], "6");
  EXPECT_NEAR(info["format_duration"].get<double>(), 1.2, 1e-3);
  EXPECT_EQ(info["color_range"], "pc");
  EXPECT_EQ(info["color_space"], "gbr");
  for (const auto& [index, frame] : {std::pair{0, 4}, std::pair{5, 9}}) {
    const auto decoded = decode_frame(video, index, 64, 36, false);
    ASSERT_TRUE(decoded.has_value()) << index;
    EXPECT_EQ(decoded->pixels, png(frames / ("frame_0000" + std::to_string(frame) + ".png")).pixels) << frame;
  }
  fs::remove_all(dir);
}

// The other codecs this libavcodec has, each in a container that holds it: ffprobe names the codec
// and counts the frames asked for.
TEST_F(VideoRender, EveryAvailableCodecWritesTheFramesAskedFor) {
  const fs::path dir = fresh_dir("ft_video", "codecs");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"hevc", "a.mp4"}, {"vp9", "b.webm"}, {"av1", "c.mkv"}, {"prores", "d.mov"}};
  for (const auto& [codec, name] : cases) {
    const auto r = run_flythrough("render -o " + (dir / name).string() + kTiny + " --frames 0-2 --codec " + codec);
    if (r.exit_code == 2 && r.err.find("is not available") != std::string::npos) continue;  // not in this build
    ASSERT_EQ(r.exit_code, 0) << codec << ": " << r.err;
    const auto info = probe(dir / name);
    EXPECT_EQ(info["codec_name"], codec);
    EXPECT_EQ(info["nb_read_frames"], "3") << codec;
    EXPECT_EQ(info["color_primaries"], "bt709") << codec;
    EXPECT_NEAR(info["format_duration"].get<double>(), 0.6, 1e-3) << codec;
  }
  fs::remove_all(dir);
}

// No file is ever under the final name unless it is whole: exit 2 checks happen before any file.
TEST_F(VideoRender, OptionsThatMakeNoSenseForAVideoExit2WithoutAFile) {
  const fs::path dir = fresh_dir("ft_video", "bad");
  const std::string out = " -o " + (dir / "x.mp4").string() + kTiny;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {out + " --chunk 0/2", "--chunk: not with a video output"},
      {out + " --skip-existing", "--skip-existing: not with a video output"},
      {out + " --clean", "--clean: not with a video output"},
      {out + " --background transparent", "a video has no alpha channel"},
      {out + " --crf 52", "--crf: must be in 0..51 for h264, got 52"},
      {out + " --crf x", "--crf"},
      {out + " --preset warp", "--preset: unknown preset \"warp\""},
      {" -o " + (dir / "x.mkv").string() + kTiny + " --codec ffv1 --crf 10",
       "--crf: ffv1 has no constant-quality factor"},
      {out + " --codec vp9 --preset fast", "--preset: applies to h264 and hevc"},
      {out + " --codec mpeg2",
       "--codec: unknown codec \"mpeg2\" (codecs: h264, hevc, vp9, av1, prores, ffv1); available: "},
      {" -o " + (dir / "x.webm").string() + kTiny + " --codec h264", ".webm cannot hold h264"},
      {" -o " + (dir / "x.mp4").string() + " --size 63x36 --quiet", "needs an even width and height, got 63x36"},
      {" -o " + dir.string() + kTiny + " --codec h264", "--codec: applies to a video output"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_flythrough("render" + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.mp4")) << args;
  }
  fs::remove_all(dir);
}

// Runs flythrough with `args` in the background; its stderr goes to `err`.
pid_t start_flythrough(const std::vector<std::string>& args, const fs::path& err) {
  std::vector<std::string> words = {FLYTHROUGH_EXE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, FLYTHROUGH_EXE, &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

bool has_temporary(const fs::path& dir) {
  for (const auto& name : files_in(dir))
    if (name.find(".tmp-") != std::string::npos) return true;
  return false;
}

// SIGINT in the middle: the frames encoded so far are finished into a playable file that holds
// exactly the frames the message names (or, had none been encoded, no file), with their poses;
// never a temporary left or a broken file under the final name.
TEST_F(VideoRender, SigintMidRenderLeavesAPlayableShorterVideo) {
  const fs::path dir = fresh_dir("ft_video", "sigint");
  fs::create_directories(dir);
  const fs::path video = dir / "clip.mp4", err = dir.parent_path() / (dir.filename().string() + ".err");
  // 751 frames at 25 fps: several seconds on any machine, long enough to be interrupted.
  const pid_t pid =
      start_flythrough({"render", "-o", video.string(), "--size", "64x36", "--fps", "25", "--quiet"}, err);
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!has_temporary(dir) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // some frames encoded
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string message = slurp(err);
  fs::remove(err);
  ASSERT_TRUE(WIFEXITED(status)) << message;
  EXPECT_EQ(WEXITSTATUS(status), 130) << message;
  EXPECT_FALSE(has_temporary(dir));
  if (!fs::exists(video)) {
    EXPECT_NE(message.find("no frame was encoded, so no video was written"), std::string::npos) << message;
    return;
  }
  const auto info = probe(video);
  ASSERT_FALSE(info.is_null()) << "the file under the final name does not play";
  const int frames = std::stoi(info["nb_read_frames"].get<std::string>());
  EXPECT_GT(frames, 0);
  EXPECT_LT(frames, 751);
  EXPECT_NE(message.find("interrupted; the " + std::to_string(frames) + " frames encoded so far are finished into"),
            std::string::npos)
      << message;
  EXPECT_NEAR(info["format_duration"].get<double>(), frames / 25.0, 1e-3);
  const auto cameras = nlohmann::json::parse(slurp(dir / "clip.cameras.json"));
  EXPECT_EQ(cameras["frames"].size(), size_t(frames));
  fs::remove_all(dir);
}

// SIGTERM before the first frame (the CLI's test-only start-up hook): exit 143 and no file at all.
TEST_F(VideoRender, SigtermBeforeAnyFrameLeavesNoFile) {
  const fs::path dir = fresh_dir("ft_video", "sigterm");
  const auto r =
      run_program(FLYTHROUGH_HOOKED_EXE, "--signal-at-startup 15 render -o " + (dir / "clip.mp4").string() + kTiny);
  EXPECT_EQ(r.exit_code, 143) << r.err;
  EXPECT_FALSE(fs::exists(dir / "clip.mp4"));
  EXPECT_FALSE(fs::exists(dir / "clip.cameras.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

// End-to-end tests of `flythrough render` through OSMesa at tiny sizes (the embedded default scene,
// 48x27 pixels, 1 fps so the 30 s default path is 31 frames).
#include "run_command.h"

#include "image/png_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const std::string kSmall = " --size 48x27 --fps 1 --samples 2 --quiet";

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("ft_render", name); }

TEST(RenderCommand, ChunksRenderedApartEqualOneRunByteForByte) {
  const fs::path whole = fresh_dir("whole"), parts = fresh_dir("parts");
  ASSERT_EQ(run_flythrough("render -o " + whole.string() + kSmall + " --frames 0-5").exit_code, 0);
  // Two "machines" rendering the chunks of one job, in any order, into one folder.
  ASSERT_EQ(run_flythrough("render -o " + parts.string() + kSmall + " --frames 0-5 --chunk 1/2").exit_code, 0);
  ASSERT_EQ(run_flythrough("render -o " + parts.string() + kSmall + " --frames 0-5 --chunk 0/2").exit_code, 0);
  const auto names = files_in(whole);
  ASSERT_EQ(names.size(), 8u);  // six frames, cameras.json and sequence.json
  EXPECT_EQ(names, files_in(parts));
  for (const auto& name : names) EXPECT_EQ(slurp(whole / name), slurp(parts / name)) << name;
  // cameras.json lists the job's frames (--frames 0-5), so every file_path in it exists.
  const std::string cameras = slurp(whole / "cameras.json");
  EXPECT_NE(cameras.find("frame_00005.png"), std::string::npos);
  EXPECT_EQ(cameras.find("frame_00006.png"), std::string::npos);
  fs::remove_all(whole);
  fs::remove_all(parts);
}

TEST(RenderCommand, FramesAreValidPngsOfTheRequestedSize) {
  const fs::path dir = fresh_dir("png");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 10").exit_code, 0);
  const Result<Image> frame = read_png((dir / "frame_00010.png").string());
  ASSERT_TRUE(frame.has_value()) << frame.error().message();
  EXPECT_EQ(frame->width, 48);
  EXPECT_EQ(frame->height, 27);
  EXPECT_EQ(frame->channels, 3);
  // Not a blank image: the default scene has many colors.
  std::set<int> colors;
  for (size_t i = 0; i + 2 < frame->pixels.size(); i += 3)
    colors.insert(frame->pixels[i] << 16 | frame->pixels[i + 1] << 8 | frame->pixels[i + 2]);
  EXPECT_GT(colors.size(), 50u);
  fs::remove_all(dir);
}

TEST(RenderCommand, TransparentBackgroundWritesStraightAlpha) {
  const fs::path dir = fresh_dir("alpha");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0 --background transparent").exit_code, 0);
  const Result<Image> frame = read_png((dir / "frame_00000.png").string());
  ASSERT_TRUE(frame.has_value()) << frame.error().message();
  ASSERT_EQ(frame->channels, 4);
  // The ground covers the lower half; the sky (top row) is empty: alpha 0 there, 255 below.
  EXPECT_EQ(frame->pixels[3], 0);
  EXPECT_EQ(frame->pixels[(size_t(26) * 48 + 24) * 4 + 3], 255);
  fs::remove_all(dir);
}

TEST(RenderCommand, FramesPastTheEndRenderNothingAndSucceed) {
  const fs::path dir = fresh_dir("past");
  const auto r = run_flythrough("render -o " + dir.string() + " --size 48x27 --fps 1 --frames 100-199");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("nothing to render"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"cameras.json", "sequence.json"}));
  fs::remove_all(dir);
}

TEST(RenderCommand, BadArgumentsAndInputsExit2BeforeRendering) {
  const fs::path dir = fresh_dir("bad");
  const auto file = write_temp("not_a_dir", "x");
  const auto bad_scene = write_temp("bad.glb", "glTF this is not a glb");
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"render -o " + dir.string() + " --frames 5-2", "start is after end"},
      {"render -o " + dir.string() + " --frames x", "--frames"},
      {"render -o " + dir.string() + " --size 0x10", "--size"},
      {"render -o " + dir.string() + " --background purple-ish", "--background"},
      {"render -o " + file.string() + "/sub", "output folder"},
      {"render " + bad_scene.string() + " -o " + dir.string(), bad_scene.string()},
      {"render /nonexistent/scene.glb -o " + dir.string(), "/nonexistent/scene.glb"},
      {"render -o " + dir.string() + " --backend vulkan", "--backend"},
  };
  for (const auto& c : cases) {
    const auto r = run_flythrough(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "frame_00000.png")) << c.args;
  }
  fs::remove_all(dir);
}

TEST(RenderCommand, InterruptKeepsCompleteFramesAndResumeMatchesAFullRun) {
  const fs::path full = fresh_dir("full"), cut = fresh_dir("cut");
  ASSERT_EQ(run_flythrough("render -o " + full.string() + kSmall + " --frames 0-15").exit_code, 0);
  // SIGINT once the third frame exists; the run must stop with 130, leaving only whole frames.
  const std::string script = "bash -c '" + std::string(FLYTHROUGH_EXE) + " render -o " + cut.string() + kSmall +
                             " --frames 0-15 --threads 1 & pid=$!; for i in $(seq 600); do [ -e " +
                             (cut / "frame_00002.png").string() +
                             " ] && break; sleep 0.05; done; kill -INT $pid; wait $pid; exit $?'";
  const int status = std::system(script.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  // 130 when the signal arrived mid-run; 0 only if all 16 frames finished first (a very fast machine).
  ASSERT_TRUE(code == 130 || code == 0) << code;
  for (const auto& name : files_in(cut)) {
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "temporary file left: " << name;
    if (name.rfind("frame_", 0) == 0) {
      EXPECT_TRUE(read_png((cut / name).string()).has_value()) << name;
    }
  }
  if (code == 130) {
    // Fewer than the 16 frames (cameras.json and sequence.json are written before any frame).
    const auto names = files_in(cut);
    EXPECT_LT(std::count_if(names.begin(), names.end(), [](const std::string& n) { return n.rfind("frame_", 0) == 0; }),
              16);
  }
  ASSERT_EQ(run_flythrough("render -o " + cut.string() + kSmall + " --frames 0-15 --skip-existing").exit_code, 0);
  EXPECT_EQ(files_in(full), files_in(cut));
  for (const auto& name : files_in(full)) EXPECT_EQ(slurp(full / name), slurp(cut / name)) << name;
  fs::remove_all(full);
  fs::remove_all(cut);
}

TEST(RenderCommand, FullDiskStopsWithExit1AndNoPartialFile) {
  const fs::path dir = fresh_dir("full_disk");
  fs::create_directories(dir);
  // A 24 KiB file-size limit with SIGXFSZ ignored: writes fail with EFBIG, like a full disk.
  // cameras.json (31 frames) fits; a 320x180 frame of the default scene does not.
  const std::string script = "bash -c 'trap \"\" XFSZ; ulimit -f 24; " + std::string(FLYTHROUGH_EXE) + " render -o " +
                             dir.string() + " --size 320x180 --fps 1 --samples 1 --quiet --frames 0-3 2>" +
                             (dir / "err.txt").string() + "; exit $?'";
  const int status = std::system(script.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(dir / "err.txt");
  EXPECT_NE(err.find("File too large"), std::string::npos) << err;
  for (const auto& name : files_in(dir)) {
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    if (name.rfind("frame_", 0) == 0) {
      EXPECT_TRUE(read_png((dir / name).string()).has_value()) << name;
    }
  }
  fs::remove_all(dir);
}

// The default scene has fully metallic materials: with --environment none a render says once why
// they may look black (no environment lighting), however many frames it draws; --quiet says
// nothing; with the default studio environment there is nothing to say.
TEST(RenderCommand, NotesMetalsWithoutEnvironmentOncePerRun) {
  const fs::path dir = fs::temp_directory_path() / ("ft_metal_" + std::to_string(::getpid()));
  const auto lit = run_flythrough("render -o " + dir.string() + " --frames 0 --size 32x18");
  ASSERT_EQ(lit.exit_code, 0) << lit.err;
  EXPECT_EQ(lit.err.find("note:"), std::string::npos) << lit.err;
  EXPECT_NE(lit.err.find("flythrough: environment \"studio\": "), std::string::npos) << lit.err;
  const auto r = run_flythrough("render -o " + dir.string() + " --frames 0-2 --size 32x18 --environment none");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string note = "flythrough: note: <embedded>/default.glb: 4 of 17 materials are fully metallic";
  const size_t at = r.err.find(note);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(note, at + 1), std::string::npos) << r.err;
  const auto quiet = run_flythrough("render -o " + dir.string() + " --frames 0 --size 32x18 --quiet");
  EXPECT_EQ(quiet.err.find("note:"), std::string::npos) << quiet.err;
  fs::remove_all(dir);
}

TEST(PathCommand, OrbitPathIsAValidClosedPathAroundTheScene) {
  const auto r = run_flythrough("path orbit");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto file = write_temp("orbit.json", r.out);
  const auto sampled = run_flythrough("sample " + file.string() + " --steps 4");
  ASSERT_EQ(sampled.exit_code, 0) << sampled.err;
  EXPECT_NE(r.out.find("\"keyed\""), std::string::npos);  // aimed per knot (orbit_path.h)
  EXPECT_NE(r.out.find("\"closed\": true"), std::string::npos) << r.out.substr(0, 400);
}

}  // namespace
}  // namespace flythrough::test

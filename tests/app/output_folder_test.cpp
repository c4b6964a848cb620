// What `render` does with an output folder that already holds files (issue 13): frames left by a
// longer earlier render are named (and removed only with --clean, only files of our shape),
// --skip-existing keeps only whole frames of the right size, a signal during start-up exits
// 143 with no temporary left, and `compare --diff` replaces nothing but a regular file.
// Tiny renders (48x27, 1 fps, the embedded default: 31 frames) through OSMesa.
#include "run_command.h"

#include "image/png_io.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const std::string kSmall = " --size 48x27 --fps 1 --samples 1";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = test::fresh_dir("ft_outdir", name);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& file, const std::string& text = "x") { std::ofstream(file) << text; }

TEST(OutputFolder, StaleFramesAreNamedAndCleanRemovesOnlyThem) {
  const fs::path dir = fresh_dir("stale");
  // Frames 40-42 and 50 of an earlier, longer render; the default path at 1 fps has 31 (0-30).
  for (const char* name : {"frame_00040.png", "frame_00041.png", "frame_00042.png", "frame_00050.png"})
    touch(dir / name);
  // Not ours: another digit count, an extension render never writes (.jpg and .exr are ours now:
  // --format), another prefix, a notes file.
  for (const char* name : {"frame_0041.png", "frame_00041.tif", "xframe_00041.png", "notes.txt"}) touch(dir / name);
  const auto warned = run_flythrough("render -o " + dir.string() + kSmall + " --frames 0");
  ASSERT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find(
                "flythrough: warning: " + dir.string() +
                ": frames 40-42, 50 are left from an earlier render (this path has 31 frames; --clean removes them)"),
            std::string::npos)
      << warned.err;
  EXPECT_TRUE(fs::exists(dir / "frame_00040.png")) << "without --clean nothing is removed";
  const auto cleaned = run_flythrough("render -o " + dir.string() + kSmall + " --frames 0 --clean");
  ASSERT_EQ(cleaned.exit_code, 0) << cleaned.err;
  EXPECT_NE(cleaned.err.find("removed 4 frames left from an earlier render"), std::string::npos) << cleaned.err;
  EXPECT_EQ(files_in(dir),
            (std::vector<std::string>{"cameras.json", "frame_00000.png", "frame_00041.tif", "frame_0041.png",
                                      "notes.txt", "sequence.json", "xframe_00041.png"}));
  fs::remove_all(dir);
}

TEST(OutputFolder, SkipExistingRerendersTruncatedEmptyAndWrongSizedFrames) {
  const fs::path dir = fresh_dir("skip");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-3 --quiet").exit_code, 0);
  const auto whole = fs::file_size(dir / "frame_00000.png");
  fs::resize_file(dir / "frame_00001.png", fs::file_size(dir / "frame_00001.png") / 2);  // cut by a crash
  fs::resize_file(dir / "frame_00002.png", 0);
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + " --size 24x14 --fps 1 --frames 3 --quiet").exit_code, 0);
  const auto r = run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-3 --skip-existing");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("3 of 31 frames to render"), std::string::npos) << r.err;
  for (const char* name : {"frame_00000.png", "frame_00001.png", "frame_00002.png", "frame_00003.png"}) {
    const Result<Image> frame = read_png((dir / name).string());
    ASSERT_TRUE(frame) << frame.error().message();
    EXPECT_EQ(frame->width, 48) << name;
  }
  EXPECT_EQ(fs::file_size(dir / "frame_00000.png"), whole);
  fs::remove_all(dir);
}

// flythrough_hooked --signal-at-startup N (the CLI's test-only hook) raises the signal just before
// cameras.json is written, the deterministic stand-in for a SIGTERM during a slow start-up: exit 143, no temporary, no frame.
TEST(OutputFolder, SigtermDuringStartupExits143AndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("sigterm");
  for (const auto& [signal, code] : {std::pair{15, 143}, std::pair{2, 130}}) {
    const std::string command = std::string(FLYTHROUGH_HOOKED_EXE) + " --signal-at-startup " + std::to_string(signal) +
                                " render -o " + dir.string() + kSmall + " --frames 0-3 2>/dev/null";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of exiting";
    EXPECT_EQ(WEXITSTATUS(status), code);
    EXPECT_EQ(files_in(dir), std::vector<std::string>{}) << "no cameras.json, frame or temporary";
  }
  fs::remove_all(dir);
}

TEST(OutputFolder, CompareDiffReplacesOnlyARegularFile) {
  const fs::path dir = fresh_dir("diff");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0 --quiet").exit_code, 0);
  const std::string frame = (dir / "frame_00000.png").string();
  const std::string fifo = (dir / "diff.png").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = run_flythrough("compare " + frame + " " + frame + " --diff " + fifo);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "flythrough: " + fifo + ": file: cannot write: a FIFO is in the way (only a regular file is replaced)\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  const auto input = run_flythrough("compare " + fifo + " " + frame);
  EXPECT_EQ(input.err, "flythrough: " + fifo + ": file: is a FIFO, expected a regular PNG file\n") << "must not block";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

// The render-farm commands end to end (docs/farm.md): `render --chunk`, sequence.json, `verify`,
// `frames`, frame-count limits and `--deterministic`, through OSMesa at tiny sizes (the embedded
// default scene, 48x27 pixels, 1 fps: the 30 s default path is 31 frames).
#include "run_command.h"

#include "app/sequence.h"
#include "image/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const std::string kSmall = " --size 48x27 --fps 1 --samples 1 --quiet";

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("ft_farm", name); }

TEST(Verify, ReportsExactlyTheMissingTruncatedAndWrongSizeFrames) {
  const fs::path dir = fresh_dir("verify");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-9").exit_code, 0);
  const auto complete = run_flythrough("verify " + dir.string());
  EXPECT_EQ(complete.exit_code, 0) << complete.err;
  EXPECT_NE(complete.out.find("complete: 10 frames"), std::string::npos) << complete.out;
  fs::remove(dir / "frame_00002.png");  // missing
  const std::string png = slurp(dir / "frame_00005.png");
  std::ofstream(dir / "frame_00005.png", std::ios::binary) << png.substr(0, png.size() / 2);      // truncated
  ASSERT_TRUE(write_png((dir / "frame_00009.png").string(), make_image(24, 27, 3)).has_value());  // wrong size
  const auto r = run_flythrough("verify " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "--frames 2,5,9\n");
  EXPECT_NE(r.err.find("frame_00002.png: missing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("frame_00005.png: does not decode"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("frame_00009.png: is 24x27"), std::string::npos) << r.err;
  // Re-rendering exactly that spec completes the job: the folder keeps the job it records (0-9).
  const std::string before = slurp(dir / "sequence.json");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 2,5,9").exit_code, 0);
  EXPECT_EQ(slurp(dir / "sequence.json"), before);
  const auto done = run_flythrough("verify " + dir.string());
  EXPECT_EQ(done.exit_code, 0) << done.err;
  fs::remove_all(dir);
}

TEST(Verify, ChecksGivenInputsAndCannotCheckWithoutARecord) {
  const fs::path dir = fresh_dir("inputs");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-1").exit_code, 0);
  const fs::path path = fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json";
  const fs::path scene = fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.glb";
  // The same bytes as the embedded defaults: the hashes match, and so does cameras.json.
  const auto same = run_flythrough("verify " + dir.string() + " " + scene.string() + " " + path.string());
  EXPECT_EQ(same.exit_code, 0) << same.err;
  const auto other = write_temp("other.path.json", slurp(path) + "\n");  // one byte more
  const auto differs = run_flythrough("verify " + dir.string() + " " + scene.string() + " " + other.string());
  EXPECT_EQ(differs.exit_code, 1);
  EXPECT_NE(differs.err.find("rendered from path"), std::string::npos) << differs.err;
  const auto none = run_flythrough("verify " + fresh_dir("nothing").string());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("sequence.json"), std::string::npos) << none.err;
  fs::remove_all(dir);
}

// A job rendered with --arc-length records it, and verify rebuilds the path with it: its cameras
// (the default path's, through a coarse table) differ from the path's own method's in the last digits.
TEST(Verify, UsesTheArcLengthMethodTheJobRecords) {
  const fs::path dir = fresh_dir("arc-length");
  const std::string method = "chord-table:8:linear";
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-3 --arc-length " + method).exit_code, 0);
  const Result<SequenceRecord> record = read_sequence_json((dir / "sequence.json").string());
  ASSERT_TRUE(record) << record.error().message();
  EXPECT_NE(record->arc_length.find("chord-table"), std::string::npos) << record->arc_length;
  const fs::path path = fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json";
  const fs::path scene = fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.glb";
  const auto same = run_flythrough("verify " + dir.string() + " " + scene.string() + " " + path.string());
  EXPECT_EQ(same.exit_code, 0) << same.err;
  // The record is what verify goes by: without it, the path's own method gives other cameras.
  std::string text = slurp(dir / "sequence.json");
  const std::size_t line = text.find("  \"arc_length\"");  // keys are sorted: it comes first
  ASSERT_NE(line, std::string::npos) << text;
  text.erase(line, text.find('\n', line) + 1 - line);
  std::ofstream(dir / "sequence.json", std::ios::binary) << text;
  const auto without = run_flythrough("verify " + dir.string() + " " + scene.string() + " " + path.string());
  EXPECT_EQ(without.exit_code, 1) << without.err;
  EXPECT_NE(without.err.find("cameras.json: does not match"), std::string::npos) << without.err;
  fs::remove_all(dir);
}

TEST(Chunks, SequenceJsonRecordsTheJobNotTheChunk) {
  const fs::path dir = fresh_dir("record");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-20:2 --chunk 2/3").exit_code, 0);
  const auto record = read_sequence_json((dir / "sequence.json").string());
  ASSERT_TRUE(record.has_value()) << record.error().message();
  EXPECT_EQ(record->frames, "0-20:2");
  EXPECT_EQ(record->frame_count, 11);
  EXPECT_EQ(record->grid_frames, 31);
  EXPECT_EQ(record->scene.name, "(embedded default scene)");
  EXPECT_EQ(record->path.name, "(embedded default path)");
  // Chunk 2 of 3 of 11 frames holds the last 3 (sizes 4, 4, 3): 16, 18, 20.
  EXPECT_TRUE(fs::exists(dir / "frame_00016.png"));
  EXPECT_TRUE(fs::exists(dir / "frame_00020.png"));
  EXPECT_FALSE(fs::exists(dir / "frame_00014.png"));
  fs::remove_all(dir);
}

TEST(Chunks, SchedulerVariablesAreUsedOnlyWithChunkAuto) {
  const fs::path dir = fresh_dir("auto");
  const std::string env = "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 ";
  // run_flythrough puts the binary first; `env` sets the variables for it here.
  const std::string exe = FLYTHROUGH_EXE;
  const auto quiet_run = [&](const std::string& args) {
    const std::string out = (dir.string() + ".log");
    const int status = std::system(("env " + env + exe + " " + args + " >/dev/null 2>" + out).c_str());
    return std::make_pair(WEXITSTATUS(status), slurp(out));
  };
  fs::remove_all(dir);
  const auto [code, log] = quiet_run("render -o " + dir.string() + " --size 48x27 --fps 1 --frames 0-3 --samples 1");
  EXPECT_EQ(code, 0) << log;
  EXPECT_NE(log.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << log;
  EXPECT_NE(log.find("ignored"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(dir / "frame_00000.png"));  // the whole job
  fs::remove_all(dir);
  const auto [auto_code, auto_log] =
      quiet_run("render -o " + dir.string() + " --size 48x27 --fps 1 --frames 0-3 --samples 1 --chunk auto");
  EXPECT_EQ(auto_code, 0) << auto_log;
  EXPECT_FALSE(fs::exists(dir / "frame_00001.png"));  // chunk 1 of 2: frames 2 and 3
  EXPECT_TRUE(fs::exists(dir / "frame_00002.png"));
  EXPECT_TRUE(fs::exists(dir / "frame_00003.png"));
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

TEST(FramesCommand, PrintsOneSpecPerChunk) {
  const auto r = run_flythrough("frames --fps 1 --chunks 4");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0-7\n8-15\n16-23\n24-30\n");  // 31 frames: 8, 8, 8, 7
  const auto stepped = run_flythrough("frames --fps 1 --frames 0-30:10 --chunks 3");
  EXPECT_EQ(stepped.out, "0,10\n20\n30\n");  // 4 frames: 2, 1, 1 (a pair of non-neighbours is a list)
}

// A grid past the stated limit (1e9 frames) is a one-line exit-2 error naming duration, fps and
// count; a 10^8-frame grid is fine, and --frames 0 of it costs one frame, not the grid.
TEST(FrameCounts, HugeGridsAreRefusedAndLargeOnesCostOnlyTheirSelection) {
  const fs::path path = fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json";
  std::string text = slurp(path);
  const auto with_duration = [&](const std::string& duration) {
    std::string t = text;
    t.replace(t.find("\"duration\": 30"), 14, "\"duration\": " + duration);
    return t;
  };
  const auto huge = write_temp("huge.path.json", with_duration("1e300"));
  const auto r = run_flythrough("render " + huge.string() + " -o " + fresh_dir("huge").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("duration 1e+300 s at 30 fps"), std::string::npos) << r.err;
  const auto long_path = write_temp("long.path.json", with_duration("1e9"));
  const auto fast =
      run_flythrough("render " + long_path.string() + " -o " + fresh_dir("fast").string() + " --fps 1000");
  EXPECT_EQ(fast.exit_code, 2) << fast.err;
  EXPECT_NE(fast.err.find("at 1000 fps is 1e+12 frames; at most 1000000000"), std::string::npos) << fast.err;
  // 3333334 s at 30 fps: 100000021 frames, nine-digit names.
  const auto big = write_temp("big.path.json", with_duration("3333334"));
  const fs::path dir = fresh_dir("big");
  const auto one =
      run_flythrough("render " + big.string() + " -o " + dir.string() + " --size 48x27 --samples 1 --frames 0 --quiet");
  EXPECT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "frame_000000000.png"));
  EXPECT_LT(fs::file_size(dir / "cameras.json"), 2000u);  // one frame's pose, not 10^8
  fs::remove_all(dir);
}

// --deterministic must equal a run with the variables set by hand, and must actually reach
// llvmpipe: its renderer string reports the pinned 128-bit vectors.
TEST(Deterministic, SameBytesAsTheVariablesSetByHand) {
  const fs::path pinned = fresh_dir("pinned"), by_hand = fresh_dir("by_hand");
  const std::string args = " --size 96x54 --fps 1 --frames 3,17";
  const auto r = run_flythrough("render -o " + pinned.string() + args + " --deterministic");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("128 bits"), std::string::npos) << r.err;
  const std::string command = "env GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 LP_NATIVE_VECTOR_WIDTH=128 " +
                              std::string(FLYTHROUGH_EXE) + " render -o " + by_hand.string() + args + " --quiet";
  ASSERT_EQ(std::system(command.c_str()), 0);
  for (const char* name : {"frame_00003.png", "frame_00017.png", "cameras.json", "sequence.json"})
    EXPECT_EQ(slurp(pinned / name), slurp(by_hand / name)) << name;
  fs::remove_all(pinned);
  fs::remove_all(by_hand);
}

}  // namespace
}  // namespace flythrough::test

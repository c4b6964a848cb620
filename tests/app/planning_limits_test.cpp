// Issue 27 (hostile inputs, round 3), the planning commands: frame sets stay lazy (FrameSet), a
// hostile sequence.json is refused naming its key, a planted frame is judged from its header, and
// the fps rule is one range for every command and file.
#include "run_command.h"

#include "app/frame_spec.h"
#include "app/sequence.h"
#include "image/image_header.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const std::string kSmall = " --size 48x27 --fps 1 --samples 1 --quiet";
fs::path fresh_dir(const std::string& name) { return test::fresh_dir("ft_planning", name); }

// The old rule, one std::set of every frame, against the lazy set: random specs with a fixed seed.
TEST(FrameSetLazy, MatchesTheListOfEveryFrame) {
  std::mt19937 random(27);
  for (int round = 0; round < 400; ++round) {
    std::string spec;
    std::set<int> expected;
    const int count = 1 + int(random() % 300);
    for (int item = 0, items = 1 + int(random() % 5); item < items; ++item) {
      const int a = int(random() % 320), b = a + int(random() % 60), step = 1 + int(random() % 7);
      spec += (spec.empty() ? "" : ",") + std::to_string(a) + "-" + std::to_string(b) + ":" + std::to_string(step);
      for (int f = a; f <= b && f < count; f += step) expected.insert(f);
    }
    const auto set = parse_frame_spec(spec, count);
    ASSERT_TRUE(set) << spec;
    const std::vector<int> list(expected.begin(), expected.end());
    EXPECT_EQ(set->to_vector(), list) << spec;
    EXPECT_EQ(set->size(), (long long)list.size()) << spec;
    const auto back = parse_frame_spec(frame_spec_text(*set).empty() ? "0-0:1" : frame_spec_text(*set), count);
    if (!list.empty()) EXPECT_EQ(back->to_vector(), list) << spec;
  }
}

TEST(FrameSetLazy, AGridOfABillionFramesIsOneRun) {
  const auto set = parse_frame_spec("0-999999999", 1'000'000'000);
  ASSERT_TRUE(set);
  EXPECT_EQ(set->runs().size(), 1u);
  EXPECT_EQ(set->size(), 1'000'000'000);
  EXPECT_EQ(frame_spec_text(*set), "0-999999999");
  EXPECT_TRUE(set->includes(*parse_frame_spec("5,7-9,999999999", 1'000'000'000)));
}

TEST(FrameSetLazy, IrregularOverlapsAreRefusedNotHeld) {
  const auto set = parse_frame_spec("0-999999999:2,1-999999999:3", 1'000'000'000);
  ASSERT_FALSE(set);
  EXPECT_NE(set.error().what.find("runs of frames"), std::string::npos) << set.error().what;
}

TEST(PlanningCommands, HugeGridsCostNoListOfFrames) {
  // 10^9 frames at 1000 fps: a path of 10^6 s.
  std::string text = slurp(fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json");
  text.replace(text.find("\"duration\": 30"), 14, "\"duration\": 999999");
  const auto path = write_temp("planning-huge.path.json", text);
  const auto frames = run_flythrough("frames " + path.string() + " --fps 1000 --chunks 2");
  EXPECT_EQ(frames.exit_code, 0) << frames.err;
  EXPECT_EQ(frames.out, "0-499999500\n499999501-999999000\n");
  const auto exported = run_flythrough("export " + path.string() + " --to transforms -o " +
                                       (fresh_dir("export") / "t.json").string() + " --fps 1000");
  EXPECT_EQ(exported.exit_code, 2) << exported.err;
  EXPECT_EQ(count_lines(exported.err), 1) << exported.err;
  EXPECT_NE(exported.err.find("at most 1000000"), std::string::npos) << exported.err;
}

TEST(PlanningCommands, EmptyFramesAndChunksWithoutChunkAreRefused) {
  EXPECT_EQ(run_flythrough("frames --frames '' --chunks 2").exit_code, 2);
  EXPECT_EQ(run_flythrough("render --frames '' -o " + fresh_dir("empty").string()).exit_code, 2);
  const auto chunks = run_flythrough("render --chunks 4 -o " + fresh_dir("chunks").string());
  EXPECT_EQ(chunks.exit_code, 2) << chunks.err;
  EXPECT_NE(chunks.err.find("--chunks: only with --chunk auto"), std::string::npos) << chunks.err;
}

TEST(PlanningCommands, FpsIsOneRangeEverywhere) {
  const std::string path = (fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json").string();
  const std::string video = (fresh_dir("fps") / "x.mp4").string();
  for (const std::string& command :
       std::vector<std::string>{"render -o " + video + " --frames 0", "frames --chunks 1", "sample " + path}) {
    const auto r = run_flythrough(command + " --fps 1e-6");
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("--fps: must be in 0.001..1000"), std::string::npos) << r.err;
  }
}

// A rendered job whose sequence.json is then damaged key by key: encode and verify refuse it (exit
// 2, one line naming the key), never encode or call it complete.
TEST(SequenceRecord, HostileValuesAreRefusedByEncodeAndVerify) {
  const fs::path dir = fresh_dir("record");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-1").exit_code, 0);
  const std::string good = slurp(dir / "sequence.json");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    std::ofstream(dir / "sequence.json", std::ios::binary) << t;
  };
  const std::vector<std::array<std::string, 3>> cases = {
      {"\"fps\": 1.0", "\"fps\": 0", "/fps"},
      {"\"fps\": 1.0", "\"fps\": -30", "/fps"},
      {"\"fps\": 1.0", "\"fps\": 1e300", "/fps"},
      {"\"fps\": 1.0", "\"fps\": 1e-300", "/fps"},
      {"\"w\": 48", "\"w\": 1e300", "/w"},
      {"\"w\": 48", "\"w\": 100000", "/w"},
      {"\"frame_count\": 2", "\"frame_count\": 3", "/frames"},
      {"\"grid_frames\": 31", "\"grid_frames\": -1", "/grid_frames"}};
  for (const auto& [from, to, key] : cases) {
    with(from, to);
    for (const std::string command :
         {"verify " + dir.string(), "encode " + dir.string() + " -o " + (dir / "v.mp4").string() + " --quiet"}) {
      const auto r = run_flythrough(command);
      EXPECT_EQ(r.exit_code, 2) << to << ": " << command << ": " << r.err;
      EXPECT_EQ(count_lines(r.err), 1) << r.err;
      EXPECT_NE(r.err.find("sequence.json: " + key + ": "), std::string::npos) << to << ": " << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));
  fs::remove_all(dir);
}

// A JPEG planted under a frame's name declaring 60000x60000 pixels: both --skip-existing and verify
// judge it from its header (wrong size) without decoding it.
TEST(PlantedFrames, AHugeDeclaredJpegIsABadFrameFromItsHeader) {
  const fs::path dir = fresh_dir("planted");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-2 --format jpeg").exit_code, 0);
  std::string jpeg = slurp(dir / "frame_00001.jpg");
  const size_t sof = jpeg.find("\xff\xc0");
  ASSERT_NE(sof, std::string::npos);
  jpeg[sof + 5] = char(0xea), jpeg[sof + 6] = char(0x60);  // height 60000
  jpeg[sof + 7] = char(0xea), jpeg[sof + 8] = char(0x60);  // width 60000
  std::ofstream(dir / "frame_00001.jpg", std::ios::binary) << jpeg;
  const auto header = read_image_header((dir / "frame_00001.jpg").string());
  ASSERT_TRUE(header) << header.error().message();
  EXPECT_EQ(header->width, 60000);
  const auto verify = run_flythrough("verify " + dir.string());
  EXPECT_EQ(verify.exit_code, 1) << verify.err;
  EXPECT_EQ(verify.out, "--frames 1\n");
  EXPECT_NE(verify.err.find("is 60000x60000"), std::string::npos) << verify.err;
  const auto again =
      run_flythrough("render -o " + dir.string() + kSmall + " --frames 0-2 --format jpeg --skip-existing");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(run_flythrough("verify " + dir.string()).exit_code, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

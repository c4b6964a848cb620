// The messages of misuse and hostile input through the built binary (issue 13): each is one line
// "flythrough: FILE: WHERE: WHAT" (or "--option: WHAT"), exit 2, and writes nothing. Exact text
// where the text is the point; no tolerance applies.
#include "run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = FLYTHROUGH_SOURCE_DIR;
const std::string kScene = kSource + "/scenes/test/course.gltf";
const std::string kPath = kSource + "/tests/robustness/corpus/kinds/path.json";

// The one line on stderr of a run that must fail with exit 2.
std::string refusal(const std::string& args) {
  const auto r = run_flythrough(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << args << "\n" << r.err;
  return r.err.empty() ? r.err : r.err.substr(0, r.err.size() - 1);
}

TEST(Messages, UnknownCommandSuggestsTheClosest) {
  EXPECT_EQ(refusal("rendr"),
            "flythrough: unknown command \"rendr\" (did you mean \"render\"?); commands: render, "
            "check, sample, path, compare, view, verify, frames, encode, export (see flythrough --help)");
  EXPECT_EQ(refusal("chek").substr(0, 60), "flythrough: unknown command \"chek\" (did you mean \"check\"?); ");
  EXPECT_EQ(
      refusal("frobnicate"),
      "flythrough: unknown command \"frobnicate\"; commands: render, check, sample, path, compare, view, verify, frames, encode, export (see flythrough --help)");
  EXPECT_EQ(refusal("path orbt"),
            "flythrough: unknown command \"path orbt\" (did you mean \"path orbit\"?); commands: orbit, "
            "from-gltf, from-nerfstudio, from-transforms (see flythrough path --help)");
}

// An unknown option names itself and the command's closest option: a typo (two edits at most), a
// unique prefix, or the name another tool gives it (--resolution is --size in ffmpeg's sense).
TEST(Messages, UnknownOptionSuggestsTheClosest) {
  EXPECT_EQ(refusal("render --resolution 640x360"),
            "flythrough: unknown option \"--resolution\" (did you mean \"--size\"?) (see flythrough render --help)");
  EXPECT_EQ(refusal("render --szie 640x360"),
            "flythrough: unknown option \"--szie\" (did you mean \"--size\"?) (see flythrough render --help)");
  EXPECT_EQ(refusal("view --environ studio"),
            "flythrough: unknown option \"--environ\" (did you mean \"--environment\"?) (see flythrough view --help)");
  EXPECT_EQ(refusal("sample " + kPath + " --framerate 24"),
            "flythrough: unknown option \"--framerate\" (did you mean \"--fps\"?) (see flythrough sample --help)");
  EXPECT_EQ(refusal("path orbit --sene 1"),
            "flythrough: unknown option \"--sene\" (did you mean \"--scene\"?) (see flythrough path orbit --help)");
  EXPECT_EQ(refusal("sample " + kPath + " --frobnicate"),
            "flythrough: unknown option \"--frobnicate\" (see flythrough sample --help)");
  EXPECT_EQ(refusal("render --outdir=out"),
            "flythrough: unknown option \"--outdir=out\" (did you mean \"--output\"?) (see flythrough render --help)");
}

TEST(Messages, UsageLinesNameTheInputs) {
  EXPECT_NE(
      run_flythrough("render --help").out.find("Usage: flythrough render [SCENE] [PATH] -o OUTDIR|OUT.mp4 [OPTIONS]"),
      std::string::npos);
  EXPECT_NE(run_flythrough("view --help").out.find("Usage: flythrough view [SCENE] [PATH] [OPTIONS]"),
            std::string::npos);
  EXPECT_NE(run_flythrough("sample --help").out.find("Usage: flythrough sample PATH"), std::string::npos);
  // scripts/slurm/finish.sbatch looks for this line to know that `encode` exists.
  EXPECT_NE(run_flythrough("encode --help").out.find("\nUsage: flythrough encode FRAMES_DIR -o OUT.mp4 [OPTIONS]"),
            std::string::npos);
}

TEST(Messages, InputsOfTheWrongKindSayWhatWasExpectedAndFound) {
  const std::string out = " -o " + (fs::temp_directory_path() / "ft_kinds_unused").string();
  EXPECT_EQ(refusal("render " + kPath + " " + kPath + out),
            "flythrough: " + kPath + ": file: expected a glTF scene (.gltf or .glb), found a camera path file");
  EXPECT_EQ(refusal("sample " + kScene),
            "flythrough: " + kScene + ": file: expected a camera path file, found a glTF scene");
  EXPECT_EQ(refusal("path orbit " + kPath),
            "flythrough: " + kPath + ": file: expected a glTF scene (.gltf or .glb), found a camera path file");
  const auto bin = write_temp("scene.bin", std::string("\x01\x02\xff junk", 8));
  EXPECT_EQ(refusal("render " + bin.string() + out),
            "flythrough: " + bin.string() +
                ": file: expected a glTF scene (.gltf or .glb) or a camera path "
                "file, found a binary file that is not GLB");
  EXPECT_EQ(refusal("render /nonexistent/X.glb" + out),
            "flythrough: /nonexistent/X.glb: file: cannot open: no such file");
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "ft_kinds_unused"));
}

// A name with a newline stays on one line (\u000a), for scene and compare inputs alike.
TEST(Messages, FileNamesWithNewlinesStayOnOneLine) {
  EXPECT_EQ(refusal("render \"$(printf 'a\\nb.glb')\" -o /nonexistent/out"),
            "flythrough: a\\u000ab.glb: file: cannot open: no such file");
  EXPECT_EQ(refusal("compare \"$(printf 'a\\nb.png')\" x.png"),
            "flythrough: a\\u000ab.png: file: cannot open: No such file or directory");
}

TEST(Messages, NumbersThatAreNotNumbersAreRefused) {
  const std::string out = " -o " + (fs::temp_directory_path() / "ft_numbers_unused").string();
  struct Case {
    std::string args, message;
  };  // message: what follows "flythrough: "
  const std::vector<Case> cases = {
      {"render --fps 0" + out, "--fps: must be a finite number > 0, got \"0\""},
      {"render --fps nan" + out, "--fps: must be a finite number > 0, got \"nan\""},
      {"render --exposure nan" + out, "--exposure: must be a finite number > 0, got \"nan\""},
      {"render --exposure inf" + out, "--exposure: must be a finite number > 0, got \"inf\""},
      {"render --threads 1000" + out, "--threads: must be an integer in 0..256, got \"1000\""},
      {"render --samples 2x" + out, "--samples: must be an integer in 1..16, got \"2x\""},
      {"render --frames ''" + out, "--frames: must not be empty (leave --frames out to render every frame)"},
      {"sample " + kPath + " --steps 0", "--steps: must be an integer in 1..1073741824, got \"0\""},
      {"compare a.png b.png --max-mean nan", "--max-mean: must be a number in 0..255, got \"nan\""},
      {"view --fps -1", "--fps: must be a finite number > 0, got \"-1\""},
      {"render --shadows maybe" + out, "--shadows: maybe not in {on,off}"},
      {"view --shadows 1", "--shadows: 1 not in {on,off}"},
      {"render --point-shadows yes" + out, "--point-shadows: yes not in {on,off}"},
      {"view --point-shadows 0", "--point-shadows: 0 not in {on,off}"},
      {"render --environment-rotation nan" + out,
       "--environment-rotation: must be a number in -36000..36000, got \"nan\""},
      {"render --environment-intensity -1" + out, "--environment-intensity: must be a finite number >= 0, got \"-1\""},
      {"view --environment-intensity inf", "--environment-intensity: must be a finite number >= 0, got \"inf\""},
      {"render --environment-sun-threshold nan" + out,
       "--environment-sun-threshold: must be a finite number >= 0, got \"nan\""},
      {"view --environment-sun-threshold -5", "--environment-sun-threshold: must be a finite number >= 0, got \"-5\""},
  };
  // Each points to the help of the command that was given, where the option is described.
  for (const auto& c : cases) {
    const std::string command = c.args.substr(0, c.args.find(' '));
    EXPECT_EQ(refusal(c.args), "flythrough: " + c.message + " (see flythrough " + command + " --help)") << c.args;
  }
  // --background is checked by the input resolver, not CLI11: no "(see flythrough render --help)".
  EXPECT_EQ(
      refusal("render --background '#-1-1-1'" + out),
      "flythrough: --background: expected auto, environment, blurred, transparent, a name (grey, black, white), #RRGGBB or R,G,B in 0..1, got \"#-1-1-1\"");
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "ft_numbers_unused"));
}

// The lighting options' bad values: one line, exit 2, before any rendering.
TEST(Messages, BadLightingOptionsAreOneLine) {
  const std::string out = " -o " + (fs::temp_directory_path() / "ft_lighting_unused").string();
  EXPECT_EQ(refusal("render --tone-map filmic" + out),
            "flythrough: --tone-map: expected neutral, aces, agx or none, got \"filmic\"");
  EXPECT_EQ(refusal("render --environment none --background blurred" + out),
            "flythrough: --background: environment and blurred need an environment (--environment is none)");
  EXPECT_EQ(refusal("render --environment sky.png" + out), "flythrough: sky.png: expected a .hdr or .exr file");
  EXPECT_EQ(refusal("render --environment /no/such/sky.hdr" + out),
            "flythrough: /no/such/sky.hdr: cannot read the file");
  // A 4x4 Radiance image is not equirectangular (2:1).
  const fs::path square = fs::temp_directory_path() / ("ft_square_" + std::to_string(::getpid()) + ".hdr");
  {
    std::ofstream file(square, std::ios::binary);
    file << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 4\n";
    for (int i = 0; i < 16; ++i) file << std::string("\x80\x80\x80\x81", 4);
  }
  EXPECT_EQ(
      refusal("render --environment " + square.string() + out),
      "flythrough: " + square.string() + ": an equirectangular environment is twice as wide as high, this one is 4x4");
  fs::remove(square);
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "ft_lighting_unused"));
}

}  // namespace
}  // namespace flythrough::test

// The options `render` and `view` share (src/app/camera_options.h), and the spellings every command
// agrees on: --camera gltf:N|NAME, --frames, --quiet, and option_checks.h's messages for numbers.
// Through the built binary; exact text where the text is the point.
#include "run_command.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace flythrough::test {
namespace {

const std::string kSource = FLYTHROUGH_SOURCE_DIR;
const std::string kStatic = kSource + "/tests/data/interop/bad/gltf-static-camera.gltf";

// The help line of `option` in `help` (the line that starts with it after the indent), or "".
std::string help_line(const std::string& help, const std::string& option) {
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    const size_t start = line.find_first_not_of(' ');
    if (start != std::string::npos && line.compare(start, option.size() + 1, option + " ") == 0) return line;
  }
  return "";
}

// The line on stderr of a run that must fail with exit 2.
std::string refusal(const std::string& args) {
  const auto r = run_flythrough(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  return r.err;
}

TEST(OptionSet, RenderAndViewDeclareTheSharedOptionsOnce) {
  const std::string render = run_flythrough("render --help").out, view = run_flythrough("view --help").out;
  // Same option, same help: one declaration (a window's --background has no transparent, its
  // --shadows a key, its --quiet no progress to hide).
  for (const char* option :
       {"--size", "--samples", "--fps", "--scene", "--variant", "--animation", "--camera", "--arc-length", "--exposure",
        "--point-shadows", "--environment", "--environment-rotation", "--environment-intensity",
        "--environment-sun-threshold", "--tone-map", "--allow-outside-links"}) {
    const std::string line = help_line(render, option);
    EXPECT_FALSE(line.empty()) << option << " missing from render --help";
    EXPECT_EQ(line, help_line(view, option)) << option;
  }
  for (const char* option : {"--background", "--shadows", "--quiet", "--frames"}) {
    EXPECT_FALSE(help_line(render, option).empty()) << option << " missing from render --help";
    EXPECT_FALSE(help_line(view, option).empty()) << option << " missing from view --help";
  }
  EXPECT_NE(help_line(render, "--size").find("=1280x720"), std::string::npos) << help_line(render, "--size");
}

TEST(OptionSet, HelpFitsIn100ColumnsWithoutValidatorText) {
  for (const char* command : {"render", "view", "sample", "path orbit", "path from-gltf", "compare", "verify", "frames",
                              "encode", "export"}) {
    const std::string help = run_flythrough(std::string(command) + " --help").out;
    std::istringstream lines(help);
    for (std::string line; std::getline(lines, line);) {
      // The usage lines are written out whole; everything else wraps.
      if (line.rfind("Usage: ", 0) == 0) continue;
      EXPECT_LE(line.size(), 100u) << command << ": " << line;
      EXPECT_EQ(line.find(":NUMBER"), std::string::npos) << command << ": " << line;
      EXPECT_EQ(line.find(":INTEGER"), std::string::npos) << command << ": " << line;
    }
  }
  EXPECT_NE(help_line(run_flythrough("render --help").out, "--shadows").find("{on,off}=on"), std::string::npos);
}

TEST(OptionSet, ViewTakesTheSceneCameraAsRenderDoes) {
  // The same check runs for both: the embedded default scene has no camera.
  const std::string expected = "flythrough: --camera: needs a scene file (the embedded default scene has no camera)\n";
  EXPECT_EQ(refusal("view --camera gltf:0"), expected);
  EXPECT_EQ(refusal("render --camera gltf:0 -o " + (std::filesystem::temp_directory_path() / "ft_unused").string()),
            expected);
}

TEST(OptionSet, PathFromGltfTakesTheCameraAsRenderDoes) {
  // gltf:NAME as on render, and the bare NAME of earlier versions, name the same camera.
  const std::string expected =
      "flythrough: " + kStatic + ": --camera Nope: no camera node or camera is named \"Nope\"\n";
  EXPECT_EQ(refusal("path from-gltf " + kStatic + " --camera gltf:Nope"), expected);
  EXPECT_EQ(refusal("path from-gltf " + kStatic + " --camera Nope"), expected);
}

TEST(OptionSet, ViewStartsAtFramesAndKeepsItsOldSpelling) {
  // Refused before any window opens, so no display is needed; the message names the spelling given.
  EXPECT_EQ(refusal("view --frames 5000"), "flythrough: --frames 5000: the path has 901 frames (0..900) at 30 fps\n");
  EXPECT_EQ(refusal("view --frame 5000"), "flythrough: --frame 5000: the path has 901 frames (0..900) at 30 fps\n");
  EXPECT_EQ(run_flythrough("view --help").out.find("--frame "), std::string::npos) << "the old spelling is hidden";
}

TEST(OptionSet, ChunksWithoutChunkAutoIsRefusedNotIgnored) {
  const auto out = std::filesystem::temp_directory_path() / "ft_chunks_unused";
  const std::string expected =
      "flythrough: --chunks: only with --chunk auto (I/N names the count itself; without --chunk the whole job renders)\n";
  EXPECT_EQ(refusal("render --chunks 4 -o " + out.string()), expected);
  EXPECT_EQ(refusal("render --chunk 1/4 --chunks 4 -o " + out.string()), expected);
  EXPECT_FALSE(std::filesystem::exists(out)) << "refused before the output folder is made";
}

TEST(OptionSet, ExportSaysWhatItWroteUnlessQuiet) {
  const auto out = std::filesystem::temp_directory_path() / ("ft_export_said_" + std::to_string(::getpid()) + ".json");
  const std::string path = kSource + "/scenes/default.path.json";
  auto r = run_flythrough("export " + path + " --to transforms -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The default path: 30 s at 30 fps, frames 0..900 as `render` writes them.
  EXPECT_EQ(r.err, "flythrough: wrote " + out.string() + ": 901 poses at 30 fps as transforms\n");
  r = run_flythrough("export " + path + " --to transforms --quiet -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::filesystem::remove(out);
}

TEST(OptionSet, FramesAndVerifyCheckNumbersAsEveryCommandDoes) {
  EXPECT_EQ(refusal("frames --chunks 0"),
            "flythrough: --chunks: must be an integer in 1..1000000, got \"0\" (see flythrough frames --help)\n");
  EXPECT_EQ(refusal("frames --chunks 2 --fps nan"),
            "flythrough: --fps: must be a finite number > 0, got \"nan\" (see flythrough frames --help)\n");
  EXPECT_EQ(
      refusal("frames --chunks 2 --frames ''"),
      "flythrough: --frames: must not be empty (leave --frames out for every frame) (see flythrough frames --help)\n");
  EXPECT_EQ(refusal("verify /nonexistent --scene -1"),
            "flythrough: --scene: must be an integer in 0..1073741824, got \"-1\" (see flythrough verify --help)\n");
}

}  // namespace
}  // namespace flythrough::test

// `render --animation` end to end on the generated animated test scene (scenes/test/animated.gltf,
// 4 s of rigid node animation) at 64x36: `none` draws the frame of the same scene without its
// animations byte for byte, the default plays them, a frame is the same bytes rendered alone or in
// a range (the pose is a pure function of t), and bad choices are one-line exit-2 errors.
#include "run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = FLYTHROUGH_SOURCE_DIR;
const std::string kScene = (kSource / "scenes/test/animated.gltf").string();
const std::string kPath = (kSource / "tests/golden/animated/path.json").string();
const std::string kSmall = " --size 64x36 --samples 1 --quiet";

std::string frame(const fs::path& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", k);
  return slurp(dir / name);
}

std::string render(const std::string& scene, const fs::path& dir, const std::string& extra) {
  const auto r = run_flythrough("render " + scene + " " + kPath + " -o " + dir.string() + kSmall + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << extra << "\n" << r.err;
  return r.err;
}

TEST(AnimationCommand, NoneIsTheSceneWithoutAnimationsByteForByte) {
  const fs::path dir = fresh_dir("ft_anim", "none");
  fs::create_directories(dir);
  nlohmann::json doc = nlohmann::json::parse(slurp(kScene));
  doc.erase("animations");
  const fs::path stripped = dir / "static.gltf";
  std::ofstream(stripped) << doc.dump();
  render(kScene, dir / "none", "--frames 45 --animation none");
  render(stripped.string(), dir / "static", "--frames 45");
  render(kScene, dir / "played", "--frames 45");
  const std::string none = frame(dir / "none", 45);
  ASSERT_FALSE(none.empty());
  // Compared as booleans: a failure should not print two PNGs.
  EXPECT_TRUE(none == frame(dir / "static", 45));
  EXPECT_FALSE(none == frame(dir / "played", 45)) << "by default the animation plays";
  render(kScene, dir / "by-name", "--frames 45 --animation move");
  EXPECT_TRUE(frame(dir / "played", 45) == frame(dir / "by-name", 45));
  fs::remove_all(dir);
}

TEST(AnimationCommand, AFrameIsTheSameAloneAndInARange) {
  const fs::path dir = fresh_dir("ft_anim", "range");
  render(kScene, dir / "range", "--frames 40-47");
  render(kScene, dir / "alone", "--frames 45");
  render(kScene, dir / "chunk", "--frames 40-47 --chunk 1/2");
  ASSERT_FALSE(frame(dir / "alone", 45).empty());
  EXPECT_TRUE(frame(dir / "range", 45) == frame(dir / "alone", 45));
  EXPECT_TRUE(frame(dir / "chunk", 45) == frame(dir / "alone", 45));
  fs::remove_all(dir);
}

TEST(AnimationCommand, BadChoicesAreOneLineErrors) {
  const fs::path dir = fresh_dir("ft_anim", "bad");
  fs::create_directories(dir);
  const fs::path bad_path = dir / "bad-play.json";
  std::ofstream(bad_path)
      << R"({"duration": 2, "curve": {"points": [[0, 3, 6], [1, 3, 6]]}, "animation": {"play": "walk"}})";
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {kScene + " --animation nosuch",
       "--animation: no animation named \"nosuch\" in " + kScene + " (animations: \"move\")"},
      {kScene + " --animation 3", "--animation: animation 3 does not exist"},
      {kScene + " --animation none --animation 0", "none cannot be combined"},
      {kScene + " --animation ''", "--animation: is empty"},
      {kScene + " " + bad_path.string(), bad_path.string() + ": /animation/play: no animation named \"walk\""},
  };
  for (const auto& c : cases) {
    const auto r = run_flythrough("render " + c.args + " -o " + (dir / "out").string() + kSmall);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

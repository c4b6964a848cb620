// `flythrough check` end to end: the default fly-through is clean, a path through a quad is a collision on
// the frame nearest the crossing, a grazing camera is near-clip, render warns before its first frame (and
// --no-check skips it), bad inputs exit 2. The JSON schema check is tests/app/check_schema_test.py.
#include "run_command.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>

namespace flythrough::test {
namespace {

const std::string kQuad = std::string(FLYTHROUGH_SOURCE_DIR) + "/tests/data/gltf/quad.gltf";
// Through the 2x2 quad at z = 0: from z = 3 to z = -2.5 in 2 s, crossing at t = 3 / 5.5 * 2 = 1.09 s, frame 10.9.
const std::string kCrossing = R"({"duration": 2, "fps": 10, "curve": {"points": [[0, 0, 3], [0, 0, -2.5]]}})";
// 1e-5 above the quad, looking along it: the lower half of the view meets it nearer than the near plane
// (far / 1e4 of a 24-bit depth buffer, ~1.5e-4 here).
const std::string kGrazing =
    R"({"duration": 1, "fps": 10, "curve": {"points": [[-0.5, 0, 0.00001], [0.5, 0, 0.00001]]}})";

TEST(CheckCommand, DefaultFlyThroughHasNoFindings) {
  const auto r = run_flythrough("check");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("901 frames at 30 fps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no findings"), std::string::npos) << r.out;
}

TEST(CheckCommand, CrossingAQuadIsACollisionOnTheNearestFrame) {
  const auto path = write_temp("crossing.json", kCrossing);
  const auto r = run_flythrough("check '" + kQuad + "' '" + path.string() + "' --format json");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["frames"].size(), 21u);
  bool found = false;
  for (const auto& f : doc["findings"])
    if (f["kind"] == "collision") {
      found = true;
      EXPECT_EQ(f["frames"], "11");
      EXPECT_EQ(f["message"], "camera passes through geometry at frames 11");
    }
  EXPECT_TRUE(found) << r.out;
  EXPECT_NEAR(doc["frames"][11]["clearance"].get<double>(), 0.025, 1e-6);  // z = 3 - 2.75 * 1.1
  EXPECT_NEAR(doc["frames"][0]["speed"].get<double>(), 2.75, 1e-9);
}

TEST(CheckCommand, AGrazingCameraIsNearClip) {
  const auto path = write_temp("grazing.json", kGrazing);
  const auto r = run_flythrough("check '" + kQuad + "' '" + path.string() + "' --format json");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["findings"].size(), 1u) << r.out;
  EXPECT_EQ(doc["findings"][0]["kind"], "near-clip");
  EXPECT_EQ(doc["findings"][0]["frames"], "0-10");
}

TEST(CheckCommand, LimitsMakeFindingsAndCsvHasARowPerFrame) {
  const auto csv = std::filesystem::temp_directory_path() / ("ft_check_" + std::to_string(::getpid()) + ".csv");
  const auto r =
      run_flythrough("check --max-angular-velocity 30 --max-acceleration-jump 1 --csv '" + csv.string() + "'");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("angular-velocity: the camera turns faster than 30 deg/s at frames "), std::string::npos);
  EXPECT_NE(r.out.find("seam: acceleration jumps by more than 1 units/s^2 at frames "), std::string::npos);
  const std::string table = slurp(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "frame,time,px,py,pz,speed,acceleration,jerk,angular_velocity,angular_acceleration,fov_rate,clearance,"
            "coverage");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + 901);
  std::filesystem::remove(csv);
}

TEST(CheckCommand, RenderWarnsBeforeTheFirstFrameUnlessNoCheck) {
  const auto path = write_temp("crossing-render.json", kCrossing);
  const auto dir = fresh_dir("ft_check_render", "out");
  const std::string args =
      "render '" + kQuad + "' '" + path.string() + "' --size 16x9 --frames 10-11 -o '" + dir.string() + "'";
  const auto r = run_flythrough(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      r.err.find("flythrough: warning: camera passes through geometry at frames 11: flythrough check for details\n"),
      0u)
      << r.err;
  const auto skipped = run_flythrough(args + " --no-check");
  ASSERT_EQ(skipped.exit_code, 0) << skipped.err;
  EXPECT_EQ(skipped.err.find("passes through"), std::string::npos) << skipped.err;
  std::filesystem::remove_all(dir);
}

TEST(CheckCommand, BadInputsExit2WithOneLine) {
  const auto bad_path = write_temp("bad-check.json", R"({"duration": -1, "curve": {"points": [[0,0,0],[1,0,0]]}})");
  for (const std::string& args :
       std::vector<std::string>{"check --format yaml", "check /nonexistent/x.json", "check --min-coverage 2",
                                "check --max-jerk 0", "check --frames 7-3", "check '" + bad_path.string() + "'",
                                "check --csv /nonexistent/folder/x.csv", "check a.glb b.glb c.json"}) {
    const auto r = run_flythrough(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("flythrough: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
}

}  // namespace
}  // namespace flythrough::test

// `flythrough view` shows `flythrough check`'s findings (issue 23): a path through a quad is flagged in
// the HUD, stroked in the collision colour on the overlay and walked by J; dragging the knot clear of the
// quad re-checks the path and the stroke goes. Under Xvfb (tests/viewer/CMakeLists.txt).
#include "view_gui_support.h"

#include "viewer/path_overlay.h"

namespace flythrough::gui_test {
namespace {

// Pixels within 12 of the collision colour in every channel: the overlay is blended straight alpha at
// full opacity, so a stroke's interior is the colour exactly; the path camera marker (255, 60, 60) and
// the red-dominant shading of the scene differ by more than 12 in green or blue.
int collision_pixels(const Image& image) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < image.pixels.size(); i += std::size_t(image.channels)) {
    const auto near = [&](int channel, int value) { return std::abs(int(image.pixels[i + channel]) - value) <= 12; };
    n += near(0, kCollisionColor.r) && near(1, kCollisionColor.g) && near(2, kCollisionColor.b);
  }
  return n;
}

TEST_F(ViewGui, CheckFindingsShowJumpAndFollowAnEdit) {
  // Through the 2x2 quad at z = 0 from z = 3 to z = -2.5 in 2 s at 10 fps: the crossing is at t = 1.09 s,
  // frame 11 (tests/app/check_command_test.cpp); looking at a point far behind it.
  write_text(file("cross.json"), R"({"duration": 2, "fps": 10, "curve": {"points": [[0.3, 0.2, 3], [0.3, 0.2, -2.5]]},
    "orientation": {"mode": "center-of-interest", "center": [0, 0, -10]}})");
  // From the side, the path runs across the image; then knot 1 moves to z = 1, in front of the quad.
  write_text(file("s.txt"),
             "overlay on\nwait-check\nprint\nkey j\nprint\ncamera free\npose 4 0.5 0.2 0 0 0.2\n"
             "screenshot " +
                 file("before.png").string() +
                 "\nmove 1 0.3 0.2 1\nwait-check\nprint\n"
                 "screenshot " +
                 file("after.png").string() + "\nquit\n");
  const fs::path quad = fs::path(FLYTHROUGH_SOURCE_DIR) / "tests" / "data" / "gltf" / "quad.gltf";
  const RunResult view =
      run("view " + quote(quad) + " " + quote(file("cross.json")) + " --size 480x270 --script " + quote(file("s.txt")));
  ASSERT_EQ(view.exit_code, 0) << view.err;
  std::vector<std::string> prints;
  std::istringstream lines(view.out);
  for (std::string line; std::getline(lines, line);) prints.push_back(line);
  ASSERT_EQ(prints.size(), 3u) << view.out;
  EXPECT_NE(prints[0].find("frame=0 "), std::string::npos) << prints[0];
  EXPECT_NE(prints[0].find(" clearance=3 findings=collision"), std::string::npos) << prints[0];
  EXPECT_NE(prints[1].find("frame=11 "), std::string::npos) << prints[1];  // J: the crossing
  EXPECT_NE(view.err.find("flythrough: frame 11: collision"), std::string::npos) << view.err;
  EXPECT_NE(prints[2].find("findings=none"), std::string::npos) << prints[2];  // clear after the move

  const Result<Image> before = read_png(file("before.png").string()), after = read_png(file("after.png").string());
  ASSERT_TRUE(before && after);
  // Frame 11's stroke: 0.1 s of a 2.75 units/s move, 0.275 units seen from 4 units at 58 px per unit (270 px
  // over 2 * 4 * tan 30 deg), is ~16 px long; the camera-frame axes drawn over it leave 46 px measured.
  // More than 30: the stroke is there; 0 after the edit: it went with the collision.
  EXPECT_GT(collision_pixels(*before), 30);
  EXPECT_EQ(collision_pixels(*after), 0);
}

}  // namespace
}  // namespace flythrough::gui_test

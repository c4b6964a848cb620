// The viewer's other GL-free parts: the playback clock on the render frame grid, the free camera,
// screen projection and picking against the renderer's own matrices, overlay geometry, the script
// parser, key names and the file watch.
#include "viewer/file_watch.h"
#include "viewer/free_camera.h"
#include "viewer/key_chord.h"
#include "viewer/overlay_canvas.h"
#include "viewer/hud.h"
#include "viewer/path_overlay.h"
#include "viewer/playback.h"
#include "viewer/screen_projection.h"
#include "viewer/view_script.h"

#include "motion/camera_path.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

namespace flythrough {
namespace {

// --- Playback

TEST(Playback, FramesAreTheRenderGrid) {
  Playback playback({30, 30, false});
  EXPECT_EQ(playback.frame_count(), frame_count(30, 30, false));
  playback.go_to_frame(200);
  // Bit-identical to the time render uses for frame 200 (frame / fps).
  EXPECT_EQ(playback.time(), 200 / 30.0);
  EXPECT_EQ(playback.frame(), 200);
  EXPECT_TRUE(playback.on_frame());
  playback.go_to_frame(5000);
  EXPECT_EQ(playback.frame(), 900);
  Playback closed({2, 10, true});
  EXPECT_EQ(closed.frame_count(), 20);  // t = 2 s is frame 0 again
}

TEST(Playback, StepsFromOffGridTimes) {
  Playback playback({10, 10, false});
  playback.set_playing(true);
  playback.set_time(2.55);
  EXPECT_FALSE(playback.on_frame());
  playback.step_frames(1);
  EXPECT_FALSE(playback.playing());  // stepping pauses
  EXPECT_EQ(playback.frame(), 26);
  playback.set_time(2.55);
  playback.step_frames(-1);
  EXPECT_EQ(playback.frame(), 25);  // the frame before t
  playback.step_frames(-1);
  EXPECT_EQ(playback.frame(), 24);
  playback.home();
  playback.step_frames(-3);
  EXPECT_EQ(playback.time(), 0.0);
}

TEST(Playback, AdvanceLoopsOrStopsAtTheEnd) {
  Playback playback({4, 30, false});
  playback.set_playing(true);
  playback.advance(1.5);
  EXPECT_DOUBLE_EQ(playback.time(), 1.5);
  playback.faster();  // 2x
  EXPECT_EQ(playback.speed(), 2);
  playback.advance(1.5);  // 1.5 + 3 = 4.5 wraps to 0.5
  EXPECT_NEAR(playback.time(), 0.5, 1e-12);
  playback.set_looping(false);
  playback.advance(10);
  EXPECT_EQ(playback.time(), 4.0);
  EXPECT_FALSE(playback.playing());
  playback.toggle_playing();  // at the end without loop: from the start
  EXPECT_TRUE(playback.playing());
  EXPECT_EQ(playback.time(), 0.0);
  for (int i = 0; i < 20; ++i) playback.slower();
  EXPECT_EQ(playback.speed(), kPlaybackSpeeds.front());
  playback.set_playing(false);
  playback.advance(1);
  EXPECT_EQ(playback.time(), 0.0);
}

TEST(Playback, NewTimelineKeepsTheTime) {
  Playback playback({10, 30, false});
  playback.set_time(7);
  playback.set_timeline({12, 24, false});
  EXPECT_EQ(playback.time(), 7.0);
  playback.set_timeline({5, 24, false});
  EXPECT_EQ(playback.time(), 5.0);
}

// --- Free camera

TEST(FreeCamera, PoseRoundTripsAndLookTurns) {
  const glm::dvec3 forward = glm::normalize(glm::dvec3(1, -0.5, -2));
  FreeCamera camera = FreeCamera::from_pose({1, 2, 3}, forward, 50, {0, 1, 0});
  EXPECT_LT(glm::length(camera.forward() - forward), 1e-12);
  EXPECT_EQ(camera.position(), glm::dvec3(1, 2, 3));
  const glm::dvec3 right = camera.right();
  camera.look(10, 0);  // positive yaw turns right: forward moves toward the old right
  EXPECT_GT(glm::dot(camera.forward(), right), 0.1);
  camera.look(0, 500);
  EXPECT_EQ(camera.pitch_deg(), FreeCamera::max_pitch_deg);
  camera.look(0, -1000);
  EXPECT_EQ(camera.pitch_deg(), -FreeCamera::max_pitch_deg);
}

TEST(FreeCamera, FlyMovesAlongTheViewAndOrbitCirclesTheCenter) {
  FreeCamera camera = FreeCamera::from_pose({0, 0, 10}, {0, 0, -1}, 60, {0, 1, 0});
  camera.move({0, 0, 1}, 2);
  EXPECT_LT(glm::length(camera.position() - glm::dvec3(0, 0, 8)), 1e-12);
  camera.move({1, 0, 0}, 1);
  EXPECT_LT(glm::length(camera.position() - glm::dvec3(1, 0, 8)), 1e-12);
  camera.set_orbit({1, 0, 0});
  EXPECT_EQ(camera.mode(), FreeCameraMode::Orbit);
  EXPECT_NEAR(camera.orbit_distance(), 8, 1e-12);
  camera.look(90, 0);
  EXPECT_NEAR(glm::length(camera.position() - glm::dvec3(1, 0, 0)), 8, 1e-12);
  EXPECT_LT(glm::length(camera.position() + 8.0 * camera.forward() - glm::dvec3(1, 0, 0)), 1e-12);
  camera.move({0, 0, 1}, 3);  // forward in orbit: closer
  EXPECT_NEAR(camera.orbit_distance(), 5, 1e-12);
  camera.move({0, 0, 1}, 100);
  EXPECT_EQ(camera.orbit_distance(), FreeCamera::min_orbit_distance);
  const glm::dvec3 there = camera.position();
  camera.set_fly();
  EXPECT_EQ(camera.position(), there);
}

// --- Projection and picking

TEST(ScreenProjector, AgreesWithTheRendererMatrices) {
  const ViewCamera camera{{2, 3, 9}, {-0.2, -0.1, -1}, {0, 1, 0}, 55};
  const double width = 640, height = 360;
  const ScreenProjector projector(camera, width, height);
  const glm::dmat4 clip = projection_matrix(camera.fov_y_deg, width / height, {0.1, 100}) * view_matrix(camera);
  for (glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(3, 1, -4), glm::dvec3(-5, 2, 1)}) {
    const glm::dvec4 c = clip * glm::dvec4(p, 1);
    const glm::dvec2 expected((c.x / c.w + 1) * 0.5 * width, (1 - c.y / c.w) * 0.5 * height);
    const auto pixel = projector.project(p);
    ASSERT_TRUE(pixel.has_value());
    // Same math in double, different association: agreement to 1e-9 pixels.
    EXPECT_LT(glm::length(*pixel - expected), 1e-9);
    const Ray ray = projector.pixel_ray(*pixel);
    EXPECT_LT(glm::length(glm::cross(p - ray.origin, ray.direction)), 1e-9 * glm::length(p - ray.origin));
  }
  EXPECT_FALSE(projector.project(camera.position - 5.0 * camera.forward).has_value());
}

TEST(ScreenProjector, ClipsSegmentsAtTheNearPlane) {
  const ViewCamera camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90};
  const ScreenProjector projector(camera, 200, 200, 0.5);
  glm::dvec2 a, b;
  EXPECT_FALSE(projector.clip_segment({0, 0, 1}, {1, 0, 2}, &a, &b));  // wholly behind
  ASSERT_TRUE(projector.clip_segment({1, 0, 1}, {1, 0, -1}, &a, &b));
  // The cut lands at z = -0.5: x = 1 there projects to ndc 2 (fov 90: f = 1), pixel 300.
  EXPECT_NEAR(a.x, 300, 1e-9);
  EXPECT_NEAR(b.x, 200, 1e-9);
}

TEST(ScreenProjector, IntersectsPlanesAndPicksTheNearest) {
  const Ray ray{{0, 0, 0}, {0, 0, -1}};
  EXPECT_EQ(*intersect_plane(ray, {5, 5, -3}, {0, 0, 1}), glm::dvec3(0, 0, -3));
  EXPECT_FALSE(intersect_plane(ray, {0, 0, 3}, {0, 0, 1}).has_value());  // behind
  EXPECT_FALSE(intersect_plane(ray, {0, 1, 0}, {0, 1, 0}).has_value());  // parallel
  const ScreenProjector projector({{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90}, 200, 200);
  const std::vector<glm::dvec3> points{{0, 0, -10}, {0, 0, -5}, {2, 0, -2}};
  // The first two project to the center; the nearer one wins.
  EXPECT_EQ(nearest_on_screen(points, projector, {100, 100}, 5), 1u);
  EXPECT_EQ(nearest_on_screen(points, projector, {198, 100}, 5), 2u);
  EXPECT_FALSE(nearest_on_screen(points, projector, {150, 20}, 5).has_value());
}

// --- Overlay geometry

TEST(OverlayCanvas, LinesHaveTheirWidthAndTextItsExtent) {
  const ScreenProjector projector({{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90}, 200, 100);
  OverlayCanvas canvas(projector, 2.0);  // HiDPI: widths double
  canvas.line({10, 10}, {50, 10}, {}, 3);
  ASSERT_EQ(canvas.triangles().size(), 6u);
  float min_y = 1e9f, max_y = -1e9f;
  for (const auto& v : canvas.triangles()) min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
  EXPECT_FLOAT_EQ(max_y - min_y, 6.0f);
  canvas.line3d({0, 0, 1}, {1, 1, 2}, {}, 1);  // behind the camera: nothing
  EXPECT_EQ(canvas.triangles().size(), 6u);
  const size_t before = canvas.triangles().size();
  const double width = canvas.text(0, 0, "t 1.5", {}, 1);
  EXPECT_GT(canvas.triangles().size(), before);
  EXPECT_DOUBLE_EQ(width, canvas.text_width("t 1.5", 1));
  for (size_t i = before; i < canvas.triangles().size(); ++i) {
    EXPECT_GE(canvas.triangles()[i].x, 0);
    EXPECT_LE(canvas.triangles()[i].x, width);
    EXPECT_LE(canvas.triangles()[i].y, canvas.line_height(1));
  }
}

TEST(PathOverlay, HudSaysWhereThePlaybackIs) {
  HudInfo info;
  info.t = 200 / 30.0;
  info.duration = 30;
  info.frame = 200;
  info.frame_count = 901;
  info.s = 17.5632;
  info.length = 93.304;
  info.param = 2.8703;
  info.speed = 3.491;
  info.camera = "path";
  info.path_name = "tour.json";
  info.modified = true;
  info.ease = "sine";
  info.orientation = "follow";
  info.knots = 18;
  info.selected = 5;
  const auto lines = hud_lines(info);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "t 6.667 / 30.000 s   frame 200 / 900   paused  x1");
  EXPECT_EQ(lines[1], "s 17.563 / 93.304   u 2.8703   speed 3.491 units/s");
  EXPECT_EQ(lines[3], "path tour.json (modified)   18 knots, knot 5 selected");
  EXPECT_EQ(lines[2], "camera path   render -- ms (not measured yet)   no shadows");
  info.shadows = true;
  EXPECT_EQ(hud_lines(info)[2], "camera path   render -- ms (not measured yet)   shadows");
  info.on_frame = false;  // between grid frames: the frame shown is the one before, marked "+"
  info.playing = true;
  info.looping = true;
  EXPECT_EQ(hud_lines(info)[0], "t 6.667 / 30.000 s   frame 200+ / 900   playing  x1  loop");
}

// The default arc-length method is not named (it is exact to the eye); any other one is, by its CLI text.
TEST(Hud, NamesTheArcLengthMethodWhenNotTheDefault) {
  HudInfo info;
  info.ease = "linear";
  info.orientation = "follow";
  EXPECT_EQ(hud_lines(info).back(), "ease linear   orientation follow   H: help");
  info.arc_length = "chord-table:200:linear";
  EXPECT_EQ(hud_lines(info).back(), "ease linear   orientation follow   arc length chord-table:200:linear   H: help");
}

// The scene animations that play get a last line; a static scene (or --animation none) none.
TEST(Hud, NamesThePlayingAnimations) {
  HudInfo info;
  const std::size_t lines = hud_lines(info).size();
  info.animations = "Walk, Run";
  ASSERT_EQ(hud_lines(info).size(), lines + 1);
  EXPECT_EQ(hud_lines(info).back(), "animation Walk, Run");
}

// Before the first frame is drawn (e.g. the first HUD after switching to the free camera) there is
// no draw time: the HUD says so instead of "render 0.0 ms".
TEST(PathOverlay, HudSaysWhenTheDrawTimeIsNotMeasuredYet) {
  HudInfo info;
  info.camera = "free";
  EXPECT_EQ(hud_lines(info)[2], "camera free   render -- ms (not measured yet)   no shadows");
  info.draw_ms = 4.25;
  EXPECT_EQ(hud_lines(info)[2], "camera free   render 4.2 ms   no shadows");
  info.render_fps = 60;
  EXPECT_EQ(hud_lines(info)[2], "camera free   render 60.0 fps (4.2 ms)   no shadows");
}

TEST(PathOverlay, PanelsAnchorToTheirCorner) {
  const ScreenProjector projector({{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90}, 400, 300);
  OverlayCanvas canvas(projector);
  const std::vector<std::string> lines{"key\tdoes this", "a much longer key\tx"};
  const glm::dvec2 box = panel_size(canvas, lines);
  const double height = draw_panel(canvas, -10, -20, lines, kPanelText, kPanelBackground);
  EXPECT_EQ(height, box.y);
  // The first two triangles are the background: right edge 10 px from the right, bottom 20 px up.
  float max_x = 0, max_y = 0;
  for (int i = 0; i < 6; ++i)
    max_x = std::max(max_x, canvas.triangles()[size_t(i)].x), max_y = std::max(max_y, canvas.triangles()[size_t(i)].y);
  EXPECT_FLOAT_EQ(max_x, 390);
  EXPECT_FLOAT_EQ(max_y, 280);
  EXPECT_NEAR(box.x, canvas.text_width("a much longer key", 2) + 9 * 2 + canvas.text_width("does this", 2) + 12, 1e-9);
}

// --- Script and keys

TEST(ViewScript, ParsesEveryCommandKind) {
  const auto parsed = parse_view_script(
      "# comment\n\nframe 200\nkey ctrl+s   # save\nwait-key Right\nwait 0.5\nmove 3 1 2.5 -4\n"
      "tangent 2 in 1 0 0\nselect none\ncamera orbit\nscreenshot out dir/a b.png\nsave\nquit\n",
      "s.txt");
  ASSERT_TRUE(parsed) << parsed.error().message();
  const ViewScript& script = *parsed;
  ASSERT_EQ(script.size(), 11u);
  EXPECT_EQ(script[0].op, ScriptOp::Frame);
  EXPECT_EQ(script[0].knot, 200);
  EXPECT_EQ(script[0].line, 3);
  EXPECT_EQ(script[1].key, (KeyChord{GLFW_KEY_S, GLFW_MOD_CONTROL}));
  EXPECT_EQ(script[2].key, (KeyChord{GLFW_KEY_RIGHT, 0}));
  EXPECT_EQ(script[3].numbers, std::vector<double>{0.5});
  EXPECT_EQ(script[4].knot, 3);
  EXPECT_EQ(script[4].numbers, (std::vector<double>{1, 2.5, -4}));
  EXPECT_EQ(script[5].word, "in");
  EXPECT_EQ(script[6].knot, -1);
  EXPECT_EQ(script[7].word, "orbit");
  EXPECT_EQ(script[8].word, "out dir/a b.png");
  EXPECT_EQ(script[9].word, "");
  EXPECT_EQ(script[10].op, ScriptOp::Quit);
}

TEST(ViewScript, ErrorsNameFileLineAndProblem) {
  auto error = [](const std::string& text) {
    const auto parsed = parse_view_script(text, "s.txt");
    return parsed ? std::string("(parsed)") : parsed.error().message();
  };
  EXPECT_EQ(error("frame 1\nfly 3\n").substr(0, 36), "s.txt:2: unknown command \"fly\" (expe");
  EXPECT_EQ(error("move 1 2 3\n"), "s.txt:1: \"move\" needs more arguments (usage: move K NUMBER NUMBER NUMBER)");
  EXPECT_EQ(error("wait soon\n"), "s.txt:1: expected a number, got \"soon\"");
  EXPECT_EQ(error("select -2\n"), "s.txt:1: expected a knot index or none, got \"-2\"");
  EXPECT_EQ(error("camera top\n"), "s.txt:1: expected path|free|orbit, got \"top\"");
  EXPECT_EQ(error("quit now\n"), "s.txt:1: too many arguments for \"quit\" (usage: quit)");
  EXPECT_NE(error("key hyper+q\n").find("unknown key \"hyper+q\""), std::string::npos);
  EXPECT_EQ(error("screenshot\n"), "s.txt:1: \"screenshot\" needs more arguments (usage: screenshot FILE)");
  const auto missing = load_view_script("/nonexistent/script.txt");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message().rfind("/nonexistent/script.txt: cannot read: ", 0), 0u);
}

TEST(KeyChord, XdotoolNamesAndModifiers) {
  EXPECT_EQ(*parse_key_chord("space"), (KeyChord{GLFW_KEY_SPACE, 0}));
  EXPECT_EQ(*parse_key_chord("Right"), (KeyChord{GLFW_KEY_RIGHT, 0}));
  EXPECT_EQ(*parse_key_chord("bracketleft"), (KeyChord{GLFW_KEY_LEFT_BRACKET, 0}));
  EXPECT_EQ(*parse_key_chord("plus"), (KeyChord{GLFW_KEY_EQUAL, 0}));
  EXPECT_EQ(*parse_key_chord("Prior"), (KeyChord{GLFW_KEY_PAGE_UP, 0}));
  EXPECT_EQ(*parse_key_chord("ctrl+shift+Z"), (KeyChord{GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT}));
  EXPECT_EQ(*parse_key_chord("F12"), (KeyChord{GLFW_KEY_F12, 0}));
  EXPECT_EQ(*parse_key_chord("-"), (KeyChord{GLFW_KEY_MINUS, 0}));
  EXPECT_FALSE(parse_key_chord("ctrl+").has_value());
  EXPECT_FALSE(parse_key_chord("f13").has_value());
  EXPECT_FALSE(parse_key_chord("").has_value());
  EXPECT_EQ(key_chord_name({GLFW_KEY_TAB, GLFW_MOD_SHIFT}), "shift+tab");
  EXPECT_EQ(key_chord_name({GLFW_KEY_S, GLFW_MOD_CONTROL}), "ctrl+s");
  EXPECT_EQ(key_chord_name({GLFW_KEY_LEFT_BRACKET, 0}), "[");
}

// --- File watch

TEST(FileWatch, SeesWritesRenamesAndRemovals) {
  const auto file = std::filesystem::temp_directory_path() / ("ft_watch_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << "{}";
  FileWatch watch(file);
  EXPECT_FALSE(watch.changed());
  // mtime has nanoseconds on ext4/tmpfs, but wait out coarse file systems (1 s granularity at worst).
  auto rewrite = [&](const std::string& text) {
    const auto before = std::filesystem::last_write_time(file);
    for (int i = 0; i < 300 && std::filesystem::last_write_time(file) == before; ++i) {
      std::ofstream(file) << text;
      if (std::filesystem::last_write_time(file) == before) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  rewrite("{\"a\": 1}");
  EXPECT_TRUE(watch.changed());
  EXPECT_FALSE(watch.changed());  // once per change
  std::filesystem::remove(file);
  EXPECT_TRUE(watch.changed());
  EXPECT_FALSE(watch.changed());
  std::ofstream(file) << "{}";
  EXPECT_TRUE(watch.changed());
  rewrite("{\"b\": 2}");
  watch.acknowledge();  // our own save
  EXPECT_FALSE(watch.changed());
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace flythrough

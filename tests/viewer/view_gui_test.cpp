// End-to-end tests of `flythrough view` in a real window on a real X server (CTest runs this binary
// under xvfb-run; GLX there is Mesa's llvmpipe). They run the built binary as a user would: a
// screenshot equals `render`, keys sent through the X server with xdotool change what is shown, a
// scripted drag saved to disk moves the knot the sampled curve passes through, the watched path file
// reloads, and without a display the command fails in one line.
#include "view_gui_support.h"
#include "viewer/screen_projection.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace flythrough {
namespace {

using namespace gui_test;

TEST_F(ViewGui, FrameMatchesRender) {
  const std::string size = "--size 320x180";
  const RunResult view = run("view --frame 200 --screenshot " + quote(file("view.png")) + " " + size);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const RunResult render = run("render --frames 200,201 --quiet -o " + quote(file("render")) + " " + size);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Image shown = load(file("view.png"));
  EXPECT_EQ(shown.width, 320);
  EXPECT_EQ(shown.height, 180);
  const CompareReport same = compare_images(load(file("render/frame_00200.png")), shown, same_frame());
  EXPECT_TRUE(same.passed) << describe(same);
  // The limits do catch a frame off by one.
  const CompareReport next = compare_images(load(file("render/frame_00201.png")), shown, same_frame());
  EXPECT_FALSE(next.passed) << describe(next);

  // Without MSAA too: the viewer's target follows --samples like render's.
  ASSERT_EQ(run("view --frame 33 --samples 1 --screenshot " + quote(file("view1.png")) + " " + size).exit_code, 0);
  ASSERT_EQ(run("render --frames 33 --samples 1 --quiet -o " + quote(file("render1")) + " " + size).exit_code, 0);
  const CompareReport no_msaa =
      compare_images(load(file("render1/frame_00033.png")), load(file("view1.png")), same_frame());
  EXPECT_TRUE(no_msaa.passed) << describe(no_msaa);

  // The overlay and the HUD appear only when asked.
  ASSERT_EQ(run("view --frame 200 --overlay --screenshot " + quote(file("overlay.png")) + " " + size).exit_code, 0);
  ASSERT_EQ(run("view --frame 200 --hud --screenshot " + quote(file("hud.png")) + " " + size).exit_code, 0);
  EXPECT_TRUE(clearly_differs(shown, load(file("overlay.png"))));
  EXPECT_TRUE(clearly_differs(shown, load(file("hud.png"))));
}

// Scene animation: the paused viewer frame K poses the scene at K / fps as render's frame K does
// (scenes/test/animated.gltf; the same limits as FrameMatchesRender), and the neighbouring animated
// frame fails them.
TEST_F(ViewGui, AnimatedFrameMatchesRender) {
  const fs::path source(FLYTHROUGH_SOURCE_DIR);
  const std::string inputs = quote(source / "scenes/test/animated.gltf") + " " +
                             quote(source / "tests/golden/animated/path.json") + " --size 160x90";
  ASSERT_EQ(run("view --frame 45 --screenshot " + quote(file("anim.png")) + " " + inputs).exit_code, 0);
  const RunResult render = run("render --frames 45,60 --quiet -o " + quote(file("anim")) + " " + inputs);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Image shown = load(file("anim.png"));
  const CompareReport same = compare_images(load(file("anim/frame_00045.png")), shown, same_frame());
  EXPECT_TRUE(same.passed) << describe(same);
  const CompareReport later = compare_images(load(file("anim/frame_00060.png")), shown, same_frame());
  EXPECT_FALSE(later.passed) << describe(later);
}

TEST_F(ViewGui, KeysThroughTheXServerChangeWhatIsShown) {
  write_text(file("keys.txt"),
             "frame 100\nscreenshot a.png\n"
             "wait-key space\nwait 0.5\nscreenshot b.png\n"                    // playing
             "wait-key space\nscreenshot c.png\nwait 0.3\nscreenshot d.png\n"  // paused
             "wait-key right\nscreenshot e.png\n"                              // one frame on
             "wait-key p\nscreenshot f.png\n"                                  // overlay
             "wait-key plus\nprint\nwait 1\nquit\n");                          // wait: see the mouse test
  fs::current_path(dir_);                                                      // the script's screenshots land here
  BackgroundViewer viewer(dir_, "view --size 320x180 --script keys.txt");
  ASSERT_TRUE(wait_for_file(file("a.png"), viewer)) << viewer.err();
  const std::string window = viewer_window();
  ASSERT_FALSE(window.empty()) << "no viewer window on the X server";
  send_key(window, "space");
  ASSERT_TRUE(wait_for_file(file("b.png"), viewer)) << viewer.err();
  send_key(window, "space");
  ASSERT_TRUE(wait_for_file(file("d.png"), viewer)) << viewer.err();
  send_key(window, "Right");
  ASSERT_TRUE(wait_for_file(file("e.png"), viewer)) << viewer.err();
  send_key(window, "p");
  ASSERT_TRUE(wait_for_file(file("f.png"), viewer)) << viewer.err();
  send_key(window, "plus");
  ASSERT_EQ(viewer.wait(60), 0) << viewer.err();

  const std::string log = viewer.err();
  const auto a = screenshot_line(log, "a.png"), b = screenshot_line(log, "b.png"), c = screenshot_line(log, "c.png"),
             d = screenshot_line(log, "d.png"), e = screenshot_line(log, "e.png");
  EXPECT_EQ(a.frame, 100);
  // Space played: half a second of real time is ~15 frames; a slow machine still moves one or more.
  EXPECT_GT(b.t, a.t) << log;
  EXPECT_GE(c.t, b.t) << log;
  // Space paused: time and image stand still.
  EXPECT_EQ(d.t, c.t) << log;
  CompareThresholds exact;
  exact.pixel_threshold = 0;
  exact.max_difference = 0;
  exact.max_percent_over = 0;
  exact.max_mean = 0;
  const CompareReport paused = compare_images(load(file("c.png")), load(file("d.png")), exact);
  EXPECT_TRUE(paused.passed) << describe(paused);
  EXPECT_TRUE(clearly_differs(load(file("a.png")), load(file("b.png"))));
  // Right stepped to the next frame of the grid, which is exactly render's frame.
  EXPECT_EQ(e.frame, d.frame + 1) << log;
  // Exactly the grid time (print has all digits; the log line has 6).
  EXPECT_NE(viewer.out().find("t=" + shortest((d.frame + 1) / 30.0) + " "), std::string::npos) << viewer.out();
  ASSERT_EQ(run("render --frames " + std::to_string(e.frame) + " --quiet --size 320x180 -o " + quote(file("render")))
                .exit_code,
            0);
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", e.frame);
  const CompareReport stepped = compare_images(load(file("render") / name), load(file("e.png")), same_frame());
  EXPECT_TRUE(stepped.passed) << describe(stepped);
  // P showed the overlay; + doubled the playback speed.
  EXPECT_TRUE(clearly_differs(load(file("e.png")), load(file("f.png"))));
  EXPECT_NE(viewer.out().find("speed=2 "), std::string::npos) << viewer.out();
  EXPECT_NE(viewer.out().find("overlay=1 "), std::string::npos) << viewer.out();
}

// The position of knot `index` of a saved path file.
glm::dvec3 knot_position(const nlohmann::json& doc, int index) {
  const auto& point = doc.at("curve").at("points").at(size_t(index));
  const auto& p = point.is_array() ? point : point.at("p");
  return {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
}

TEST_F(ViewGui, ScriptedDragSavedMovesTheKnotOnTheSampledCurve) {
  const fs::path original = fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json";
  fs::copy_file(original, file("path.json"));
  const glm::dvec3 eye(12, 14, 20), look_at(0, 2, -5);
  write_text(file("edit.txt"),
             "pose 12 14 20 0 2 -5\noverlay on\n"
             "drag-knot 5 40 -30\n"  // 40 pixels right, 30 up, in the plane facing the camera
             "save " +
                 file("edited.json").string() + "\nprint\nquit\n");
  const RunResult view =
      run("view " + quote(file("path.json")) + " --size 640x360 --script " + quote(file("edit.txt")));
  ASSERT_EQ(view.exit_code, 0) << view.err;
  EXPECT_NE(view.err.find("saved " + file("edited.json").string()), std::string::npos) << view.err;
  EXPECT_NE(view.out.find("selected=5 "), std::string::npos) << view.out;

  const nlohmann::json before = nlohmann::json::parse(slurp(original));
  const nlohmann::json after = nlohmann::json::parse(slurp(file("edited.json")));
  EXPECT_EQ(after.at("version"), 1);
  EXPECT_EQ(after.at("curve").at("points").size(), before.at("curve").at("points").size());
  const glm::dvec3 old_knot = knot_position(before, 5), new_knot = knot_position(after, 5);
  // On screen the knot moved by exactly the drag (the drag plane faces the camera, so the ray math
  // inverts the projection; 1e-6 pixels is double rounding through both).
  const ScreenProjector projector(ViewCamera{eye, look_at - eye, {0, 1, 0}, 60}, 640, 360);
  const glm::dvec2 moved = *projector.project(new_knot) - *projector.project(old_knot);
  EXPECT_NEAR(moved.x, 40, 1e-6);
  EXPECT_NEAR(moved.y, -30, 1e-6);
  EXPECT_NEAR(glm::dot(new_knot - old_knot, glm::normalize(look_at - eye)), 0, 1e-9);
  for (int i = 0; i < 18; ++i) {
    if (i == 5) continue;
    EXPECT_EQ(knot_position(after, i), knot_position(before, i)) << "knot " << i;
  }

  // `sample` of the saved file: the camera passes the moved knot at curve parameter 5.
  const RunResult sample = run("sample " + quote(file("edited.json")) + " --steps 20000");
  ASSERT_EQ(sample.exit_code, 0) << sample.err;
  std::istringstream rows(sample.out);
  std::string line;
  std::getline(rows, line);                            // header: frame,time,s,param,px,py,pz,...
  std::vector<std::pair<double, glm::dvec3>> samples;  // (param, position)
  while (std::getline(rows, line)) {
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    samples.push_back({v[3], {v[4], v[5], v[6]}});
  }
  size_t after_knot = 0;
  while (after_knot < samples.size() && samples[after_knot].first < 5) ++after_knot;
  ASSERT_TRUE(after_knot >= 2 && after_knot + 1 < samples.size());
  // dP/dparam jumps at a knot (each segment has its own parameter), so extrapolate to param 5 from
  // two rows of one segment: the arriving segment's and the leaving one's. Rows are ~1.4e-3 apart in
  // the parameter, so each errs by ~|P''| h^2 ~ 1e-5; 1e-4 scene units is far below the ~1-unit move.
  auto extrapolate = [&](size_t i, size_t j) {
    const auto& [u0, p0] = samples[i];
    const auto& [u1, p1] = samples[j];
    return p0 + (p1 - p0) * ((5 - u0) / (u1 - u0));
  };
  EXPECT_LT(glm::length(extrapolate(after_knot - 2, after_knot - 1) - new_knot), 1e-4);
  EXPECT_LT(glm::length(extrapolate(after_knot, after_knot + 1) - new_knot), 1e-4);
  EXPECT_GT(glm::length(new_knot - old_knot), 0.3);
}

// The same edit with the real pointer: xdotool moves it and holds the button through the X server.
TEST_F(ViewGui, MouseThroughTheXServerSelectsAndDragsAKnot) {
  const fs::path original = fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json";
  fs::copy_file(original, file("path.json"));
  const glm::dvec3 eye(12, 14, 20), look_at(0, 2, -5);
  // "wait 1" before quit: xdotool sends a key's release after its press, and a viewer that has
  // already quit makes that request fail (BadWindow), failing the send rather than the viewer.
  write_text(file("mouse.txt"),
             "pose 12 14 20 0 2 -5\noverlay on\nscreenshot shown.png\nwait-key f12\nprint\n"
             "save " +
                 file("edited.json").string() + "\nwait 1\nquit\n");
  fs::current_path(dir_);
  BackgroundViewer viewer(dir_, "view path.json --size 640x360 --script mouse.txt");
  ASSERT_TRUE(wait_for_file(file("shown.png"), viewer)) << viewer.err();
  const std::string window = viewer_window();
  ASSERT_FALSE(window.empty()) << "no viewer window on the X server";
  const nlohmann::json before = nlohmann::json::parse(slurp(original));
  const glm::dvec3 old_knot = knot_position(before, 5);
  const ScreenProjector projector(ViewCamera{eye, look_at - eye, {0, 1, 0}, 60}, 640, 360);
  const glm::dvec2 at = *projector.project(old_knot);
  const int x = int(std::lround(at.x)), y = int(std::lround(at.y));  // within the 10-pixel pick radius
  const std::string drag = "xdotool mousemove --window " + window + " " + std::to_string(x) + " " + std::to_string(y) +
                           " mousedown 1 mousemove --window " + window + " " + std::to_string(x + 20) + " " +
                           std::to_string(y - 15) + " mousemove --window " + window + " " + std::to_string(x + 40) +
                           " " + std::to_string(y - 30) + " mouseup 1";
  ASSERT_EQ(std::system(drag.c_str()), 0) << drag;
  send_key(window, "F12");
  ASSERT_EQ(viewer.wait(60), 0) << viewer.err();
  EXPECT_NE(viewer.out().find("selected=5 "), std::string::npos) << viewer.out();
  const glm::dvec3 new_knot = knot_position(nlohmann::json::parse(slurp(file("edited.json"))), 5);
  // The knot keeps its offset from the pointer, so it moved by the pointer's 40, -30 pixels; the
  // plane faces the camera, so no depth changed (1e-6 pixels, 1e-9 units: double rounding).
  const glm::dvec2 moved = *projector.project(new_knot) - at;
  EXPECT_NEAR(moved.x, 40, 1e-6);
  EXPECT_NEAR(moved.y, -30, 1e-6);
  EXPECT_NEAR(glm::dot(new_knot - old_knot, glm::normalize(look_at - eye)), 0, 1e-9);
}

TEST_F(ViewGui, WatchedPathReloadsKeepsTimeAndSurvivesABadFile) {
  const fs::path path = file("path.json");
  const std::string original = slurp(fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes" / "default.path.json");
  write_text(path, original);
  write_text(
      file("watch.txt"),
      "frame 150\nscreenshot a.png\nwait-reload\nscreenshot b.png\nwait-reload\nscreenshot c.png\nprint\nquit\n");
  fs::current_path(dir_);
  BackgroundViewer viewer(dir_, "view path.json --size 320x180 --script watch.txt");
  ASSERT_TRUE(wait_for_file(file("a.png"), viewer)) << viewer.err();
  std::string narrower = original;
  const size_t fov = narrower.find("\"fov\": 60");
  ASSERT_NE(fov, std::string::npos);
  narrower.replace(fov, 9, "\"fov\": 35");
  write_text(path, narrower);
  ASSERT_TRUE(wait_for_file(file("b.png"), viewer)) << viewer.err();
  write_text(path, "{\"version\": 1,\n  \"duration\": }\n");
  ASSERT_TRUE(wait_for_file(file("c.png"), viewer)) << viewer.err();
  ASSERT_EQ(viewer.wait(60), 0) << viewer.err();

  const std::string log = viewer.err();
  EXPECT_NE(log.find("flythrough: reloaded path.json (file changed)"), std::string::npos) << log;
  // The bad file: one line naming it, where and what, and that the good path stays.
  const std::regex error_line("\nflythrough: path\\.json: 2:[0-9]+: [^\\n]+ \\(keeping the last good path\\)\n");
  EXPECT_TRUE(std::regex_search(log, error_line)) << log;
  EXPECT_EQ(screenshot_line(log, "a.png").t, 5.0);
  EXPECT_EQ(screenshot_line(log, "b.png").t, 5.0);                         // reloading kept the playback time
  EXPECT_TRUE(clearly_differs(load(file("a.png")), load(file("b.png"))));  // the new fov shows
  // The last good path is still shown: below the error banner the image is unchanged.
  Image b = load(file("b.png")), c = load(file("c.png"));
  const int keep_from = 80;  // the banner ends near y = 64 at 320x180
  auto crop = [keep_from](const Image& image) {
    Image part = make_image(image.width, image.height - keep_from, image.channels);
    std::copy(image.pixels.begin() + size_t(keep_from) * image.width * image.channels, image.pixels.end(),
              part.pixels.begin());
    return part;
  };
  CompareThresholds exact;
  exact.pixel_threshold = 0;
  exact.max_difference = 0;
  exact.max_percent_over = 0;
  exact.max_mean = 0;
  const CompareReport below = compare_images(crop(b), crop(c), exact);
  EXPECT_TRUE(below.passed) << describe(below);
  EXPECT_TRUE(clearly_differs(b, c));  // the banner
}

TEST_F(ViewGui, WithoutADisplayItFailsInOneLine) {
  const RunResult r = run("view", "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("flythrough: view: no display", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("flythrough render"), std::string::npos) << r.err;
}

TEST_F(ViewGui, BadInputFailsBeforeAWindowOpens) {
  RunResult r = run("view --frame 5000", "env -u DISPLAY");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "flythrough: --frame 5000: the path has 901 frames (0..900) at 30 fps\n");
  write_text(file("bad.txt"), "frame 1\njump 3\n");
  r = run("view --script " + quote(file("bad.txt")), "env -u DISPLAY");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("flythrough: " + file("bad.txt").string() + ":2: unknown command \"jump\"", 0), 0u) << r.err;
  r = run("view --background transparent", "env -u DISPLAY");
  EXPECT_EQ(r.exit_code, 2);
  // A script command that fails stops the viewer with exit 1 and names the line.
  write_text(file("fail.txt"), "select 99\nquit\n");
  r = run("view --size 160x90 --script " + quote(file("fail.txt")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(file("fail.txt").string() + ":1: select 99: no knot 99 (the path has 19)"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace flythrough

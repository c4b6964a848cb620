// The viewer without its window: keys, the mouse and scripts run ViewerState's actions, and what
// they change (playback, camera, selection, edits, messages, quitting) shows in its state.
#include "viewer/script_runner.h"
#include "viewer/viewer_state.h"

#include "zigzag_path.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace flythrough {
namespace {

constexpr Viewport kViewport{1280, 720, 1};

struct StateTest : ::testing::Test {
  std::ostringstream log;
  ViewerState state{ViewerStateOptions{.path = zigzag(), .path_name = "zigzag", .save_file = "unused.json"}, log};

  void key(int k, int mods = 0, bool repeat = false) { state.press_key(k, mods, repeat); }
  Status run(const std::string& text) {
    auto parsed = parse_view_script(text, "s.txt");
    EXPECT_TRUE(parsed) << parsed.error().message();
    ScriptRunner runner(std::move(*parsed), "s.txt", 1);
    while (runner.step(state, kViewport)) {
      if (!runner.running()) return {};
    }
    return runner.finished() ? *runner.finished() : Status{};
  }
};

TEST_F(StateTest, KeysDrivePlayback) {
  key(GLFW_KEY_SPACE);
  EXPECT_TRUE(state.playback().playing());
  key(GLFW_KEY_SPACE, 0, true);  // a repeat of Space does nothing
  EXPECT_TRUE(state.playback().playing());
  key(GLFW_KEY_SPACE);
  key(GLFW_KEY_RIGHT, 0, true);
  key(GLFW_KEY_RIGHT);
  EXPECT_EQ(state.playback().frame(), 2);
  const std::string toggled = state.playback().looping() ? "loop off" : "loop on";
  key(GLFW_KEY_L);
  EXPECT_EQ(state.status(), toggled);
  EXPECT_NE(log.str().find("flythrough: " + toggled + "\n"), std::string::npos);
}

// , and . turn the environment 15 degrees (Shift: 90), kept in [0, 360); the viewer adds it to
// --environment-rotation.
TEST_F(StateTest, EnvironmentKeysTurnTheEnvironment) {
  EXPECT_EQ(state.environment_turn_deg(), 0.0);
  key(GLFW_KEY_PERIOD);
  EXPECT_EQ(state.environment_turn_deg(), 15.0);
  EXPECT_EQ(state.status(), "environment turned 15 degrees");
  key(GLFW_KEY_COMMA);
  key(GLFW_KEY_COMMA);
  EXPECT_EQ(state.environment_turn_deg(), 345.0);
  key(GLFW_KEY_PERIOD, GLFW_MOD_SHIFT);
  EXPECT_EQ(state.environment_turn_deg(), 75.0);
  EXPECT_TRUE(state.take_dirty());
}

TEST_F(StateTest, EditingKeysNeedTheFreeCamera) {
  key(GLFW_KEY_TAB);
  EXPECT_EQ(state.status(), "editing works in the free camera: press C");
  EXPECT_FALSE(state.editor().selection());
  key(GLFW_KEY_C);
  EXPECT_EQ(state.mode(), CameraMode::Free);
  EXPECT_EQ(state.status(), "camera: free");
  key(GLFW_KEY_TAB);
  EXPECT_EQ(state.status(), "selected knot 0");
  key(GLFW_KEY_TAB, GLFW_MOD_SHIFT);
  EXPECT_EQ(state.editor().selection(), 4);
  key(GLFW_KEY_O);
  EXPECT_EQ(state.camera_name(), "orbit");
}

TEST_F(StateTest, NudgeUndoAndEscape) {
  key(GLFW_KEY_C);
  key(GLFW_KEY_B);
  EXPECT_EQ(state.status(), "no knot selected: click one or press Tab");
  key(GLFW_KEY_TAB);
  const dvec3 before = state.editor().spec().curve.points[0].p;
  key(GLFW_KEY_PAGE_UP, GLFW_MOD_CONTROL, true);
  EXPECT_GT(state.editor().spec().curve.points[0].p.y, before.y);
  EXPECT_TRUE(state.editor().modified());
  key(GLFW_KEY_Z, GLFW_MOD_CONTROL);
  EXPECT_EQ(state.editor().spec().curve.points[0].p, before);
  key(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT);  // redo: modified again
  // Esc: first deselects, then warns about unsaved edits, then quits.
  key(GLFW_KEY_ESCAPE);
  EXPECT_FALSE(state.editor().selection());
  key(GLFW_KEY_ESCAPE);
  EXPECT_EQ(state.status(), "unsaved edits: Ctrl+S saves them, Esc again quits");
  EXPECT_FALSE(state.close_requested());
  key(GLFW_KEY_H);  // another key disarms
  key(GLFW_KEY_ESCAPE);
  EXPECT_FALSE(state.close_requested());
  key(GLFW_KEY_ESCAPE);
  EXPECT_TRUE(state.close_requested());
}

TEST_F(StateTest, LookingTurnsLettersIntoFlying) {
  key(GLFW_KEY_C);
  state.mouse_button(GLFW_MOUSE_BUTTON_RIGHT, true, {10, 10}, kViewport);
  EXPECT_TRUE(state.looking());
  key(GLFW_KEY_S);  // not a screenshot while looking
  EXPECT_TRUE(state.pending_screenshots().empty());
  const dvec3 before = state.free_camera().position();
  state.fly({0, 0, 1}, false, 0.5);
  EXPECT_NE(state.free_camera().position(), before);
  state.mouse_button(GLFW_MOUSE_BUTTON_RIGHT, false, {10, 10}, kViewport);
  key(GLFW_KEY_S);
  EXPECT_EQ(state.pending_screenshots().size(), 1u);
}

TEST_F(StateTest, GTogglesShadowsAndTheHudSaysSo) {
  EXPECT_TRUE(state.shadows());  // on by default, like render
  key(GLFW_KEY_G);
  EXPECT_FALSE(state.shadows());
  EXPECT_EQ(state.status(), "shadows off");
  EXPECT_FALSE(state.hud_info(0, 0).shadows);
  ASSERT_TRUE(run("key g\n"));
  EXPECT_TRUE(state.shadows());
  EXPECT_TRUE(state.hud_info(0, 0).shadows);
}

// M runs through the file's variants in order, then back to the default materials (-1); a scene
// without variants says so and stays on its materials.
TEST_F(StateTest, MCyclesTheMaterialVariants) {
  state.press_key(GLFW_KEY_M, 0, false);
  EXPECT_EQ(state.variant(), -1);
  EXPECT_EQ(state.status(), "no material variants in this scene (KHR_materials_variants)");
  state.set_variants({"beach", "midnight"}, 1);  // started with --variant midnight
  EXPECT_EQ(state.variant(), 1);
  state.press_key(GLFW_KEY_M, 0, false);
  EXPECT_EQ(state.variant(), -1);
  EXPECT_EQ(state.status(), "variant: the default materials");
  state.press_key(GLFW_KEY_M, 0, false);
  EXPECT_EQ(state.variant(), 0);
  EXPECT_EQ(state.status(), "variant: beach");
  state.press_key(GLFW_KEY_M, 0, false);
  EXPECT_EQ(state.variant(), 1);
  EXPECT_EQ(state.status(), "variant: midnight");
  state.set_variants({"beach"}, 7);  // out of range: the default materials
  EXPECT_EQ(state.variant(), -1);
}

TEST_F(StateTest, ScriptsRunTheSameActions) {
  ASSERT_TRUE(run("frame 3\ncamera free\nselect 1\ntranslate 1 0 1 0\nhud on\nkey ctrl+z\nquit\n"));
  EXPECT_EQ(state.playback().frame(), 3);
  EXPECT_EQ(state.mode(), CameraMode::Free);
  EXPECT_EQ(state.editor().selection(), 1);
  EXPECT_TRUE(state.show_hud());
  EXPECT_EQ(state.editor().spec().curve.points[1].p, zigzag().curve.points[1].p);  // undone by the key
}

TEST_F(StateTest, ScriptFailuresNameTheLine) {
  const Status moved = run("pause\nmove 9 0 0 0\n");
  ASSERT_FALSE(moved);
  EXPECT_EQ(moved.error().message(), "s.txt:2: move 9 0 0 0: no knot 9 (the path has 5)");
  const Status clicked = run("click 10 10\n");
  ASSERT_FALSE(clicked);
  EXPECT_EQ(clicked.error().message(),
            "s.txt:1: click 10 10: mouse editing needs the free camera (camera free, or pose ...)");
  const Status waited = run("wait-key space\n");  // nothing sends it: times out after 1 s
  ASSERT_FALSE(waited);
  EXPECT_EQ(waited.error().message(), "s.txt:1: wait-key space: no such key press within 1 s");
}

// The GUI test's order of events, without its timing: the screenshot lands, the file is changed
// and reloaded before the runner steps again, and only then does wait-reload start. It must not
// wait for a second reload (that was the race that kept the watched-path GUI test out of the suite).
TEST_F(StateTest, WaitReloadCountsAReloadThatCameBeforeItStarted) {
  auto parsed = parse_view_script("screenshot a.png\nwait-reload\nquit\n", "s.txt");
  ASSERT_TRUE(parsed) << parsed.error().message();
  ScriptRunner runner(std::move(*parsed), "s.txt", 1);
  ASSERT_TRUE(runner.step(state, kViewport));  // holds for the screenshot's frame
  ASSERT_EQ(state.pending_screenshots().size(), 1u);
  state.pending_screenshots().clear();  // the frame was drawn and written
  state.reload("file changed");         // the watch fired before the next step
  runner.step(state, kViewport);
  ASSERT_TRUE(runner.finished().has_value());
  EXPECT_TRUE(*runner.finished()) << runner.finished()->error().message();
  // A wait-reload with no reload since the command before it still waits, and times out (1 s).
  EXPECT_FALSE(run("pause\nwait-reload\n"));
}

// A watched file that stops parsing keeps the last good path and holds the load's error (shown over
// the frame) until a reload succeeds.
TEST(ViewerStateReload, ABrokenFileKeepsTheLastGoodPathAndItsError) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "viewer_state_reload.json";
  const auto write = [&](const std::string& text) { std::ofstream(file, std::ios::binary) << text; };
  write(write_path_json(zigzag()));
  std::ostringstream log;
  ViewerState state({.path = zigzag(), .path_name = file.string(), .path_file = file.string()}, log);
  const double length = state.editor().path().length();
  write("{");
  state.reload("R");
  ASSERT_TRUE(state.path_error());
  EXPECT_EQ(state.path_error()->file, file.string());
  EXPECT_NE(log.str().find("flythrough: " + state.path_error()->message() + " (keeping the last good path)\n"),
            std::string::npos)
      << log.str();
  EXPECT_EQ(state.editor().path().length(), length);
  write(write_path_json(zigzag(true)));
  state.reload("R");
  EXPECT_FALSE(state.path_error());
  EXPECT_NE(state.editor().path().length(), length);
  std::filesystem::remove(file);
}

TEST_F(StateTest, ScriptedDragMovesTheKnotItPicks) {
  ASSERT_TRUE(run("pose 7 0 30 7 0 0\ndrag-knot 2 40 0\nquit\n"));
  EXPECT_EQ(state.editor().selection(), 2);
  EXPECT_GT(state.editor().spec().curve.points[2].p.x, zigzag().curve.points[2].p.x);
}

TEST_F(StateTest, HudReportsTheState) {
  state.playback().go_to_frame(30);
  const HudInfo info = state.hud_info(25, 4);
  EXPECT_EQ(info.frame, 30);
  EXPECT_EQ(info.camera, "path");
  EXPECT_EQ(info.knots, 5);
  EXPECT_EQ(info.path_name, "zigzag");
  EXPECT_EQ(info.render_fps, 25);
  EXPECT_GT(info.speed, 0);
}

// The HUD names the path's arc-length method only when it is not the default (zigzag uses the default).
TEST(StateHud, NamesANonDefaultArcLengthMethod) {
  std::ostringstream log;
  PathSpec spec = zigzag();
  EXPECT_EQ(ViewerState(ViewerStateOptions{.path = spec, .path_name = "z", .save_file = "unused.json"}, log)
                .hud_info(0, 0)
                .arc_length,
            "");
  spec.arc_length.method = ArcLengthMethod::Gauss;
  spec.arc_length.gauss_intervals = 4;
  const ViewerState state(ViewerStateOptions{.path = spec, .path_name = "z", .save_file = "unused.json"}, log);
  EXPECT_EQ(state.hud_info(0, 0).arc_length, "gauss:8:4");
}

}  // namespace
}  // namespace flythrough

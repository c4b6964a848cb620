// The viewer's side of `flythrough check` without a window: walking the findings (J), the worker that
// re-checks an edited path at most so often, the HUD lines and the overlay's finding strokes.
#include "viewer/hud.h"
#include "viewer/path_diagnostics.h"
#include "viewer/path_overlay.h"
#include "viewer/viewer_state.h"

#include "zigzag_path.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <sstream>

namespace flythrough {
namespace {

using namespace std::chrono_literals;

// 10 s at 30 fps: frames 0..300. A collision at 40-42, an empty view at 43-45 (one run with it), and a
// limit at 200.
PathDiagnostics sample_diagnostics() {
  PathDiagnostics d;
  d.frames.resize(301);
  for (std::size_t k = 0; k < d.frames.size(); ++k)
    d.frames[k] = {.clearance = 0.5 + 0.01 * double(k), .speed = 1.5, .jerk = 0.25, .angular_velocity = 12};
  d.findings = {{"collision", {40, 41, 42}, "camera passes through geometry at frames 40-42"},
                {"empty-view", {43, 44, 45}, "the view shows geometry on less than 0.5% of the frame at frames 43-45"},
                {"jerk", {200}, "jerk above 1 units/s^3 at frames 200"}};
  return d;
}

TEST(FindingWalk, JumpsFromRunToRunAndWraps) {
  const PathDiagnostics d = sample_diagnostics();
  EXPECT_EQ(next_finding_frame(d, 0, true), 40);
  EXPECT_EQ(next_finding_frame(d, 40, true), 200);  // 41..45 are the same run
  EXPECT_EQ(next_finding_frame(d, 200, true), 40);  // wraps
  EXPECT_EQ(next_finding_frame(d, 44, false), 40);  // inside a run: its start
  EXPECT_EQ(next_finding_frame(d, 40, false), 200);
  EXPECT_FALSE(next_finding_frame(PathDiagnostics{}, 3, true));
  ASSERT_EQ(findings_at(d, 42).size(), 1u);
  EXPECT_EQ(findings_at(d, 42)[0]->kind, "collision");
  EXPECT_TRUE(findings_at(d, 46).empty());
}

struct JumpTest : ::testing::Test {
  std::ostringstream log;
  ViewerState state{ViewerStateOptions{.path = zigzag(), .path_name = "zigzag", .fps = 30}, log};
};

TEST_F(JumpTest, JPausesOnTheNextFindingAndNamesIt) {
  EXPECT_FALSE(state.checks_wanted());
  state.press_key(GLFW_KEY_J, 0, false);  // nothing checked yet: asks for it
  EXPECT_TRUE(state.checks_wanted());
  EXPECT_EQ(state.playback().frame(), 0);
  state.set_diagnostics(sample_diagnostics(), state.editor().revision());
  state.playback().set_playing(true);
  state.press_key(GLFW_KEY_J, 0, false);
  EXPECT_EQ(state.playback().frame(), 40);
  EXPECT_FALSE(state.playback().playing());
  EXPECT_EQ(state.status(), "frame 40: collision");
  state.press_key(GLFW_KEY_J, GLFW_MOD_SHIFT, false);
  EXPECT_EQ(state.playback().frame(), 200);
  EXPECT_EQ(state.status(), "frame 200: jerk");
}

TEST_F(JumpTest, AnEditMakesTheDiagnosticsStaleUntilRechecked) {
  state.set_diagnostics(sample_diagnostics(), state.editor().revision());
  EXPECT_TRUE(state.diagnostics_current());
  const int before = state.editor().revision();
  ASSERT_TRUE(state.apply(state.editor().translate_knot(1, {0, 0.5, 0})));
  EXPECT_GT(state.editor().revision(), before);
  EXPECT_FALSE(state.diagnostics_current());
  state.press_key(GLFW_KEY_J, 0, false);  // still walks the last result, and says it is stale
  EXPECT_EQ(state.status(), "frame 40: collision (the edited path is being checked again)");
}

TEST(HudCheck, ShowsThisFramesNumbersAndThePathsFindings) {
  std::ostringstream log;
  ViewerState state{ViewerStateOptions{.path = zigzag(), .path_name = "zigzag", .fps = 30}, log};
  state.set_show_hud(true);
  HudInfo info = state.hud_info(0, 0);
  EXPECT_FALSE(info.check);
  EXPECT_TRUE(info.checking);
  EXPECT_EQ(hud_lines(info).back(), "check: checking the path");
  state.set_diagnostics(sample_diagnostics(), state.editor().revision());
  state.playback().go_to_frame(41);
  info = state.hud_info(0, 0);
  const auto lines = hud_lines(info);
  ASSERT_GE(lines.size(), 2u);
  // clearance 0.5 + 0.01 * 41 = 0.91
  EXPECT_EQ(lines[lines.size() - 2], "clearance 0.910   jerk 0.25 units/s^3   turn 12.0 deg/s");
  EXPECT_EQ(lines.back(), "findings collision, empty-view, jerk   J: next   here: collision");
}

// A counting checker whose runs end when the test says so.
struct FakeChecker {
  std::atomic<int> runs{0};
  std::atomic<bool> release{false};
  PathChecker checker() {
    return [this](const CameraPath& path, const Scene&) -> Result<PathDiagnostics> {
      ++runs;
      while (!release) std::this_thread::sleep_for(1ms);
      PathDiagnostics d;
      d.frames.resize(static_cast<std::size_t>(path.duration() * 10));  // tells the path apart
      return d;
    };
  }
};

TEST(DiagnosticsWorker, OneRunAtATimeAndAtMostOneStartPerInterval) {
  FakeChecker fake;
  const Scene scene;
  Result<CameraPath> path = CameraPath::build(zigzag());
  ASSERT_TRUE(path);
  DiagnosticsWorker worker(fake.checker(), 0.25);
  const auto t0 = DiagnosticsWorker::Clock::now();
  worker.update(*path, scene, 1, t0);
  worker.update(*path, scene, 2, t0 + 1s);  // one in flight: not started
  EXPECT_TRUE(worker.running());
  EXPECT_FALSE(worker.poll());
  fake.release = true;
  worker.wait();
  ASSERT_TRUE(worker.poll());
  EXPECT_EQ(fake.runs, 1);
  EXPECT_EQ(worker.latest_revision(), 1);
  ASSERT_TRUE(worker.latest());
  EXPECT_EQ(worker.latest()->frames.size(), 100u);
  worker.update(*path, scene, 1, t0 + 2s);  // revision 1 was checked already
  EXPECT_FALSE(worker.running());
  worker.update(*path, scene, 2, t0 + 100ms);  // 0.1 s after the last start: too soon
  EXPECT_FALSE(worker.running());
  worker.update(*path, scene, 2, t0 + 300ms);
  EXPECT_TRUE(worker.running());
  worker.wait();
  EXPECT_TRUE(worker.poll());
  EXPECT_EQ(fake.runs, 2);
  EXPECT_EQ(worker.latest_revision(), 2);
}

TEST(DiagnosticsWorker, AFailedRunIsItsErrorAndKeepsTheLastResult) {
  int calls = 0;
  DiagnosticsWorker worker(
      [&calls](const CameraPath&, const Scene&) -> Result<PathDiagnostics> {
        if (++calls == 1) return PathDiagnostics{};
        return fail("", "", "Embree did not start");
      },
      0);
  const Scene scene;
  Result<CameraPath> path = CameraPath::build(zigzag());
  ASSERT_TRUE(path);
  const auto t0 = DiagnosticsWorker::Clock::now();
  worker.update(*path, scene, 1, t0);
  worker.wait();
  ASSERT_TRUE(worker.poll());
  worker.update(*path, scene, 2, t0 + 1s);
  worker.wait();
  ASSERT_TRUE(worker.poll());
  ASSERT_TRUE(worker.error());
  EXPECT_EQ(worker.error()->message(), "Embree did not start");
  EXPECT_EQ(worker.latest_revision(), 1);
}

// The overlay strokes a run of flagged frames in its kind's colour; none without diagnostics.
TEST(PathOverlayFindings, StrokesTheFlaggedSpanInItsKindsColour) {
  PathEditor editor(zigzag());
  // Looking down at the zigzag (y up, x 0..14, z -2..3) from above its middle.
  const ScreenProjector projector({{7, 40, 0.5}, {0, -1, 0}, {0, 0, -1}, 60}, 800, 600);
  auto count = [](const OverlayCanvas& canvas, Rgba8 color) {
    int n = 0;
    for (const OverlayVertex& v : canvas.triangles())
      n += v.color.r == color.r && v.color.g == color.g && v.color.b == color.b;
    return n;
  };
  const CameraSample camera = editor.path().at(0);
  PathOverlayStyle style;
  style.grid_fps = 30;
  OverlayCanvas plain(projector, 1);
  draw_path_overlay(plain, editor, camera, false, style);
  EXPECT_EQ(count(plain, kCollisionColor), 0);
  OverlayCanvas flagged(projector, 1);
  const PathDiagnostics d = sample_diagnostics();
  draw_path_overlay(flagged, editor, camera, false, style, &d);
  // Frames 40-42: t 1.317..1.417 s, 4 pieces a frame -> 12 pieces of 6 vertices (two triangles) each.
  EXPECT_EQ(count(flagged, kCollisionColor), 12 * 6);
  EXPECT_EQ(count(flagged, kEmptyViewColor), 12 * 6);
  EXPECT_GT(count(flagged, kOverLimitColor), 0);
  EXPECT_EQ(finding_color("angular-velocity").r, kOverLimitColor.r);
}

}  // namespace
}  // namespace flythrough

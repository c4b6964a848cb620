// The viewer's editing model without a window: every operation's effect on the spec, the curve and the
// timing, refusals that leave the path as it was, and undo/redo.
#include "viewer/path_editor.h"

#include "pathfile/path_file.h"
#include "zigzag_path.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <random>
#include <variant>

namespace glm {
inline std::ostream& operator<<(std::ostream& os, const dvec3& v) {
  return os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
}  // namespace glm

namespace flythrough {
namespace {

// Saving is the contract: whatever the editor holds must load again as an equal path.
void expect_loadable(const PathEditor& editor) {
  const std::string json = write_path_json(editor.spec());
  auto parsed = parse_path(json, "edited");
  ASSERT_TRUE(parsed) << parsed.error().message() << "\n" << json;
  EXPECT_EQ(write_path_json(parsed->spec), json);
  // The editor's CameraPath is the one a fresh load builds: timing follows the edit exactly.
  const CameraPath fresh = CameraPath::build(parsed->spec).value();
  EXPECT_EQ(fresh.length(), editor.path().length());
  for (double t : {0.0, 1.7, 5.0, 9.99}) EXPECT_EQ(fresh.at(t).position, editor.path().at(t).position) << "t " << t;
}

TEST(PathEditor, MoveKnotPutsTheCurveThroughIt) {
  PathEditor editor(zigzag());
  const dvec3 target(5, 3, -1);
  const EditResult r = editor.move_knot(1, target);
  ASSERT_TRUE(r.has_value()) << edit_message(r);
  EXPECT_EQ(editor.spec().curve.points[1].p, target);
  // Knot 1 starts segment 1: the curve passes it at global parameter 1 exactly (Hermite endpoints).
  EXPECT_EQ(editor.path().curve().position(1.0), target);
  EXPECT_TRUE(editor.modified());
  expect_loadable(editor);
}

// The save (write_path_json) keeps the path's arc-length method through an edit, and the editor's
// CameraPath uses it: a 200-chord table is ~1e-5 L off the exact length on this zigzag, not 1e-13.
TEST(PathEditor, ArcLengthMethodSurvivesAnEditAndSave) {
  PathSpec spec = zigzag();
  spec.arc_length.method = ArcLengthMethod::ChordTable;  // three.js's scheme: 200 samples, linear
  PathEditor editor(spec);
  ASSERT_TRUE(editor.move_knot(1, dvec3(5, 3, -1)).has_value());
  const std::string json = write_path_json(editor.spec());
  EXPECT_NE(json.find(R"("arc_length": {"method": "chord-table", "samples": 200, "lookup": "linear"})"),
            std::string::npos)
      << json;
  auto parsed = parse_path(json, "edited");
  ASSERT_TRUE(parsed) << parsed.error().message();
  EXPECT_EQ(parsed->spec.arc_length.method, ArcLengthMethod::ChordTable);
  EXPECT_EQ(editor.path().arc_length().table_size(), 201u);
  expect_loadable(editor);
}

TEST(PathEditor, MoveOntoNeighbourIsRefusedAndChangesNothing) {
  PathEditor editor(zigzag());
  const std::string before = write_path_json(editor.spec());
  const EditResult r = editor.move_knot(2, editor.spec().curve.points[1].p);
  EXPECT_FALSE(r.has_value());
  // The refusal says where and what, in the path file's own words.
  EXPECT_NE(edit_message(r).find("/curve/points/2"), std::string::npos) << edit_message(r);
  EXPECT_EQ(write_path_json(editor.spec()), before);
  EXPECT_FALSE(editor.can_undo());
  EXPECT_FALSE(editor.modified());
}

TEST(PathEditor, InsertAtParamKeepsTheCurveShape) {
  for (bool closed : {false, true}) {
    PathEditor editor(zigzag(closed));
    const CameraPath before = editor.path();
    const double split = 2.3;  // segment 2, u = 0.3
    const EditResult r = editor.insert_at_param(split);
    ASSERT_TRUE(r.has_value()) << edit_message(r);
    ASSERT_EQ(editor.knot_count(), 6);
    EXPECT_EQ(editor.selection(), 3);
    const MotionCurve& old_curve = before.curve();
    const MotionCurve& new_curve = editor.path().curve();
    // The new knot is the old curve's point; both halves are exact restrictions of the old cubic, so
    // positions agree to rounding (1e-12 of the ~15-unit scale).
    EXPECT_LT(glm::length(editor.spec().curve.points[3].p - old_curve.position(split)), 1e-12);
    for (int k = 0; k <= 200; ++k) {
      const double param = old_curve.param_end() * k / 200;
      const SegmentPoint at = old_curve.locate(param);
      double mapped = param;
      if (at.index == 2) mapped = at.u < 0.3 ? 2 + at.u / 0.3 : 3 + (at.u - 0.3) / 0.7;
      else if (at.index > 2) mapped = param + 1;
      EXPECT_LT(glm::length(new_curve.position(mapped) - old_curve.position(param)), 1e-11)
          << "closed " << closed << " param " << param;
    }
    // Same curve, same length (both tables are exact to ~1e-13 relative).
    EXPECT_NEAR(editor.path().length(), before.length(), 1e-10 * before.length());
    expect_loadable(editor);
  }
}

TEST(PathEditor, InsertOnAKnotIsRefused) {
  PathEditor editor(zigzag());
  EXPECT_FALSE(editor.insert_at_param(2.0).has_value());
  EXPECT_FALSE(editor.insert_at_param(-1).has_value());
  EXPECT_EQ(editor.knot_count(), 5);
}

// Keyed (imported) paths: each knot owns a rotation, so a delete removes it with the knot and an
// insert, which would need a rotation nobody gave, is refused with the reason.
TEST(PathEditor, KeyedKnotsKeepTheirRotations) {
  PathSpec spec = zigzag(false, TimingMode::KnotTimes);
  spec.orientation.mode = OrientationMode::Keyed;
  for (size_t i = 0; i < spec.curve.points.size(); ++i)
    spec.orientation.rotations.push_back(glm::angleAxis(0.3 * double(i), dvec3(0, 1, 0)));
  PathEditor editor(spec);
  const EditResult insert = editor.insert_at_param(1.5);
  ASSERT_FALSE(insert.has_value());
  EXPECT_NE(insert.error().message().find("keyed path"), std::string::npos) << insert.error().message();
  ASSERT_TRUE(editor.delete_knot(2).has_value());
  ASSERT_EQ(editor.spec().orientation.rotations.size(), 4u);
  EXPECT_EQ(editor.spec().orientation.rotations[2], spec.orientation.rotations[3]);
  expect_loadable(editor);
}

TEST(PathEditor, InsertInKnotTimesModeKeepsThePassingTime) {
  PathEditor editor(zigzag(false, TimingMode::KnotTimes));
  const CameraPath before = editor.path();
  const double t_pass = 5.0;  // between knot 2 (3.5 s) and knot 3 (7 s)
  const double param = before.at(t_pass).param;
  ASSERT_TRUE(editor.insert_at_param(param).has_value());
  const auto& times = editor.spec().timing.times;
  ASSERT_EQ(times.size(), 6u);
  // Bisection to 1e-12 of the duration on a monotone param(t).
  EXPECT_NEAR(times[3], t_pass, 1e-9);
  EXPECT_EQ(times[2], 3.5);
  EXPECT_EQ(times[4], 7.0);
  // The camera still passes the old knots at their times.
  EXPECT_LT(glm::length(editor.path().at(7.0).position - before.at(7.0).position), 1e-9);
  expect_loadable(editor);
}

TEST(PathEditor, InsertAtPointGoesBetweenTheNearestKnotsOrAtAnEnd) {
  PathEditor editor(zigzag());
  const dvec3 near_segment_1 = editor.path().curve().position(1.5) + dvec3(0, 0.5, 0);
  ASSERT_TRUE(editor.insert_at_point(near_segment_1).has_value());
  EXPECT_EQ(editor.spec().curve.points[2].p, near_segment_1);
  EXPECT_EQ(editor.selection(), 2);

  ASSERT_TRUE(editor.insert_at_point({-5, 0, 0}).has_value());  // before the start, against the direction of travel
  EXPECT_EQ(editor.spec().curve.points[0].p, dvec3(-5, 0, 0));
  const dvec3 past_end = editor.spec().curve.points.back().p + dvec3(3, 0, -5);
  ASSERT_TRUE(editor.insert_at_point(past_end).has_value());
  EXPECT_EQ(editor.spec().curve.points.back().p, past_end);
  EXPECT_EQ(editor.knot_count(), 8);
  expect_loadable(editor);
}

TEST(PathEditor, DeleteKeepsTheMinimumAndValidTimes) {
  PathEditor editor(zigzag(false, TimingMode::KnotTimes));
  ASSERT_TRUE(editor.delete_knot(0).has_value());
  EXPECT_EQ(editor.spec().timing.times.front(), 0.0);
  ASSERT_TRUE(editor.delete_knot(editor.knot_count() - 1).has_value());
  EXPECT_EQ(editor.spec().timing.times.back(), editor.spec().duration);
  ASSERT_TRUE(editor.delete_knot(0).has_value());
  EXPECT_EQ(editor.knot_count(), 2);
  const EditResult r = editor.delete_knot(0);
  EXPECT_FALSE(r.has_value());
  EXPECT_NE(edit_message(r).find("at least 2"), std::string::npos) << edit_message(r);
  expect_loadable(editor);

  PathEditor closed(zigzag(true));
  ASSERT_TRUE(closed.delete_knot(1).has_value());
  ASSERT_TRUE(closed.delete_knot(1).has_value());
  EXPECT_FALSE(closed.delete_knot(1).has_value());  // a closed curve keeps 3
}

TEST(PathEditor, JoinedTangentsTurnTogetherBrokenOnesApart) {
  PathEditor editor(zigzag());
  ASSERT_FALSE(editor.is_broken(2));
  const KnotTangents before = editor.tangents(2);
  const dvec3 out(1, 3, 0);
  ASSERT_TRUE(editor.set_tangent(2, TangentHandle::Out, out).has_value());
  const KnotTangents joined = editor.tangents(2);
  EXPECT_EQ(joined.out, out);
  // The incoming tangent turns to the same direction and keeps its length (1e-12: one normalization).
  EXPECT_LT(glm::length(glm::normalize(joined.in) - glm::normalize(out)), 1e-12);
  EXPECT_NEAR(glm::length(joined.in), glm::length(before.in), 1e-12 * glm::length(before.in));
  EXPECT_FALSE(editor.is_broken(2));

  ASSERT_TRUE(editor.toggle_broken(2).has_value());
  EXPECT_TRUE(editor.is_broken(2));
  EXPECT_EQ(editor.tangents(2).in, joined.in);  // breaking alone changes no shape
  ASSERT_TRUE(editor.set_tangent(2, TangentHandle::Out, {0, 0, 4}).has_value());
  EXPECT_EQ(editor.tangents(2).in, joined.in);
  EXPECT_EQ(editor.tangents(2).out, dvec3(0, 0, 4));

  ASSERT_TRUE(editor.toggle_broken(2).has_value());  // rejoin: one direction again
  EXPECT_FALSE(editor.is_broken(2));
  const KnotTangents rejoined = editor.tangents(2);
  EXPECT_LT(glm::length(glm::cross(glm::normalize(rejoined.in), glm::normalize(rejoined.out))), 1e-12);
  expect_loadable(editor);
}

TEST(PathEditor, HandlesSitAtAThirdOfTheTangentAndDragBack) {
  PathEditor editor(zigzag());
  const dvec3 p = editor.spec().curve.points[1].p;
  EXPECT_LT(glm::length(editor.handle_position(1, TangentHandle::Out) - (p + editor.tangents(1).out / 3.0)), 1e-15);
  EXPECT_LT(glm::length(editor.handle_position(1, TangentHandle::In) - (p - editor.tangents(1).in / 3.0)), 1e-15);
  const dvec3 where = p + dvec3(0.5, 1, 0.25);
  ASSERT_TRUE(editor.set_handle_position(1, TangentHandle::In, where).has_value());
  EXPECT_LT(glm::length(editor.handle_position(1, TangentHandle::In) - where), 1e-12);
  // Ends of an open curve have one tangent.
  EXPECT_FALSE(editor.has_tangent(0, TangentHandle::In));
  EXPECT_FALSE(editor.set_tangent(0, TangentHandle::In, {1, 0, 0}).has_value());
  EXPECT_FALSE(editor.toggle_broken(4).has_value());
  ASSERT_TRUE(editor.reset_tangents(1).has_value());
  EXPECT_FALSE(editor.spec().curve.points[1].in.has_value());
}

TEST(PathEditor, UndoAndRedoWalkTheHistory) {
  PathEditor editor(zigzag());
  const std::string original = write_path_json(editor.spec());
  ASSERT_TRUE(editor.move_knot(1, {4, 2, 0}).has_value());
  const std::string after_move = write_path_json(editor.spec());
  ASSERT_TRUE(editor.insert_at_param(0.5).has_value());
  ASSERT_TRUE(editor.delete_knot(4).has_value());
  ASSERT_TRUE(editor.undo().has_value());
  ASSERT_TRUE(editor.undo().has_value());
  EXPECT_EQ(write_path_json(editor.spec()), after_move);
  ASSERT_TRUE(editor.undo().has_value());
  EXPECT_EQ(write_path_json(editor.spec()), original);
  EXPECT_FALSE(editor.undo().has_value());
  ASSERT_TRUE(editor.redo().has_value());
  EXPECT_EQ(write_path_json(editor.spec()), after_move);
  // A new edit forgets what could have been redone.
  ASSERT_TRUE(editor.cycle_ease().has_value());
  EXPECT_FALSE(editor.can_redo());
  expect_loadable(editor);
}

TEST(PathEditor, ADragIsOneUndoStep) {
  PathEditor editor(zigzag());
  const std::string original = write_path_json(editor.spec());
  editor.begin_drag();
  for (int i = 1; i <= 10; ++i) ASSERT_TRUE(editor.move_knot(2, {8, 0.1 * i, 3}).has_value());
  editor.end_drag();
  EXPECT_EQ(editor.spec().curve.points[2].p, dvec3(8, 1, 3));
  ASSERT_TRUE(editor.undo().has_value());
  EXPECT_EQ(write_path_json(editor.spec()), original);
  EXPECT_FALSE(editor.can_undo());
  // A drag that changed nothing leaves no step.
  editor.begin_drag();
  editor.end_drag();
  EXPECT_FALSE(editor.can_undo());
}

TEST(PathEditor, EaseAndOrientationCycle) {
  PathEditor editor(zigzag());
  std::vector<std::string> eases;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(editor.cycle_ease().has_value());
    eases.push_back(ease_name(editor.spec().timing.ease.kind));
  }
  // No velocity samples: the cycle skips "velocity".
  EXPECT_EQ(eases, (std::vector<std::string>{"sine", "sine-line-sine", "parabolic", "minimum-jerk", "linear"}));
  const dvec3 center(7, 1, 1);
  std::vector<std::string> modes;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(editor.cycle_orientation(center).has_value());
    modes.push_back(orientation_name(editor.spec().orientation.mode));
    if (editor.spec().orientation.mode == OrientationMode::CenterOfInterest) {
      EXPECT_EQ(editor.spec().orientation.center, center);
      EXPECT_EQ(*editor.path().orientation().aim_point(0), center);
    }
  }
  EXPECT_EQ(modes,
            (std::vector<std::string>{"frenet", "rotation-minimizing", "look-ahead", "center-of-interest", "follow"}));
  PathEditor timed(zigzag(false, TimingMode::KnotTimes));
  EXPECT_FALSE(timed.cycle_ease().has_value());
}

TEST(PathEditor, SelectionWrapsAndSurvivesReset) {
  PathEditor editor(zigzag());
  editor.select_previous();
  EXPECT_EQ(editor.selection(), 4);
  editor.select_next();
  EXPECT_EQ(editor.selection(), 0);
  editor.select(9);
  EXPECT_FALSE(editor.selection().has_value());
  editor.select(3);
  ASSERT_TRUE(editor.move_knot(3, {12, 3, 3}).has_value());
  ASSERT_TRUE(editor.reset(zigzag()));
  EXPECT_EQ(editor.selection(), 3);
  EXPECT_FALSE(editor.modified());
  EXPECT_FALSE(editor.can_undo());
}

// Random edits with a fixed seed: after every accepted or refused one, the document stays loadable
// and the CameraPath is the one a fresh load builds.
TEST(PathEditor, RandomEditsStayLoadable) {
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> coord(-10, 10), unit(0, 1);
  for (bool closed : {false, true}) {
    for (TimingMode timing : {TimingMode::ArcLength, TimingMode::KnotTimes}) {
      PathEditor editor(zigzag(closed, timing));
      for (int step = 0; step < 60; ++step) {
        const int op = int(rng() % 8);
        const int knot = int(rng() % unsigned(editor.knot_count()));
        EditResult r;
        switch (op) {
          case 0: r = editor.move_knot(knot, {coord(rng), coord(rng), coord(rng)}); break;
          case 1: r = editor.insert_at_param(unit(rng) * editor.path().curve().param_end()); break;
          case 2: r = editor.insert_at_point({coord(rng), coord(rng), coord(rng)}); break;
          case 3: r = editor.delete_knot(knot); break;
          case 4:
            r = editor.set_tangent(knot, rng() % 2 ? TangentHandle::In : TangentHandle::Out,
                                   {coord(rng), coord(rng), coord(rng)});
            break;
          case 5: r = editor.toggle_broken(knot); break;
          case 6: r = editor.cycle_orientation({1, 2, 3}); break;
          case 7: r = editor.undo(); break;
        }
        SCOPED_TRACE("closed " + std::to_string(closed) + " step " + std::to_string(step) + " op " +
                     std::to_string(op) + ": " + edit_message(r));
        expect_loadable(editor);
        if (testing::Test::HasFailure()) return;
      }
    }
  }
}

TEST(PathEditor, NearestParamFindsTheClosestPoint) {
  PathEditor editor(zigzag());
  const MotionCurve& curve = editor.path().curve();
  for (double param : {0.0, 0.37, 1.5, 2.99, 4.0}) {
    // The point itself: golden-section search converges to 1e-12 in u, so the point to ~1e-11.
    EXPECT_LT(glm::length(curve.position(nearest_param(curve, curve.position(param))) - curve.position(param)), 1e-9)
        << "param " << param;
  }
}

// ---- C2 paths (continuity "c2"): global support, handles pin, inserts re-solve ----

PathSpec c2_zigzag(bool closed = false) {
  PathSpec spec = zigzag(closed);
  spec.curve.continuity = Continuity::C2;
  return spec;
}

// Moving the last knot of a C2 path moves the first segment too (the overlay draws the whole curve
// from the rebuilt path every frame, so it shows it); a C1 path keeps its first segment.
TEST(PathEditorC2, MovingAKnotMovesTheWholeSpline) {
  for (Continuity continuity : {Continuity::C1, Continuity::C2}) {
    PathSpec spec = zigzag();
    spec.curve.continuity = continuity;
    PathEditor editor(spec);
    const dvec3 before = editor.path().curve().position(0.5);
    ASSERT_TRUE(editor.move_knot(4, dvec3(14, 3, -2)).has_value());
    const double moved = glm::length(editor.path().curve().position(0.5) - before);
    if (continuity == Continuity::C2) {
      EXPECT_GT(moved, 1e-4);
    } else {
      EXPECT_EQ(moved, 0);
    }
    expect_loadable(editor);
  }
}

// The handles show the spline's tangents (joined: C1 at every knot); dragging one pins that knot
// (the spline splits there); T (reset tangents) unpins it and the spline is C2 there again.
TEST(PathEditorC2, HandlesPinAndResetUnpins) {
  for (bool closed : {false, true}) {
    PathEditor editor(c2_zigzag(closed));
    const std::string original = write_path_json(editor.spec());
    EXPECT_FALSE(editor.is_broken(2));
    const dvec3 out = editor.tangents(2).out;
    ASSERT_TRUE(editor.set_tangent(2, TangentHandle::Out, 1.5 * out).has_value());
    EXPECT_EQ(editor.path().curve().segment(2).m0, 1.5 * out);
    EXPECT_TRUE(editor.spec().curve.points[2].out.has_value());
    EXPECT_EQ(editor.spec().curve.continuity, Continuity::C2);
    expect_loadable(editor);
    ASSERT_TRUE(editor.reset_tangents(2).has_value());
    EXPECT_EQ(write_path_json(editor.spec()), original);
  }
}

// An insert on a C2 path adds the knot alone (no tangents pinned at it or its neighbours), so the
// path stays one C2 spline through the new knot.
TEST(PathEditorC2, InsertAddsAKnotWithoutTangents) {
  PathEditor editor(c2_zigzag());
  const dvec3 on_curve = editor.path().curve().position(1.5);
  ASSERT_TRUE(editor.insert_at_param(1.5).has_value());
  for (const KnotSpec& knot : editor.spec().curve.points) {
    EXPECT_FALSE(knot.in.has_value());
    EXPECT_FALSE(knot.out.has_value());
  }
  EXPECT_EQ(editor.spec().curve.points[2].p, on_curve);
  expect_loadable(editor);
}

}  // namespace
}  // namespace flythrough

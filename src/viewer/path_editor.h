// PathEditor: the viewer's editing model, free of GL and windows. It holds a PathSpec, the selected
// knot, which knots have broken tangents, and an undo/redo history; every operation produces a new
// spec, checks it the way a path file is checked (written with write_path_json and read back with
// parse_path, so a saved edit always loads) and rebuilds the CameraPath with exact arc-length
// tables, so the timing of every frame follows the edit. A refused edit leaves everything as it was
// and says why.
//
//   flythrough::PathEditor editor(spec);
//   editor.select(3);
//   EditResult r = editor.move_knot(3, {1, 2, 0});     // done: *r == "moved knot 3"
//   editor.insert_at_param(4.5);                        // splits segment 4 without changing its shape
//   editor.undo();                                      // back to the moved knot
//   std::string json = write_path_json(editor.spec());  // what Ctrl+S saves
//
// Tangent handles are drawn where a Bezier editor would put its control points: the outgoing handle
// at P + out / 3 and the incoming one at P - in / 3 (a Hermite segment's Bezier control points).
#pragma once

#include "base/error.h"
#include "motion/camera_path.h"
#include "motion/curve.h"
#include "motion/path_spec.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

enum class TangentHandle { In, Out };

// What an edit did ("moved knot 3"), or why it was refused (the Error's what); one line either way.
using EditResult = Result<std::string>;

// The line to show for an edit, done or refused.
inline std::string edit_message(const EditResult& result) { return result ? *result : result.error().message(); }

struct PathEditorSettings {
  MotionSettings motion;  // frame tables of the rebuilt CameraPath (its arc length is the spec's)
  int undo_limit = 200;   // snapshots kept; the oldest are dropped beyond this
  // An insertion closer than this (in local u) to an existing knot is refused: it would duplicate it.
  double min_insert_u = 1e-6;
  // sin of the angle under which incoming and outgoing tangents count as one direction (joined).
  double joined_tolerance = 1e-9;
  // Samples per segment when looking for the curve point nearest to a position (then refined by
  // golden-section search to 1e-12 in u).
  int nearest_samples = 64;
};

class PathEditor {
 public:
  // `spec` must build (as parse_path returns it, or a built CameraPath's spec()): one that does not
  // is a bug in the caller, thrown as std::logic_error and reported as an internal error.
  explicit PathEditor(PathSpec spec, const PathEditorSettings& settings = {});

  const PathSpec& spec() const { return spec_; }
  const CameraPath& path() const { return path_; }
  // Counts the times path() was rebuilt (edits, undo, redo, reset): what the viewer's checks follow.
  int revision() const { return revision_; }
  int knot_count() const { return static_cast<int>(spec_.curve.points.size()); }
  std::optional<int> selection() const { return selection_; }

  // Tangents of knot i as the curve uses them (set or made by the tangent rule). A knot without an
  // arriving (leaving) segment, i.e. the first (last) of an open curve, has no In (Out) tangent.
  KnotTangents tangents(int knot) const;
  bool has_tangent(int knot, TangentHandle handle) const;
  dvec3 handle_position(int knot, TangentHandle handle) const;
  // Broken: in and out may point different ways (set by toggle_broken, or directions differ).
  bool is_broken(int knot) const;

  // Selection is not an edit (no undo step). Out-of-range indices select nothing.
  void select(std::optional<int> knot);
  void select_next();
  void select_previous();

  EditResult move_knot(int knot, const dvec3& position);
  EditResult translate_knot(int knot, const dvec3& delta);
  // Splits the segment at global curve parameter `param` by a knot on the curve; neighbouring
  // tangents are set so the curve keeps its exact shape (C2 paths: no tangents are set, the spline
  // is re-solved through the new knot and moves a little). In knot-times mode the new knot gets the
  // time at which the camera passed that point. Selects the new knot.
  EditResult insert_at_param(double param);
  // Adds a knot at `position` (e.g. the free camera's): between the two knots around the nearest
  // point of the curve, or before the first / after the last knot of an open curve when the position
  // lies beyond that end. Its tangents come from the tangent rule. Selects the new knot.
  EditResult insert_at_point(const dvec3& position);
  EditResult delete_knot(int knot);
  // Sets one tangent. Joined knots turn the other tangent with it, keeping the other's length.
  EditResult set_tangent(int knot, TangentHandle handle, const dvec3& tangent);
  // The same, from where the handle is dragged to (see the header comment).
  EditResult set_handle_position(int knot, TangentHandle handle, const dvec3& position);
  // Breaks a joined knot (shape unchanged, handles then move alone) or rejoins a broken one (both
  // turned to their mean direction, lengths kept).
  EditResult toggle_broken(int knot);
  // Back to the tangents of the curve's tangent rule.
  EditResult reset_tangents(int knot);
  // linear -> sine -> sine-line-sine -> parabolic -> minimum-jerk (-> velocity, when the path has
  // velocity samples).
  EditResult cycle_ease();
  // follow -> frenet -> rotation-minimizing -> look-ahead -> center-of-interest; entering
  // center-of-interest with the default center (0, 0, 0) aims at `scene_center` instead.
  EditResult cycle_orientation(const dvec3& scene_center);

  // A drag is one undo step: between begin_drag and end_drag, edits change the spec but push no
  // snapshot; end_drag pushes the state from before the drag if anything changed.
  void begin_drag();
  void end_drag();
  bool dragging() const { return drag_start_.has_value(); }

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  EditResult undo();
  EditResult redo();

  // Unsaved changes since construction, reset() or mark_saved().
  bool modified() const { return modified_; }
  void mark_saved() { modified_ = false; }
  // Replaces the document (a path file reloaded from disk): clears history, keeps the selection
  // when it is still in range. A spec CameraPath::build refuses is its Error, and changes nothing.
  Status reset(PathSpec spec);

 private:
  struct Snapshot {
    PathSpec spec;
    std::vector<bool> broken;
    std::optional<int> selection;
  };

  EditResult commit(PathSpec candidate, std::vector<bool> broken, std::optional<int> selection, std::string what);
  Snapshot snapshot() const { return {spec_, broken_, selection_}; }
  void restore(Snapshot s);
  bool valid_knot(int knot) const { return knot >= 0 && knot < knot_count(); }
  double time_at_param(double param) const;
  std::optional<int> segment_into(int knot) const;    // the segment arriving at knot
  std::optional<int> segment_out_of(int knot) const;  // the segment leaving knot

  PathEditorSettings settings_;
  PathSpec spec_;
  CameraPath path_;
  std::vector<bool> broken_;
  std::optional<int> selection_;
  std::vector<Snapshot> undo_, redo_;
  std::optional<Snapshot> drag_start_;
  bool drag_changed_ = false;
  bool modified_ = false;
  int revision_ = 0;
};

// The path format's names: "linear", "sine-line-sine", ...; "follow", "look-ahead", ...
const char* ease_name(EaseKind kind);
const char* orientation_name(OrientationMode mode);

// The global curve parameter of the point of `curve` nearest to `position`: `samples_per_segment`
// samples per segment, then golden-section search around the best one to 1e-12 in u.
double nearest_param(const MotionCurve& curve, const dvec3& position, int samples_per_segment = 64);

}  // namespace flythrough

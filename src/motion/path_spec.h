// PathSpec: the camera path as written in a path file (format v1, docs/path-format.md), already
// validated. The path-file parser (src/pathfile) fills it; CameraPath (camera_path.h) turns it into
// motion. Plain data with the format's defaults, so tests can also build one by hand:
//
//   flythrough::PathSpec spec;
//   spec.duration = 10;
//   spec.curve.points = {KnotSpec{{0, 0, 0}, {}, {}}, KnotSpec{{10, 0, 0}, {}, {}}};
//   auto path = flythrough::CameraPath::build(spec);
#pragma once

#include "motion/arc_length_settings.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

using dvec3 = glm::dvec3;
using dquat = glm::dquat;

// A key of a scalar motion curve over time: (time in seconds, value).
struct ScalarKey {
  double t = 0;
  double value = 0;
};

// How Catmull-Rom tangents are initialized: knot intervals |P[i+1]-P[i]|^alpha, alpha = 0, 0.5, 1.
enum class TangentRule { CatmullRom, Centripetal, Chordal };

// One knot of the motion curve. Tangents are dP/du along the direction of travel, in the local
// parameter of the segment they belong to: `in` ends the segment arriving here, `out` starts the
// one leaving. Unset tangents are initialized by the curve's TangentRule.
struct KnotSpec {
  dvec3 p{0};
  std::optional<dvec3> in;
  std::optional<dvec3> out;
};

// C1: each knot's tangents from the TangentRule (Catmull-Rom family; acceleration jumps at knots).
// C2: the interpolating cubic spline with the rule's knot spacing (acceleration continuous; c2_spline.h).
enum class Continuity { C1, C2 };

struct CurveSpec {
  TangentRule type = TangentRule::CatmullRom;
  Continuity continuity = Continuity::C1;
  bool closed = false;  // closed needs >= 3 points, open >= 2
  std::vector<KnotSpec> points;
};

enum class EaseKind { Linear, Sine, SineLineSine, Parabolic, Velocity, MinimumJerk };

// How a velocity ease joins its samples: C1 straight lines (today's; acceleration jumps at the
// samples), C2 the monotone cubic through them (acceleration continuous).
enum class VelocityJoin { C1, C2 };

struct EaseSpec {
  EaseKind kind = EaseKind::Linear;
  double k1 = 0.2, k2 = 0.8;  // sine-line-sine: 0 < k1 < k2 < 1
  double t1 = 0.2, t2 = 0.8;  // parabolic: 0 < t1 <= t2 < 1
  // velocity: (t, v) with t strictly increasing from 0 to 1, v >= 0, not all zero.
  std::vector<ScalarKey> velocity;
  VelocityJoin join = VelocityJoin::C1;  // velocity: the file's "join"
};

enum class TimingMode { ArcLength, KnotTimes };

struct TimingSpec {
  TimingMode mode = TimingMode::ArcLength;
  EaseSpec ease;              // arc-length mode
  std::vector<double> times;  // knot-times mode: one per knot (closed: one more), 0 .. duration
};

enum class OrientationMode { Follow, Frenet, RotationMinimizing, LookAhead, CenterOfInterest, Keyed };

struct OrientationSpec {
  OrientationMode mode = OrientationMode::Follow;
  std::optional<double> distance;  // look-ahead arc length; default: path length / 20
  dvec3 center{0};                 // center-of-interest
  dvec3 up{0, 1, 0};               // world up
  std::vector<ScalarKey> roll;     // degrees about forward over time; empty: no roll
  // keyed: one unit camera-to-world rotation per knot (glTF camera: looks down local -Z, +Y up),
  // slerped along the curve parameter between knots (frames.h).
  std::vector<dquat> rotations;
};

// The path file's optional "animation" key: which of the scene's glTF animations play along the
// path and on what clock (docs/animation.md). Plain data; the app resolves names against the scene.
struct AnimationSpec {
  std::vector<std::string> play;  // animation names, indices as decimal text, "all" or "none"; empty: all
  double offset = 0;              // scene seconds before the animations start (>= 0)
  double speed = 1;               // animation seconds per scene second (> 0)
  bool loop = true;               // false: each holds its last key after its end
};

// The frame rate of a path that names none, of the orbit, of imports without timing: said once.
inline constexpr double kDefaultFps = 30;

// The frame rates every command and file takes (--fps, a path's /fps, sequence.json's /fps), one
// rule so a frame grid that renders is one a video can hold: libav's time base is 1 / fps as a
// rational of terms up to 2^20 (av_d2q), and a packet's duration must fit in 31 bits of the
// stream's ticks, which mp4/mov raise to >= 10000 a second, so 1e-6 fps (1.6e10 ticks a frame) was
// refused by the muxer after every frame had been rendered. 0.001 fps (1000 s a frame, 2e7 ticks)
// leaves a factor 100; 1000 fps keeps rates like 29.97 exact (1000 * 1001 < 2^20).
inline constexpr double kMinFps = 0.001;
inline constexpr double kMaxFps = 1000;
inline constexpr const char* kFpsRangeRule = "must be in 0.001..1000 frames a second (what a video's time base holds)";
inline bool fps_in_range(double fps) { return fps >= kMinFps && fps <= kMaxFps; }

struct PathSpec {
  double duration = 0;              // seconds, > 0
  double fps = kDefaultFps;         // frame rate of the render frame grid
  double fov = 60;                  // vertical fov in degrees when fov_keys is empty
  std::vector<ScalarKey> fov_keys;  // animated vertical fov in degrees, monotone cubic in time
  CurveSpec curve;
  TimingSpec timing;
  OrientationSpec orientation;
  ArcLengthSettings arc_length;            // the file's "arc_length" object; default when absent
  std::optional<AnimationSpec> animation;  // the file's "animation" object, when present
  // The file's "environment" (image-based lighting, not motion): FILE.hdr|.exr relative to the
  // path file, "studio" or "none"; empty when absent. --environment overrides it.
  std::string environment;
};

}  // namespace flythrough

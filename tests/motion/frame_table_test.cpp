// Orientation keeps no frame table for frenet and rotation-minimizing: these tests compare its
// frames with the table's (frame_table_reference.h, the build as it was) bit for bit, at every
// table sample, between samples and at CameraPath times, on closed and open paths, vertical
// starts, Frenet straight spans and inflections, rolled and twisted loops, and for several
// checkpoint spacings. Tolerance: none (==), since the frames must be the table's exactly.
#include "motion/camera_path.h"

#include "frame_table_reference.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace flythrough {
namespace {

using std::numbers::pi;

// Differing components between Orientation and the table at `queries` arc lengths: every table
// sample, the midpoints between samples, and CameraPath::at on a grid of times.
int count_differences(const PathSpec& spec, int spacing, const std::string& context) {
  MotionSettings settings;
  settings.frames.transport_checkpoint_spacing = spacing;
  const CameraPath path = CameraPath::build(spec, settings).value();
  const FrameTableReference table(path.curve(), path.arc_length(), spec.orientation, settings.frames);
  if (!table.usable()) {
    ADD_FAILURE() << context << ": straight everywhere (frenet is follow); not a table case";
    return 0;
  }
  const Orientation& o = path.orientation();
  const double length = path.length();
  int differ = 0;
  auto compare = [&](double s, double t) {
    const double param = path.arc_length().param_at(s);
    const int d = frame_bits_differ(o.frame_at(s, param, t), table.frame_at(s, param, t));
    if (d != 0 && differ == 0) ADD_FAILURE() << context << ": first difference at s = " << s;
    differ += d;
  };
  for (size_t k = 0; k < table.size(); ++k) {
    const double s = table.sample_s(k), t = spec.duration * s / length;
    compare(s, t);
    if (k + 1 < table.size()) compare(0.5 * (s + table.sample_s(k + 1)), t);
  }
  for (int i = 0; i <= 997; ++i) {
    const CameraSample sample = path.at(spec.duration * i / 997);
    differ += frame_bits_differ(sample.frame, table.frame_at(sample.s, sample.param, sample.t));
  }
  return differ;
}

struct NamedPath {
  std::string name;
  PathSpec spec;
};

std::vector<NamedPath> table_paths() {
  std::vector<NamedPath> paths;
  std::vector<dvec3> loop;  // closed, leaving its plane: RMF comes back twisted (a seam to spread)
  for (int i = 0; i < 9; ++i) {
    const double a = 2 * pi * i / 9;
    loop.push_back({6 * std::cos(a), 2 * std::sin(2 * a), 6 * std::sin(a)});
  }
  paths.push_back({"twisted-loop", path_through(loop, 10, true)});
  paths.push_back({"helix", path_through(helix_points(4, 3, 8, 2))});
  // Starts straight up (world up along the tangent), then turns over.
  paths.push_back({"vertical", path_through({{0, 0, 0}, {0, 5, 0}, {0, 10, 0}, {3, 12, 0}, {3, 20, 1}})});
  // A collinear run in the middle: Catmull-Rom segments there are straight (no Frenet up).
  paths.push_back({"straight-span",
                   path_through({{-10, 1, 3}, {-5, 1, 0}, {0, 1, 0}, {5, 1, 0}, {10, 1, 0}, {15, 1, 0}, {20, 4, 3}})});
  std::vector<dvec3> wave;  // a planar S: curvature changes sign at each inflection
  for (int i = 0; i <= 12; ++i) wave.push_back({i, 0, 3 * std::sin(i * 0.9)});
  paths.push_back({"inflections", path_through(wave)});
  PathSpec rolled = path_through(helix_points(5, 2, 6, 1), 10, false);
  rolled.orientation.roll = {{0, 0}, {4, 90}, {10, -30}};
  paths.push_back({"rolled", rolled});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-20, 20);
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<dvec3> points;
    for (int i = 0; i < 7; ++i) points.push_back({coord(rng), coord(rng), coord(rng)});
    PathSpec spec = path_through(points, 10, trial % 2 == 1);
    spec.curve.type = static_cast<TangentRule>(trial % 3);
    paths.push_back({"random-" + std::to_string(trial), spec});
  }
  return paths;
}

TEST(FrameTable, TablelessFramesAreTheTablesBitForBit) {
  for (NamedPath& p : table_paths()) {
    for (OrientationMode mode : {OrientationMode::Frenet, OrientationMode::RotationMinimizing}) {
      p.spec.orientation.mode = mode;
      for (int spacing : {1, 8, 64}) {
        const std::string context =
            p.name + (mode == OrientationMode::Frenet ? " frenet" : " rmf") + " spacing " + std::to_string(spacing);
        EXPECT_EQ(count_differences(p.spec, spacing, context), 0) << context;
        if (mode == OrientationMode::Frenet) break;  // frenet keeps no checkpoints
      }
    }
  }
}

// A spacing past the table's end (one checkpoint: every frame carried from the first sample).
TEST(FrameTable, OneCheckpointForTheWholePath) {
  PathSpec spec = path_through(helix_points(4, 3, 4, 1), 10, true);
  spec.orientation.mode = OrientationMode::RotationMinimizing;
  EXPECT_EQ(count_differences(spec, 100000, "closed helix, one checkpoint"), 0);
}

// The table check above catches a wrong sign rule only where signs flip: this path's Frenet up
// flips at each inflection, so the comparison fails if the kept flips were ignored.
TEST(FrameTable, FrenetSignsFlipOnThisPath) {
  std::vector<dvec3> wave;
  for (int i = 0; i <= 12; ++i) wave.push_back({i, 0, 3 * std::sin(i * 0.9)});
  PathSpec spec = path_through(wave);
  spec.orientation.mode = OrientationMode::Frenet;
  const CameraPath path = CameraPath::build(spec).value();
  int flips = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double s = path.length() * i / 1000, param = path.arc_length().param_at(s);
    const auto raw = frenet_up(path.curve(), param, 1e-9);
    if (raw && glm::dot(*raw, path.orientation().frame_at(s, param, 0).up) < 0) ++flips;
  }
  EXPECT_GT(flips, 100);
}

}  // namespace
}  // namespace flythrough

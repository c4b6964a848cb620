// Tests for the path-file reader and writer (src/pathfile): every error a user can make gets one
// line with the right WHERE, warnings name ignored keys, defaults match docs/path-format.md, and
// write_path_json round-trips exactly.
#include "pathfile/path_file.h"

#include "motion/arc_length_spec.h"
#include "motion/camera_path.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace flythrough {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = FLYTHROUGH_SOURCE_DIR;
const fs::path kGoodDir = kSourceDir / "tests/data/paths/good";
const fs::path kBadDir = kSourceDir / "tests/data/paths/bad";

const Error& error_of(const Result<ParsedPath>& result) {
  static const Error none{"", "", "(parsed without error)"};
  return result ? none : result.error();
}

// Parses `text` and fails the test (with the message) unless it is accepted.
ParsedPath parse_ok(const std::string& text, const std::string& name = "test.json") {
  Result<ParsedPath> result = parse_path(text, name);
  if (const Error* error = result ? nullptr : &result.error()) {
    ADD_FAILURE() << "unexpected error: " << error->message() << "\ninput:\n" << text;
    return {};
  }
  return std::move(*result);
}

ParsedPath load_ok(const fs::path& file) {
  Result<ParsedPath> result = load_path_file(file);
  if (const Error* error = result ? nullptr : &result.error()) {
    ADD_FAILURE() << "unexpected error: " << error->message();
    return {};
  }
  return std::move(*result);
}

std::vector<fs::path> json_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A valid document with `extra` spliced in as further top-level members.
std::string doc_with(const std::string& extra) {
  return R"({"duration": 10, "curve": {"points": [[0, 1, 0], [10, 1, 0]]})" +
         (extra.empty() ? std::string() : ", " + extra) + "}";
}

void expect_keys_eq(const std::vector<ScalarKey>& a, const std::vector<ScalarKey>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t) << what << "[" << i << "].t";
    EXPECT_EQ(a[i].value, b[i].value) << what << "[" << i << "].value";
  }
}

// Exact equality: the writer prints shortest round-trip decimals, so every double must come back
// bit-identical; no tolerance is needed or wanted.
void expect_spec_eq(const PathSpec& a, const PathSpec& b) {
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.fov, b.fov);
  expect_keys_eq(a.fov_keys, b.fov_keys, "fov_keys");
  EXPECT_EQ(a.curve.type, b.curve.type);
  EXPECT_EQ(a.curve.continuity, b.curve.continuity);
  EXPECT_EQ(a.curve.closed, b.curve.closed);
  ASSERT_EQ(a.curve.points.size(), b.curve.points.size());
  for (std::size_t i = 0; i < a.curve.points.size(); ++i) {
    EXPECT_EQ(a.curve.points[i].p, b.curve.points[i].p) << "point " << i;
    EXPECT_EQ(a.curve.points[i].in, b.curve.points[i].in) << "point " << i;
    EXPECT_EQ(a.curve.points[i].out, b.curve.points[i].out) << "point " << i;
  }
  EXPECT_EQ(a.timing.mode, b.timing.mode);
  EXPECT_EQ(a.timing.ease.kind, b.timing.ease.kind);
  EXPECT_EQ(a.timing.ease.k1, b.timing.ease.k1);
  EXPECT_EQ(a.timing.ease.k2, b.timing.ease.k2);
  EXPECT_EQ(a.timing.ease.t1, b.timing.ease.t1);
  EXPECT_EQ(a.timing.ease.t2, b.timing.ease.t2);
  expect_keys_eq(a.timing.ease.velocity, b.timing.ease.velocity, "velocity");
  EXPECT_EQ(a.timing.ease.join, b.timing.ease.join);
  EXPECT_EQ(a.timing.times, b.timing.times);
  EXPECT_EQ(a.orientation.mode, b.orientation.mode);
  EXPECT_EQ(a.orientation.distance, b.orientation.distance);
  EXPECT_EQ(a.orientation.center, b.orientation.center);
  EXPECT_EQ(a.orientation.up, b.orientation.up);
  expect_keys_eq(a.orientation.roll, b.orientation.roll, "roll");
  ASSERT_EQ(a.orientation.rotations.size(), b.orientation.rotations.size());
  for (std::size_t i = 0; i < a.orientation.rotations.size(); ++i)
    EXPECT_EQ(a.orientation.rotations[i], b.orientation.rotations[i]);
  // describe() prints every field the method reads, shortest round-trip, so equal text is equal settings.
  EXPECT_EQ(describe(a.arc_length), describe(b.arc_length));
  EXPECT_EQ(is_default(a.arc_length), is_default(b.arc_length));
  ASSERT_EQ(a.animation.has_value(), b.animation.has_value());
  if (a.animation) {
    EXPECT_EQ(a.animation->play, b.animation->play);
    EXPECT_EQ(a.animation->offset, b.animation->offset);
    EXPECT_EQ(a.animation->speed, b.animation->speed);
    EXPECT_EQ(a.animation->loop, b.animation->loop);
  }
  EXPECT_EQ(a.environment, b.environment);
}

// ---- the bad-input corpus: tests/data/paths/bad/<what-it-breaks>.json ----

struct BadCase {
  const char* name;    // file name without .json
  const char* where;   // exact WHERE
  const char* phrase;  // must appear in WHAT
};

const BadCase kBadCases[] = {
    // The comma itself (line 3, column 46), not the '}' after it on line 4 that nlohmann stops at.
    {"syntax-trailing-comma", "3:46", "trailing comma before '}' (JSON allows none)"},
    {"syntax-trailing-comma-array", "4:32", "trailing comma before ']' (JSON allows none)"},
    {"syntax-unterminated", "4:1", "unexpected end of input"},
    {"syntax-empty", "1:1", "unexpected end of input"},
    {"syntax-comment", "2:3", "syntax error"},
    {"syntax-single-quotes", "1:2", "syntax error"},
    {"syntax-trailing-garbage", "1:63", "expected end of input"},
    {"number-overflow", "2:19", "number overflow"},
    {"top-level-array", "(root)", "expected a JSON object at the top level, got array"},
    {"top-level-number", "(root)", "got number"},
    {"duplicate-key", "/duration", "duplicate key \"duration\""},
    {"duplicate-key-in-point", "/curve/points/1/p", "duplicate key \"p\""},
    {"unknown-key-root", "/speed",
     "unknown key \"speed\" (allowed: $schema, version, duration, fps, fov, curve, timing, orientation, arc_length, animation, environment)"},
    {"unknown-key-curve", "/curve/tension", "unknown key \"tension\" (allowed: type, continuity, closed, points)"},
    {"unknown-key-point", "/curve/points/1/tangnet", "unknown key \"tangnet\" (allowed: p, tangent, in, out)"},
    {"unknown-key-timing", "/timing/speed",
     "unknown key \"speed\" (allowed: mode, ease, k1, k2, t1, t2, velocity, join, times)"},
    {"unknown-key-orientation", "/orientation/target",
     "unknown key \"target\" (allowed: mode, distance, center, up, roll, rotations)"},
    {"unknown-key-fov", "/fov/interp", "unknown key \"interp\" (allowed: keys)"},
    {"version-2", "/version", "unsupported version 2 (this reader supports 1)"},
    {"version-string", "/version", "expected a number, got string"},
    {"schema-not-string", "/$schema", "expected a string, got number"},
    {"environment-not-string", "/environment", "expected a string, got number"},
    {"environment-empty", "/environment",
     "expected FILE.hdr, FILE.exr (relative to this file), \"studio\" or \"none\", got \"\""},
    {"duration-missing", "/duration", "missing required key"},
    {"duration-zero", "/duration", "must be > 0, got 0"},
    {"duration-negative", "/duration", "must be > 0, got -1"},
    {"duration-string", "/duration", "expected a number, got string"},
    {"duration-boolean", "/duration", "expected a number, got boolean"},
    {"duration-null", "/duration", "expected a number, got null"},
    {"fps-zero", "/fps", "must be > 0, got 0"},
    {"fps-negative", "/fps", "must be > 0, got -29.97"},
    {"fov-zero", "/fov", "must be in (0, 180) degrees, got 0"},
    {"fov-180", "/fov", "must be in (0, 180) degrees, got 180"},
    {"fov-string", "/fov", "expected a number of degrees or {\"keys\""},
    {"fov-keys-missing", "/fov/keys", "missing required key"},
    {"fov-keys-empty", "/fov/keys", "needs at least 1 key"},
    {"fov-keys-not-increasing", "/fov/keys/2/0", "must be strictly increasing: got 5 after 5"},
    {"fov-keys-out-of-range", "/fov/keys/1/1", "must be in (0, 180) degrees, got 190"},
    {"fov-keys-triple", "/fov/keys/0", "expected a pair [time_s, degrees], got an array of 3 elements"},
    {"curve-missing", "/curve", "missing required key"},
    {"curve-not-object", "/curve", "expected an object, got array"},
    {"curve-type-unknown", "/curve/type",
     "unknown value \"bezier\" (allowed: \"catmull-rom\", \"centripetal\", \"chordal\")"},
    {"curve-closed-not-boolean", "/curve/closed", "expected true or false, got number"},
    {"points-missing", "/curve/points", "missing required key"},
    {"points-not-array", "/curve/points", "expected an array of points, got object"},
    {"points-too-few-open", "/curve/points", "an open curve needs at least 2 points, got 1"},
    {"points-too-few-closed", "/curve/points", "a closed curve needs at least 3 points, got 2"},
    {"point-two-numbers", "/curve/points/1", "expected 3 numbers [x, y, z], got 2 elements"},
    {"point-four-numbers", "/curve/points/0", "expected 3 numbers [x, y, z], got 4 elements"},
    {"point-string-coordinate", "/curve/points/1/1", "expected a number, got string"},
    {"point-boolean-coordinate", "/curve/points/1/2", "expected a number, got boolean"},
    {"point-coordinate-out-of-range", "/curve/points/1/0", "out of range (|x| <= 1e100), got 1e+101"},
    {"point-null", "/curve/points/1", "expected a point [x, y, z] or {\"p\": [x, y, z], ...}, got null"},
    {"point-object-missing-p", "/curve/points/1/p", "missing required key"},
    {"point-tangent-with-in", "/curve/points/1/tangent", "not both"},
    {"point-tangent-out-of-range", "/curve/points/0/out/1", "out of range"},
    {"points-duplicate-consecutive", "/curve/points/2", "duplicates point 1"},
    {"points-duplicate-closed-last-first", "/curve/points/3", "duplicates point 0"},
    {"points-all-equal", "/curve/points", "zero-length curve"},
    {"timing-not-object", "/timing", "expected an object, got string"},
    {"timing-mode-unknown", "/timing/mode", "unknown value \"uniform\" (allowed: \"arc-length\", \"knot-times\")"},
    {"ease-unknown", "/timing/ease",
     "unknown value \"cubic\" (allowed: \"linear\", \"sine\", \"sine-line-sine\", \"parabolic\", \"velocity\", "
     "\"minimum-jerk\")"},
    {"curve-continuity-unknown", "/curve/continuity", "unknown value \"c3\" (allowed: \"c1\", \"c2\")"},
    {"curve-continuity-not-string", "/curve/continuity", "expected a string, got number"},
    {"velocity-join-unknown", "/timing/join", "unknown value \"cubic\" (allowed: \"c1\", \"c2\")"},
    {"velocity-join-not-string", "/timing/join", "expected a string, got boolean"},
    {"k1-out-of-range", "/timing/k1", "must be in (0, 1), got 0"},
    {"k2-out-of-range", "/timing/k2", "must be in (0, 1), got 1"},
    {"k1-not-less-than-k2", "/timing/k2", "must be > k1 (0.6), got 0.6"},
    {"k1-above-default-k2", "/timing/k1", "must be < k2 (0.8, the default), got 0.9"},
    {"t1-out-of-range", "/timing/t1", "must be in (0, 1), got -0.1"},
    {"t2-out-of-range", "/timing/t2", "must be in (0, 1), got 1"},
    {"t1-greater-than-t2", "/timing/t2", "must be >= t1 (0.7), got 0.3"},
    {"k1-unused-wrong-type", "/timing/k1", "expected a number, got string"},
    {"velocity-missing", "/timing/velocity", "missing required key"},
    {"velocity-too-few", "/timing/velocity", "needs at least 2 samples [t, v], got 1"},
    {"velocity-negative", "/timing/velocity/1/1", "must be >= 0, got -0.5"},
    {"velocity-all-zero", "/timing/velocity", "all velocities are 0"},
    {"velocity-not-from-zero", "/timing/velocity/0/0", "first sample's t must be exactly 0, got 0.1"},
    {"velocity-not-to-one", "/timing/velocity/1/0", "last sample's t must be exactly 1, got 0.9"},
    {"velocity-not-increasing", "/timing/velocity/2/0", "t must be strictly increasing: got 0.4 after 0.5"},
    {"velocity-sample-not-pair", "/timing/velocity/1", "expected a pair [t, v], got number"},
    {"times-missing", "/timing/times", "missing required key"},
    {"times-wrong-count", "/timing/times", "expected 2 times (one per point), got 3"},
    {"times-wrong-count-closed", "/timing/times",
     "expected 4 times (one per point, plus one for the return to the first point of a closed curve), got 3"},
    {"times-not-increasing", "/timing/times/2", "strictly increasing: got 4 after 6"},
    {"times-first-not-zero", "/timing/times/0", "first time must be exactly 0, got 1"},
    {"times-last-not-duration", "/timing/times/1", "last time must equal duration (10), got 9.5"},
    {"times-not-numbers", "/timing/times/1", "expected a number, got string"},
    {"orientation-not-object", "/orientation", "expected an object, got string"},
    {"orientation-mode-unknown", "/orientation/mode",
     "unknown value \"orbit\" (allowed: \"follow\", \"frenet\", \"rotation-minimizing\", \"look-ahead\", \"center-of-interest\", \"keyed\")"},
    {"keyed-rotations-missing", "/orientation/rotations", "missing required key (mode \"keyed\" needs a quaternion"},
    {"keyed-rotations-count", "/orientation/rotations", "expected one rotation per knot (2), got 3"},
    {"keyed-rotation-not-unit", "/orientation/rotations/1",
     "must be a unit quaternion (length 1 to 1e-6), got length 2"},
    {"keyed-rotation-three-numbers", "/orientation/rotations/0", "expected a quaternion [x, y, z, w], got array"},
    {"center-missing", "/orientation/center", "missing required key"},
    {"center-two-numbers", "/orientation/center", "expected 3 numbers [x, y, z], got 2 elements"},
    {"distance-zero", "/orientation/distance", "must be > 0 (arc length ahead), got 0"},
    {"distance-negative", "/orientation/distance", "must be > 0 (arc length ahead), got -2"},
    {"distance-out-of-range", "/orientation/distance", "out of range (<= 1e100), got 1e+300"},
    {"up-zero", "/orientation/up", "must be non-zero"},
    {"up-not-array", "/orientation/up", "expected an array of 3 numbers [x, y, z], got string"},
    {"roll-not-increasing", "/orientation/roll/2/0", "must be strictly increasing: got 1 after 2"},
    {"roll-string-degrees", "/orientation/roll/0/1", "expected a number, got string"},
    {"arc-length-not-object", "/arc_length", "expected an object such as {\"method\": \"chord-table\""},
    {"arc-length-method-missing", "/arc_length/method",
     "missing required key (allowed: chord-table, adaptive-chord, gauss, adaptive-gauss)"},
    {"arc-length-method-unknown", "/arc_length/method", "unknown value \"simpson\" (allowed: chord-table"},
    {"arc-length-samples-zero", "/arc_length/samples", "must be a whole number from 1 to 1000000, got 0"},
    {"arc-length-samples-fraction", "/arc_length/samples", "must be a whole number from 1 to 1000000, got 200.5"},
    {"arc-length-samples-string", "/arc_length/samples", "must be a whole number from 1 to 1000000, got \"200\""},
    {"arc-length-lookup-unknown", "/arc_length/lookup", "unknown value \"cubic\" (allowed: round, linear)"},
    {"arc-length-inverse-for-chord-table", "/arc_length/inverse",
     "unknown key \"inverse\" for chord-table (allowed: samples, lookup)"},
    {"arc-length-key-of-other-method", "/arc_length/samples",
     "unknown key \"samples\" for adaptive-chord (allowed: tolerance)"},
    {"arc-length-chord-tolerance-too-small", "/arc_length/tolerance", "must be a number from 1e-9 to 1, got 1e-12"},
    {"arc-length-gauss-order-out-of-range", "/arc_length/order", "must be a whole number from 1 to 64, got 65"},
    {"arc-length-gauss-pieces-zero", "/arc_length/pieces", "must be a whole number from 1 to 1024, got 0"},
    {"arc-length-adaptive-gauss-tolerance-too-small", "/arc_length/tolerance",
     "must be a number from 1e-15 to 1, got 1e-16"},
    {"arc-length-adaptive-gauss-order-1", "/arc_length/order", "must be a whole number from 2 to 64, got 1"},
    {"arc-length-inverse-unknown", "/arc_length/inverse",
     "unknown value \"regula-falsi\" (allowed: bisection, newton, secant, newton-bisection)"},
    {"arc-length-value-boolean", "/arc_length/order", "expected a number or a name, got boolean"},
    {"nested-too-deep", "/curve", "nested deeper than 64 levels"},
    {"animation-not-object", "/animation", "expected an object such as {\"play\": \"all\", \"speed\": 1}, got string"},
    {"animation-unknown-key", "/animation/rate", "unknown key \"rate\" (allowed: play, offset, speed, loop)"},
    {"animation-speed-zero", "/animation/speed", "must be > 0, got 0"},
    {"animation-offset-negative", "/animation/offset", "must be >= 0 seconds, got -1"},
    {"animation-loop-string", "/animation/loop", "expected true or false, got string"},
    {"animation-play-empty-array", "/animation/play", "is an empty array"},
    {"animation-play-negative-index", "/animation/play/1", "an animation index must be an integer >= 0, got -1"},
    {"animation-play-boolean", "/animation/play", "expected an animation name or index, got boolean"},
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadFile : public testing::TestWithParam<BadCase> {};

TEST_P(BadFile, ReportsWhereAndWhat) {
  const BadCase& c = GetParam();
  const fs::path file = kBadDir / (std::string(c.name) + ".json");
  const Result<ParsedPath> result = load_path_file(file);
  ASSERT_FALSE(result) << file << " was accepted";
  const Error& error = result.error();
  EXPECT_EQ(error.file, file.string());
  EXPECT_EQ(error.where, c.where) << error.message();
  EXPECT_NE(error.what.find(c.phrase), std::string::npos) << "expected \"" << c.phrase << "\" in: " << error.message();
  EXPECT_EQ(error.message(), error.file + ": " + error.where + ": " + error.what);
  EXPECT_EQ(error.message().find('\n'), std::string::npos) << "message must be one line";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadFile, testing::ValuesIn(kBadCases), [](const auto& info) {
  std::string name = info.param.name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
});

TEST(BadCorpus, TableListsEveryFileOnce) {
  std::set<std::string> listed;
  for (const BadCase& c : kBadCases) EXPECT_TRUE(listed.insert(c.name).second) << "listed twice: " << c.name;
  std::set<std::string> on_disk;
  for (const fs::path& file : json_files(kBadDir)) on_disk.insert(file.stem().string());
  EXPECT_EQ(listed, on_disk);
}

// ---- the good examples: tests/data/paths/good/*.json ----

TEST(GoodExamples, EveryFileParsesWithoutWarnings) {
  const auto files = json_files(kGoodDir);
  ASSERT_GE(files.size(), 9u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const ParsedPath parsed = load_ok(file);
    EXPECT_TRUE(parsed.warnings.empty()) << parsed.warnings.front().message();
  }
}

TEST(GoodExamples, CoverEveryEaseAndOrientationMode) {
  std::set<EaseKind> eases;
  std::set<OrientationMode> orientations;
  std::set<TangentRule> rules;
  std::set<TimingMode> timings;
  for (const fs::path& file : json_files(kGoodDir)) {
    const PathSpec spec = load_ok(file).spec;
    if (spec.timing.mode == TimingMode::ArcLength) eases.insert(spec.timing.ease.kind);
    orientations.insert(spec.orientation.mode);
    rules.insert(spec.curve.type);
    timings.insert(spec.timing.mode);
  }
  EXPECT_EQ(eases.size(), 6u);
  EXPECT_EQ(orientations.size(), 6u);
  EXPECT_EQ(rules.size(), 3u);
  EXPECT_EQ(timings.size(), 2u);
}

TEST(Defaults, MinimalFileGetsDocumentedDefaults) {
  const PathSpec spec = load_ok(kGoodDir / "minimal.json").spec;
  EXPECT_EQ(spec.duration, 10);
  EXPECT_EQ(spec.fps, 30);
  EXPECT_EQ(spec.fov, 60);
  EXPECT_TRUE(spec.fov_keys.empty());
  EXPECT_EQ(spec.curve.type, TangentRule::CatmullRom);
  EXPECT_FALSE(spec.curve.closed);
  ASSERT_EQ(spec.curve.points.size(), 2u);
  EXPECT_EQ(spec.curve.points[1].p, dvec3(10, 1.5, 0));
  EXPECT_FALSE(spec.curve.points[0].in);
  EXPECT_FALSE(spec.curve.points[0].out);
  EXPECT_EQ(spec.timing.mode, TimingMode::ArcLength);
  EXPECT_EQ(spec.timing.ease.kind, EaseKind::Linear);
  EXPECT_EQ(spec.timing.ease.k1, 0.2);
  EXPECT_EQ(spec.timing.ease.k2, 0.8);
  EXPECT_EQ(spec.timing.ease.t1, 0.2);
  EXPECT_EQ(spec.timing.ease.t2, 0.8);
  EXPECT_TRUE(spec.timing.times.empty());
  EXPECT_EQ(spec.orientation.mode, OrientationMode::Follow);
  EXPECT_FALSE(spec.orientation.distance);
  EXPECT_EQ(spec.orientation.up, dvec3(0, 1, 0));
  EXPECT_TRUE(spec.orientation.roll.empty());
}

TEST(Animation, KeyReadsEveryMember) {
  const PathSpec spec = load_ok(kGoodDir / "animation.json").spec;
  ASSERT_TRUE(spec.animation);
  EXPECT_EQ(spec.animation->play, (std::vector<std::string>{"move", "0"}));
  EXPECT_EQ(spec.animation->offset, 0.5);
  EXPECT_EQ(spec.animation->speed, 2);
  EXPECT_FALSE(spec.animation->loop);
  EXPECT_FALSE(load_ok(kGoodDir / "minimal.json").spec.animation);  // absent: all play, at the defaults
  const PathSpec one = parse_ok(doc_with(R"("animation": {"play": "Walk"})")).spec;
  EXPECT_EQ(one.animation->play, std::vector<std::string>{"Walk"});
  EXPECT_EQ(one.animation->speed, 1);
  EXPECT_TRUE(one.animation->loop);
}

TEST(Defaults, EaseParametersDefaultWhenOmitted) {
  const PathSpec sls = parse_ok(doc_with(R"("timing": {"ease": "sine-line-sine", "k2": 0.9})")).spec;
  EXPECT_EQ(sls.timing.ease.k1, 0.2);
  EXPECT_EQ(sls.timing.ease.k2, 0.9);
  const PathSpec parabolic = parse_ok(doc_with(R"("timing": {"ease": "parabolic", "t1": 0.5})")).spec;
  EXPECT_EQ(parabolic.timing.ease.t1, 0.5);
  EXPECT_EQ(parabolic.timing.ease.t2, 0.8);
  const PathSpec look = parse_ok(doc_with(R"("orientation": {"mode": "look-ahead"})")).spec;
  EXPECT_FALSE(look.orientation.distance) << "default distance is left to CameraPath (path length / 20)";
}

TEST(Values, FullFileReadsEveryKey) {
  const PathSpec spec = load_ok(kGoodDir / "full.json").spec;
  EXPECT_EQ(spec.duration, 12);
  EXPECT_EQ(spec.fps, 24);
  expect_keys_eq(spec.fov_keys, {{0, 60}, {6, 40}, {12, 55}}, "fov_keys");
  EXPECT_EQ(spec.curve.type, TangentRule::Centripetal);
  EXPECT_EQ(spec.timing.ease.kind, EaseKind::SineLineSine);
  EXPECT_EQ(spec.timing.ease.k1, 0.1);
  EXPECT_EQ(spec.timing.ease.k2, 0.75);
  EXPECT_EQ(spec.orientation.mode, OrientationMode::LookAhead);
  EXPECT_EQ(spec.orientation.distance, 3.5);
  EXPECT_EQ(spec.orientation.up, dvec3(0, 1, 0)) << "[0, 2, 0] is stored normalized";
  expect_keys_eq(spec.orientation.roll, {{0, 0}, {6, 15}, {12, 0}}, "roll");
}

TEST(Values, AllThreePointForms) {
  const auto& points = load_ok(kGoodDir / "full.json").spec.curve.points;
  ASSERT_EQ(points.size(), 5u);
  // [x, y, z]: no tangents, the TangentRule fills them.
  EXPECT_EQ(points[0].p, dvec3(0, 1.7, 8));
  EXPECT_FALSE(points[0].in);
  EXPECT_FALSE(points[0].out);
  // "tangent" sets both.
  EXPECT_EQ(points[1].in, dvec3(1, 0, -1));
  EXPECT_EQ(points[1].out, dvec3(1, 0, -1));
  // "in" and "out" separately.
  EXPECT_EQ(points[2].in, dvec3(0.5, 0, -1));
  EXPECT_EQ(points[2].out, dvec3(1, 0.2, -0.5));
  // "out" alone leaves "in" to the rule.
  EXPECT_FALSE(points[3].in);
  EXPECT_EQ(points[3].out, dvec3(1, 0, 0));
}

TEST(Values, FractionalFps) {
  EXPECT_EQ(parse_ok(doc_with(R"("fps": 29.97)")).spec.fps, 29.97);
  EXPECT_EQ(parse_ok(doc_with(R"("fps": 23.976)")).spec.fps, 23.976);
}

TEST(Values, FovNumberAndKeys) {
  const PathSpec fixed = parse_ok(doc_with(R"("fov": 35.5)")).spec;
  EXPECT_EQ(fixed.fov, 35.5);
  EXPECT_TRUE(fixed.fov_keys.empty());
  const PathSpec animated = parse_ok(doc_with(R"("fov": {"keys": [[2, 90]]})")).spec;
  expect_keys_eq(animated.fov_keys, {{2, 90}}, "fov_keys");
  EXPECT_EQ(animated.fov, 60) << "with keys, fov keeps its default and is unused";
}

TEST(Values, RollKeysInAnyMode) {
  const PathSpec spec = parse_ok(doc_with(R"("orientation": {"mode": "frenet", "roll": [[0, -10], [3.5, 720]]})")).spec;
  expect_keys_eq(spec.orientation.roll, {{0, -10}, {3.5, 720}}, "roll");
  EXPECT_TRUE(parse_ok(doc_with(R"("orientation": {"roll": []})")).spec.orientation.roll.empty());
}

TEST(Values, KnotTimesLastSnapsToDuration) {
  // The file says 3.9999999999: within 1e-9 * duration of 4, stored as exactly 4.
  const PathSpec spec = load_ok(kGoodDir / "knot-times-open-tangents.json").spec;
  EXPECT_EQ(spec.timing.times, (std::vector<double>{0, 1.25, 4}));
  const PathSpec closed = load_ok(kGoodDir / "knot-times-closed.json").spec;
  EXPECT_EQ(closed.timing.times, (std::vector<double>{0, 2, 5.5, 9}));
  // Just outside the tolerance is an error.
  const Error error =
      error_of(parse_path(doc_with(R"("timing": {"mode": "knot-times", "times": [0, 9.9999999]})"), "t.json"));
  EXPECT_EQ(error.where, "/timing/times/1");
}

TEST(Values, UpIsNormalized) {
  auto up_of = [](const std::string& up) {
    return parse_ok(doc_with(R"("orientation": {"up": )" + up + "}")).spec.orientation.up;
  };
  // 1e-15: a few ulps of 1; normalizing costs at most that.
  const dvec3 a = up_of("[3, 4, 0]");
  EXPECT_NEAR(a.x, 0.6, 1e-15);
  EXPECT_NEAR(a.y, 0.8, 1e-15);
  EXPECT_EQ(a.z, 0);
  EXPECT_EQ(up_of("[1e-300, 0, 0]"), dvec3(1, 0, 0)) << "tiny vectors normalize without underflow";
  const dvec3 big = up_of("[1e100, 1e100, 0]");
  EXPECT_NEAR(big.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(big.y, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(up_of("[0, 0, -1]"), dvec3(0, 0, -1));
}

TEST(Values, IntegersAndFloatsAreBothNumbers) {
  const PathSpec spec =
      parse_ok(
          R"({"duration": 1e1, "fps": 30.0, "curve": {"points": [[0, 0, 0], [18446744073709551615, -9223372036854775808, 0.5]]}})")
          .spec;
  EXPECT_EQ(spec.duration, 10);
  EXPECT_EQ(spec.fps, 30);
  EXPECT_EQ(spec.curve.points[1].p, dvec3(18446744073709551615.0, -9223372036854775808.0, 0.5));
}

// ---- warnings: keys the chosen ease or mode ignores ----

struct WarningCase {
  const char* name;
  const char* extra;    // top-level members added to a valid document
  const char* warning;  // the one expected warning, after "w.json: "
};

void PrintTo(const WarningCase& c, std::ostream* os) { *os << c.extra; }

class Warning : public testing::TestWithParam<WarningCase> {};

TEST_P(Warning, NamesIgnoredKeyAndKeepsDefault) {
  const ParsedPath parsed = parse_ok(doc_with(GetParam().extra), "w.json");
  ASSERT_EQ(parsed.warnings.size(), 1u) << GetParam().extra;
  EXPECT_EQ(parsed.warnings[0].message(), std::string("w.json: ") + GetParam().warning);
  const EaseSpec defaults;
  EXPECT_EQ(parsed.spec.timing.ease.k1, defaults.k1);
  EXPECT_EQ(parsed.spec.timing.ease.t1, defaults.t1);
  EXPECT_TRUE(parsed.spec.timing.ease.velocity.empty());
  EXPECT_FALSE(parsed.spec.orientation.distance);
  EXPECT_EQ(parsed.spec.orientation.center, dvec3(0));
}

INSTANTIATE_TEST_SUITE_P(
    UnusedKeys, Warning,
    testing::Values(
        WarningCase{"k1_with_sine", R"("timing": {"ease": "sine", "k1": 0.3})",
                    R"(/timing/k1: not used by ease "sine" (ignored))"},
        WarningCase{"k2_with_linear", R"("timing": {"k2": 0.3})", R"(/timing/k2: not used by ease "linear" (ignored))"},
        WarningCase{"t1_with_sine_line_sine", R"("timing": {"ease": "sine-line-sine", "t1": 0.3})",
                    R"(/timing/t1: not used by ease "sine-line-sine" (ignored))"},
        WarningCase{"velocity_with_parabolic", R"("timing": {"ease": "parabolic", "velocity": [[0, 1], [1, 1]]})",
                    R"(/timing/velocity: not used by ease "parabolic" (ignored))"},
        WarningCase{"times_with_arc_length", R"("timing": {"mode": "arc-length", "times": [0, 10]})",
                    R"(/timing/times: not used by mode "arc-length" (ignored))"},
        WarningCase{"ease_with_knot_times", R"("timing": {"mode": "knot-times", "ease": "sine", "times": [0, 10]})",
                    R"(/timing/ease: not used by mode "knot-times" (ignored))"},
        WarningCase{"distance_with_follow", R"("orientation": {"distance": 4})",
                    R"(/orientation/distance: not used by mode "follow" (ignored))"},
        WarningCase{"center_with_look_ahead", R"("orientation": {"mode": "look-ahead", "center": [1, 2, 3]})",
                    R"(/orientation/center: not used by mode "look-ahead" (ignored))"},
        WarningCase{"distance_with_center_of_interest",
                    R"("orientation": {"mode": "center-of-interest", "center": [0, 0, 0], "distance": 2})",
                    R"(/orientation/distance: not used by mode "center-of-interest" (ignored))"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Warnings, EveryIgnoredKeyIsNamedInDocumentOrder) {
  const ParsedPath parsed = parse_ok(
      doc_with(R"("timing": {"mode": "knot-times", "times": [0, 10], "k1": 0.5, "velocity": [[0, 1], [1, 1]]})"),
      "w.json");
  std::vector<std::string> messages;
  for (const flythrough::Warning& w : parsed.warnings) messages.push_back(w.message());
  EXPECT_EQ(messages,
            (std::vector<std::string>{R"(w.json: /timing/k1: not used by mode "knot-times" (ignored))",
                                      R"(w.json: /timing/velocity: not used by mode "knot-times" (ignored))"}));
}

TEST(Warnings, IgnoredValuesAreNotRangeChecked) {
  // k1 = 5 would be an error for sine-line-sine; for sine it is only ignored.
  EXPECT_EQ(parse_ok(doc_with(R"("timing": {"ease": "sine", "k1": 5})")).warnings.size(), 1u);
}

// ---- messages: WHERE conventions and one-line output ----

TEST(Messages, FormatIsFileWhereWhat) {
  const Error error = error_of(parse_path(doc_with(R"("fps": -1)"), "dir/cam.json"));
  EXPECT_EQ(error.message(), "dir/cam.json: /fps: must be > 0, got -1");
}

TEST(Messages, SyntaxErrorLineAndColumn) {
  // The stray "x" is at line 3, byte column 12; CRLF line ends count as one line break.
  EXPECT_EQ(error_of(parse_path("{\n  \"duration\": 10,\n  \"curve\": x\n}", "s.json")).where, "3:12");
  EXPECT_EQ(error_of(parse_path("{\r\n\"duration\": 10,\r\n\"fps\": ]\r\n}", "s.json")).where, "3:8");
  EXPECT_EQ(error_of(parse_path("  ", "s.json")).where, "1:3");
}

TEST(Messages, KeysArePrintedSafely) {
  const Error error = error_of(parse_path(doc_with(R"("a/b~c\n\"": 1)"), "k.json"));
  EXPECT_EQ(error.where, "/a~1b~0c\\u000a\"") << "RFC 6901 escapes, control characters as \\u";
  EXPECT_EQ(
      error.what,
      "unknown key \"a/b~c\\u000a\\\"\" (allowed: $schema, version, duration, fps, fov, curve, timing, orientation, arc_length, animation, environment)");
  EXPECT_EQ(error.message().find('\n'), std::string::npos);
}

TEST(Messages, FileNameWithNewlineStaysOneLine) {
  EXPECT_EQ(error_of(parse_path("[]", "a\nb.json")).message(),
            "a\\u000ab.json: (root): expected a JSON object at the top level, got array");
}

TEST(Messages, FirstErrorInDocumentOrderOfChecks) {
  // Unknown keys are checked before values at each level; only the first problem is reported.
  const Error error = error_of(parse_path(R"({"duration": -1, "speed": 1, "fps": 0})", "o.json"));
  EXPECT_EQ(error.where, "/speed");
}

// ---- hostile input: no crash, no hang ----

TEST(Robustness, DeepNestingIsAnErrorNotACrash) {
  // Deep enough that a recursive parser or destructor would overflow an 8 MiB stack.
  const std::size_t depth = 100000;
  const std::string nested = std::string(depth, '[') + std::string(depth, ']');
  EXPECT_EQ(error_of(parse_path(doc_with(R"("deep": )" + nested), "d.json")).where, "/deep");
  EXPECT_EQ(error_of(parse_path(nested, "d.json")).where, "(root)");
  // Refused at 64 levels, before the missing closing brackets are reached.
  EXPECT_EQ(error_of(parse_path(std::string(depth, '['), "d.json")).what, "nested deeper than 64 levels");
  // Under a key the reader copies and checks (a point), where a recursive copy used to overflow.
  const Error point =
      error_of(parse_path(R"({"duration": 10, "curve": {"points": [[0, 0, 0], )" + nested + "]}}", "d.json"));
  EXPECT_EQ(point.where, "/curve");
  EXPECT_EQ(point.what, "nested deeper than 64 levels");
}

TEST(Robustness, HugeIntegerLiteralOverflows) {
  const Error error = error_of(parse_path(R"({"duration": 1)" + std::string(400, '0') + "}", "h.json"));
  EXPECT_EQ(error.where, "1:414") << "nlohmann stops at the end of the number token";
  EXPECT_NE(error.what.find("number overflow"), std::string::npos) << error.what;
}

TEST(Robustness, ByteOrderMarkIsAccepted) { parse_ok("\xEF\xBB\xBF" + doc_with("")); }

TEST(Robustness, InvalidUtf8IsASyntaxError) {
  const Error error = error_of(parse_path(doc_with("\"\xff\": 1"), "u.json"));
  EXPECT_NE(error.what.find("UTF-8"), std::string::npos) << error.message();
}

// ---- files ----

TEST(Files, MissingFile) {
  const Error error = error_of(load_path_file(kBadDir / "no-such-file.json"));
  EXPECT_EQ(error.where, "file");
  EXPECT_NE(error.what.find("no such file"), std::string::npos) << error.message();
}

TEST(Files, DirectoryAndDevice) {
  EXPECT_NE(error_of(load_path_file(kBadDir)).what.find("is a directory"), std::string::npos);
  const Error device = error_of(load_path_file("/dev/zero"));
  EXPECT_EQ(device.where, "file");
  EXPECT_EQ(device.what, "not a regular file") << "must not read /dev/zero forever";
}

TEST(Files, TooLarge) {
  const Error error = error_of(load_path_file(kGoodDir / "minimal.json", 16));
  EXPECT_EQ(error.where, "file");
  EXPECT_NE(error.what.find("too large"), std::string::npos) << error.message();
}

TEST(Files, Unreadable) {
  if (geteuid() == 0) GTEST_SKIP() << "root can read files without read permission";
  const fs::path file = fs::temp_directory_path() / ("flythrough-unreadable-" + std::to_string(getpid()) + ".json");
  std::ofstream(file) << doc_with("");
  fs::permissions(file, fs::perms::none);
  const Error error = error_of(load_path_file(file));
  fs::remove(file);
  EXPECT_EQ(error.where, "file");
  EXPECT_NE(error.what.find("cannot open"), std::string::npos) << error.message();
}

// ---- writing ----

TEST(RoundTrip, EveryGoodExample) {
  for (const fs::path& file : json_files(kGoodDir)) {
    SCOPED_TRACE(file.string());
    const PathSpec spec = load_ok(file).spec;
    const std::string text = write_path_json(spec);
    const ParsedPath again = parse_ok(text, "written.json");
    EXPECT_TRUE(again.warnings.empty()) << again.warnings.front().message();
    expect_spec_eq(spec, again.spec);
    EXPECT_EQ(write_path_json(again.spec), text) << "writing is deterministic";
  }
}

TEST(RoundTrip, HandBuiltSpecsOfEveryKind) {
  PathSpec base;
  base.duration = 7.25;
  base.fps = 29.97;
  base.fov = 47.123456789012345;
  base.curve.type = TangentRule::Chordal;
  base.curve.closed = true;
  auto knot = [](dvec3 p, std::optional<dvec3> in, std::optional<dvec3> out) {
    KnotSpec k;
    k.p = p;
    k.in = in;
    k.out = out;
    return k;
  };
  base.curve.points = {knot({0.1, 0.2, 0.3}, {}, {}), knot({1e6, -1e-100, 3}, dvec3(1, 2, 3), dvec3(1, 2, 3)),
                       knot({-5, 1.0 / 3.0, 2}, dvec3(0, 0, 1), {}), knot({4, 4, 4}, {}, dvec3(-1, 0.5, 1e-7))};
  base.orientation.up = glm::normalize(dvec3(1, 2, 3));
  base.orientation.roll = {{0, 1.5}, {7.25, -0.1}};

  std::vector<PathSpec> specs;
  for (EaseKind kind : {EaseKind::Linear, EaseKind::Sine, EaseKind::SineLineSine, EaseKind::Parabolic,
                        EaseKind::Velocity, EaseKind::MinimumJerk}) {
    PathSpec s = base;
    s.timing.ease.kind = kind;
    if (kind == EaseKind::SineLineSine) s.timing.ease.k1 = 0.15, s.timing.ease.k2 = 0.7;
    if (kind == EaseKind::Parabolic) s.timing.ease.t1 = 0.35, s.timing.ease.t2 = 0.35;
    if (kind == EaseKind::Velocity) s.timing.ease.velocity = {{0, 0}, {0.3, 1.7}, {1, 0}};
    specs.push_back(s);
  }
  for (OrientationMode mode : {OrientationMode::Follow, OrientationMode::Frenet, OrientationMode::RotationMinimizing,
                               OrientationMode::LookAhead, OrientationMode::CenterOfInterest}) {
    PathSpec s = base;
    s.orientation.mode = mode;
    if (mode == OrientationMode::LookAhead) s.orientation.distance = 2.5;
    if (mode == OrientationMode::CenterOfInterest) s.orientation.center = dvec3(-1, 0.25, 1e10);
    specs.push_back(s);
  }
  PathSpec smooth = base;
  smooth.curve.continuity = Continuity::C2;
  smooth.timing.ease.kind = EaseKind::Velocity;
  smooth.timing.ease.velocity = {{0, 0}, {0.5, 2}, {1, 0.5}};
  smooth.timing.ease.join = VelocityJoin::C2;
  specs.push_back(smooth);
  PathSpec knots = base;
  knots.timing.mode = TimingMode::KnotTimes;
  knots.timing.times = {0, 0.1, 2, 3.3, 7.25};
  knots.fov_keys = {{0, 30}, {1.1, 31}};
  specs.push_back(knots);

  for (const PathSpec& spec : specs) {
    const std::string text = write_path_json(spec);
    SCOPED_TRACE(text);
    const ParsedPath parsed = parse_ok(text);
    EXPECT_TRUE(parsed.warnings.empty());
    PathSpec expected = spec;
    if (!spec.fov_keys.empty()) expected.fov = PathSpec{}.fov;  // unused with keys, not written
    expect_spec_eq(expected, parsed.spec);
  }
}

// Every method with non-default values comes back as written; the default writes no "arc_length"
// key at all, so files without one are written exactly as before.
TEST(RoundTrip, ArcLengthObject) {
  for (const char* text :
       {"chord-table:200:linear", "chord-table:1000:round", "adaptive-chord:1e-7", "gauss:16:4,inverse=newton",
        "gauss:4:1", "adaptive-gauss:1e-10:4,inverse=bisection", "adaptive-gauss:1e-13:8,inverse=secant"}) {
    SCOPED_TRACE(text);
    PathSpec spec = parse_ok(doc_with("")).spec;
    spec.arc_length = parse_arc_length_spec(text).value();
    const std::string written = write_path_json(spec);
    EXPECT_NE(written.find("\"arc_length\""), std::string::npos) << written;
    const PathSpec again = parse_ok(written, "written.json").spec;
    EXPECT_EQ(describe(again.arc_length), text);
    expect_spec_eq(spec, again);
  }
  PathSpec plain = parse_ok(doc_with(R"("arc_length": {"method": "adaptive-gauss"})")).spec;
  EXPECT_TRUE(is_default(plain.arc_length));
  EXPECT_EQ(write_path_json(plain).find("arc_length"), std::string::npos);
  EXPECT_EQ(write_path_json(plain), write_path_json(parse_ok(doc_with("")).spec));
}

TEST(RoundTrip, OutputIsReadable) {
  const std::string text = write_path_json(load_ok(kGoodDir / "minimal.json").spec);
  EXPECT_EQ(text,
            "{\n"
            "  \"version\": 1,\n"
            "  \"duration\": 10.0,\n"
            "  \"fps\": 30.0,\n"
            "  \"fov\": 60.0,\n"
            "  \"curve\": {\n"
            "    \"type\": \"catmull-rom\",\n"
            "    \"closed\": false,\n"
            "    \"points\": [[0.0, 1.5, 0.0], [10.0, 1.5, 0.0]]\n"
            "  },\n"
            "  \"timing\": {\"mode\": \"arc-length\", \"ease\": \"linear\"},\n"
            "  \"orientation\": {\"mode\": \"follow\", \"up\": [0.0, 1.0, 0.0]}\n"
            "}\n");
}

// ---- the contract with src/motion: what the reader accepts, CameraPath::build can use ----

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Builds the path and samples it; returns what went wrong, or "" if every sample is finite.
std::string camera_path_problem(const PathSpec& spec) {
  const Result<CameraPath> path = CameraPath::build(spec);
  if (!path) return "CameraPath::build refused it: " + path.error().what;
  for (int i = 0; i <= 8; ++i) {
    const CameraSample sample = path->at(spec.duration * i / 8);
    if (!finite(sample.position) || !finite(sample.frame.forward) || !finite(sample.frame.up) ||
        !std::isfinite(sample.fov_deg)) {
      return "non-finite sample at t = " + std::to_string(sample.t);
    }
  }
  return "";
}

TEST(Contract, GoodExamplesBuildCameraPaths) {
  for (const fs::path& file : json_files(kGoodDir)) {
    EXPECT_EQ(camera_path_problem(load_ok(file).spec), "") << file;
  }
}

// Replaces one to three numbers of a good example by extreme or borderline values (fixed seed):
// the reader must never crash, and any spec it accepts must build a camera path with finite samples.
TEST(Contract, MutatedExamplesAreRejectedOrUsable) {
  const char* replacements[] = {"0",    "-1", "1e-300", "1e100", "-1e100",   "0.5",     "1e-13", "179.9999",
                                "1e-9", "3",  "1e300",  "1e-5",  "0.999999", "-1e-300", "2",     "1e15"};
  std::mt19937 rng(20240611);
  int accepted = 0;
  int trials = 0;
  for (const fs::path& file : json_files(kGoodDir)) {
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::pair<std::size_t, std::size_t>> numbers;  // (offset, length) of each number
    for (std::size_t i = 0; i < text.size();) {
      const bool starts =
          std::isdigit(static_cast<unsigned char>(text[i])) ||
          (text[i] == '-' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])));
      if (!starts || (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.'))) {
        ++i;
        continue;
      }
      std::size_t end = i + 1;
      while (end < text.size() && std::strchr("0123456789.eE+-", text[end])) ++end;
      numbers.emplace_back(i, end - i);
      i = end;
    }
    ASSERT_FALSE(numbers.empty()) << file;
    for (int trial = 0; trial < 60; ++trial, ++trials) {
      std::vector<std::pair<std::size_t, std::size_t>> picked;
      for (int k = 0, n = 1 + static_cast<int>(rng() % 3); k < n; ++k)
        picked.push_back(numbers[rng() % numbers.size()]);
      std::sort(picked.begin(), picked.end(), std::greater<>());  // replace from the back so offsets hold
      picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
      std::string mutated = text;
      for (const auto& [offset, length] : picked)
        mutated.replace(offset, length, replacements[rng() % std::size(replacements)]);
      const Result<ParsedPath> result = parse_path(mutated, file.filename().string());
      if (const ParsedPath* parsed = result ? &*result : nullptr) {
        ++accepted;
        EXPECT_EQ(camera_path_problem(parsed->spec), "") << "accepted input:\n" << mutated;
      } else {
        EXPECT_EQ(result.error().message().find('\n'), std::string::npos);
      }
    }
  }
  // Both outcomes must be exercised, or the test proves nothing.
  EXPECT_GT(accepted, trials / 10);
  EXPECT_LT(accepted, trials * 9 / 10);
}

// ---- the documentation's examples are valid ----

TEST(Docs, JsonExamplesInPathFormatParse) {
  std::ifstream in(kSourceDir / "docs/path-format.md");
  ASSERT_TRUE(in) << "docs/path-format.md";
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string doc = buffer.str();
  const std::string open = "```json\n";
  int examples = 0;
  for (std::size_t at = doc.find(open); at != std::string::npos; at = doc.find(open, at)) {
    at += open.size();
    const std::size_t end = doc.find("```", at);
    ASSERT_NE(end, std::string::npos);
    const ParsedPath parsed =
        parse_ok(doc.substr(at, end - at), "docs/path-format.md example " + std::to_string(++examples));
    EXPECT_TRUE(parsed.warnings.empty());
  }
  EXPECT_GE(examples, 2) << "the full and the minimal example";
}

}  // namespace
}  // namespace flythrough

// The arc-length method as a user writes it: a compact text form for the command line and the named
// fields of a path file's "arc_length" object, both read into ArcLengthSettings with the same
// validation, and written back canonically. One table of keys per method serves both forms.
//
//   Result<ArcLengthSettings> parsed = parse_arc_length_spec("chord-table:200:linear");  // three.js's getPointAt
//   if (!parsed) puts(parsed.error().message().c_str());            // "samples: must be a whole number ..."
//   describe(*parsed);                                              // "chord-table:200:linear"
//
// A failure is an Error whose `where` is the key at fault ("method", "samples", "inverse", ...; ""
// for the text form's syntax) and whose file is empty: the reader that knows the file fills it in.
//
// Text form: METHOD[:V1[:V2]][,KEY=VALUE]...; positional values fill the method's keys in order,
// omitted ones keep the defaults of ArcLengthSettings:
//   chord-table:SAMPLES:LOOKUP     chord-table:200:round, chord-table:1000:linear
//   adaptive-chord:TOLERANCE       adaptive-chord:1e-6
//   gauss:ORDER:PIECES             gauss:8:4
//   adaptive-gauss:TOLERANCE:ORDER adaptive-gauss:1e-13:8 (the default)
// and for gauss and adaptive-gauss ",inverse=bisection|newton|secant|newton-bisection".
// Path file: {"method": "gauss", "order": 8, "pieces": 4, "inverse": "newton"}, the same keys.
#pragma once

#include "base/error.h"
#include "motion/arc_length.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace flythrough {

// Ranges accepted, and why (every bound is a cost or accuracy limit the methods really have).
// Chord samples: 1e6 entries are 16 MB and took 0.15 s to build (1000 knots, loaded machine);
// 10,000 already reach 8e-9 L on path (a) of docs/arc-length.md.
inline constexpr int kMaxChordSamples = 1'000'000;
// Adaptive chords are second order: each factor 100 in tolerance costs 10 times the entries, and
// 1e-8 already takes 7.0 million entries on 1000 knots (docs/arc-length.md), so 1e-9 (~22 million,
// ~350 MB, estimated at that rate) is the finest accepted; above 1, the segment's own length, a
// tolerance has no meaning.
inline constexpr double kMinChordTolerance = 1e-9, kMaxChordTolerance = 1;
// Adaptive Gauss halves until the halves agree to tolerance x segment length x width; below 1e-15
// that is under the rounding of the sum on some intervals, which then descend toward max_depth:
// measured on the 1000-knot path of docs/arc-length.md, order 8 builds in 0.04 s at 1e-15 and had
// not finished after 40 s (under a 3 GB limit) at 1e-16.
inline constexpr double kMinGaussTolerance = 1e-15, kMaxGaussTolerance = 1;
// Order 1 (the midpoint rule) is second order: adaptive at 1e-13 it took 15.7 million intervals
// (12 s) for 9 segments, so adaptive Gauss starts at order 2 (1000 knots at 1e-15: 4.3 million
// intervals, 3.8 s). Fixed Gauss takes any order quadrature.h has.
inline constexpr int kMinAdaptiveGaussOrder = 2;
// Fixed-Gauss pieces per segment: the reference (reference_arc_length.h) uses 1024 of order 16.
inline constexpr int kMaxGaussPieces = 1024;

// A value for one key: a number (samples, order, pieces, tolerance) or a name (lookup, inverse).
using ArcLengthValue = std::variant<double, std::string>;

// The keys `method` reads, in positional order of the text form ("inverse" last where it applies).
std::span<const std::string_view> arc_length_keys(ArcLengthMethod method);

// Names (as in arc_length.h's to_string): "chord-table" ..., "round" / "linear", "bisection" ...
std::optional<ArcLengthMethod> arc_length_method_named(std::string_view name);
std::optional<TableLookup> table_lookup_named(std::string_view name);
std::optional<RootFinder> root_finder_named(std::string_view name);
std::string to_string(TableLookup lookup);

// settings with `key` of settings.method set from value, checking its type and range (one key at a
// time, for a reader that needs it; arc_length_from_fields calls it for every key but "method").
Result<ArcLengthSettings> with_arc_length_field(ArcLengthSettings settings, std::string_view key,
                                                const ArcLengthValue& value);

// One field of the "arc_length" object: numbers as double, names as text.
struct ArcLengthField {
  std::string_view key;
  ArcLengthValue value;
};

// The path file's "arc_length" object, its members in any order: "method" is required, every other
// key must be one that method reads, none twice; keys not given keep ArcLengthSettings' defaults.
// The path-file reader turns the JSON members into fields and puts "/arc_length/" + error.where in
// front of a failure (error.where is "" only for text-form syntax, which fields cannot have).
Result<ArcLengthSettings> arc_length_from_fields(std::span<const ArcLengthField> fields);

// The text form, validated the same way (it is read into fields first).
Result<ArcLengthSettings> parse_arc_length_spec(std::string_view text);
// The canonical object, for the path-file writer: "method" first, then every key the method reads
// ("inverse" only when it is not newton-bisection). arc_length_from_fields reads it back.
std::vector<ArcLengthField> arc_length_fields(const ArcLengthSettings& settings);

// The canonical text: parse_arc_length_spec(describe(s)) gives back every field s's method reads.
// Numbers are shortest round-trip ("1e-6", "200").
std::string describe(const ArcLengthSettings& settings);

// True when settings behave exactly as ArcLengthSettings{} (every field the default method reads,
// including the ones the text form does not expose, such as inverse_tolerance, equals its default).
bool is_default(const ArcLengthSettings& settings);

}  // namespace flythrough

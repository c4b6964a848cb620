// What the path-file reader and writer share (internal to src/pathfile): the JSON type, JSON pointers
// for messages, fail() that ends validation (a base/read_failure.h Failure), shortest round-trip
// numbers and the enum names.
//
//   fail(child("/curve/points", 3), "must be an array of 3 numbers");  // throws Failure
//   name_of(kEaseKinds, EaseKind::Sine) == "sine"
#pragma once

#include "base/read_failure.h"
#include "motion/path_spec.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace flythrough::pathfile {

// Keeps document order, so the first unknown key reported is the first one in the file.
using Json = nlohmann::ordered_json;

// The first error ends validation; thrown only inside src/pathfile's reader and caught in parse_path.
using read_detail::Failure;

// Shortest text that reads back to the same double.
std::string number_text(double x);

// JSON pointers (RFC 6901): "" is the document, "/a/0" is key "a", element 0.
std::string child(const std::string& pointer, std::string_view key);
std::string child(const std::string& pointer, std::size_t index);

// The pointer as a message's WHERE: "(root)" for the document itself.
inline std::string where_of(const std::string& pointer) { return pointer.empty() ? "(root)" : pointer; }

// Throws Failure{where_of(pointer), what}.
[[noreturn]] void fail(const std::string& pointer, std::string what);

// ---- enum names, shared by reader, writer and messages ----

template <class E>
struct EnumName {
  std::string_view name;
  E value;
};

inline constexpr std::array<EnumName<TangentRule>, 3> kTangentRules{{
    {"catmull-rom", TangentRule::CatmullRom},
    {"centripetal", TangentRule::Centripetal},
    {"chordal", TangentRule::Chordal},
}};
inline constexpr std::array<EnumName<TimingMode>, 2> kTimingModes{{
    {"arc-length", TimingMode::ArcLength},
    {"knot-times", TimingMode::KnotTimes},
}};
inline constexpr std::array<EnumName<Continuity>, 2> kContinuities{{
    {"c1", Continuity::C1},
    {"c2", Continuity::C2},
}};
inline constexpr std::array<EnumName<VelocityJoin>, 2> kVelocityJoins{{
    {"c1", VelocityJoin::C1},
    {"c2", VelocityJoin::C2},
}};
inline constexpr std::array<EnumName<EaseKind>, 6> kEaseKinds{{
    {"linear", EaseKind::Linear},
    {"sine", EaseKind::Sine},
    {"sine-line-sine", EaseKind::SineLineSine},
    {"parabolic", EaseKind::Parabolic},
    {"velocity", EaseKind::Velocity},
    {"minimum-jerk", EaseKind::MinimumJerk},
}};
inline constexpr std::array<EnumName<OrientationMode>, 6> kOrientationModes{{
    {"follow", OrientationMode::Follow},
    {"frenet", OrientationMode::Frenet},
    {"rotation-minimizing", OrientationMode::RotationMinimizing},
    {"look-ahead", OrientationMode::LookAhead},
    {"center-of-interest", OrientationMode::CenterOfInterest},
    {"keyed", OrientationMode::Keyed},
}};

template <class E, std::size_t N>
std::string_view name_of(const std::array<EnumName<E>, N>& table, E value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return table[0].name;  // unreachable for valid enum values
}

}  // namespace flythrough::pathfile

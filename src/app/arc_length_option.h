// `--arc-length SPEC` of sample, render and view: the compact text of motion/arc_length_spec.h
// ("chord-table:200:linear", "adaptive-gauss:1e-13:8,inverse=newton") read into ArcLengthSettings,
// which then replace the path file's "arc_length" object. Motion's own error becomes the app's
// one-line Error naming the option.
//
//   auto choice = parse_arc_length_option("gauss:8:4");        // empty text: no override
//   if (!choice) { std::cerr << "flythrough: " << choice.error().message() << "\n"; return kExitBadInput; }
//   apply_arc_length(spec, *choice);
#pragma once

#include "base/error.h"
#include "motion/arc_length_settings.h"
#include "motion/path_spec.h"

#include <optional>
#include <string>

namespace flythrough {

// Error{"", "--arc-length", "samples: must be a whole number from 1 to 1000000, got 0"}.
Result<std::optional<ArcLengthSettings>> parse_arc_length_option(const std::string& text);

// Sets spec.arc_length when an override was given.
void apply_arc_length(PathSpec& spec, const std::optional<ArcLengthSettings>& arc_length);

// The option's help text, the same for the three commands.
inline constexpr const char* kArcLengthOptionHelp =
    "Arc-length method, overriding the path file's: METHOD[:V1[:V2]][,inverse=FINDER], e.g. "
    "chord-table:200:linear (three.js's getPointAt), adaptive-chord:1e-6, gauss:8:4, adaptive-gauss:1e-13:8 "
    "(the default); docs/path-format.md";

}  // namespace flythrough

// The path file's optional "arc_length" object (internal to src/pathfile): read into
// ArcLengthSettings with motion's own validation (arc_length_spec.h), failing with the member's
// JSON pointer, and written back canonically, or not at all when the settings are the default.
//
//   ArcLengthSettings s = read_arc_length(doc["arc_length"], "/arc_length");  // throws Failure
//   if (auto object = arc_length_json(s)) doc["arc_length"] = *object;        // absent when default
#pragma once

#include "motion/arc_length_settings.h"
#include "pathfile/detail/path_json.h"

#include <optional>
#include <string>

namespace flythrough::pathfile {

// {"method": ..., KEY: number or name, ...}. Throws Failure at "/arc_length/KEY" (or at `pointer`
// when the value is not an object).
ArcLengthSettings read_arc_length(const Json& value, const std::string& pointer);

// The canonical object, or nothing for the default method, so files without the key stay as written.
std::optional<Json> arc_length_json(const ArcLengthSettings& settings);

}  // namespace flythrough::pathfile

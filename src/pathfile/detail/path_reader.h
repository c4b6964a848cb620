// The second pass of reading a path file (internal to src/pathfile): a parsed document validated
// against format v1 (docs/path-format.md) into a PathSpec, with warnings for values a mode ignores.
//
//   std::vector<Warning> warnings;
//   PathSpec spec = read_path_spec(doc, "tour.json", warnings);  // throws Failure on the first problem
#pragma once

#include "base/error.h"
#include "motion/path_spec.h"
#include "pathfile/detail/path_json.h"

#include <string>
#include <vector>

namespace flythrough::pathfile {

// `file` labels the warnings. Throws Failure.
PathSpec read_path_spec(const Json& doc, const std::string& file, std::vector<Warning>& warnings);

}  // namespace flythrough::pathfile

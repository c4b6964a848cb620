// Path-file reader and writer: turns a camera path file (format v1, docs/path-format.md) into a
// validated PathSpec plus warnings, or into one error line naming the file, where in it and what is
// wrong. Parsing (parse_path) is apart from file I/O (load_path_file), so tests need no files.
//
//   flythrough::Result<flythrough::ParsedPath> result = flythrough::load_path_file("tour.json");
//   if (!result) {
//     std::cerr << "flythrough: " << result.error().message() << "\n";  // tour.json: /timing/k1: must be ...
//     return 2;
//   }
//   const flythrough::ParsedPath& parsed = *result;
//   for (const Warning& w : parsed.warnings) std::cerr << "flythrough: warning: " << w.message() << "\n";
//   auto path = flythrough::CameraPath::build(parsed.spec);
#pragma once

#include "base/error.h"
#include "motion/path_spec.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

struct ParsedPath {
  PathSpec spec;
  std::vector<Warning> warnings;  // e.g. a key the chosen mode ignores: {file, "/timing/k1", "not used by ..."}
};

// Files larger than this are refused before reading: a real path file is kilobytes.
inline constexpr std::uintmax_t kDefaultMaxPathFileBytes = std::uintmax_t{256} << 20;

// A path file's spec, or the first problem found in it as an Error whose `where` is one of:
//   "file"      the file itself (missing, not a regular file, unreadable, too large);
//   "L:C"       a JSON syntax error at 1-based line L, 1-based byte column C;
//   "(root)"    the document as a whole (e.g. not an object);
//   "/a/b/0"    a JSON pointer (RFC 6901) to the offending value, or to a required key that is missing.
// `what` says what is wrong and what is allowed. All three fields are single-line; message() gives
// "FILE: WHERE: WHAT".
//
// Parses and validates format-v1 JSON text. `file_name` only labels messages. Never throws on bad
// input. Values a mode ignores (e.g. "k1" with ease "sine") produce a warning and keep the default.
// With fov keys, spec.fov keeps its default (60) and is unused.
Result<ParsedPath> parse_path(std::string_view json_text, const std::string& file_name);

// Reads `file` (a regular file of at most `max_bytes`) and parses it; messages name it as given.
Result<ParsedPath> load_path_file(const std::filesystem::path& file,
                                  std::uintmax_t max_bytes = kDefaultMaxPathFileBytes);

// Serializes a valid spec (one parse_path accepts, e.g. its own output) as format-v1 JSON that
// parse_path reads back to an equal spec: doubles are written in shortest round-trip form, optional
// keys only where they differ from "unset" (tangents, distance, roll, fov keys). Non-finite values
// are written as null, which parse_path rejects.
std::string write_path_json(const PathSpec& spec);

}  // namespace flythrough

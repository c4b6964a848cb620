// The first pass of reading a path file (internal to src/pathfile): JSON text into a document, like
// nlohmann's own parser, but rejecting duplicate keys (which nlohmann silently overwrites) and
// reporting the first syntax error as "L:C" with nlohmann's reason.
//
//   Json doc;
//   if (std::optional<Failure> failure = parse_document(text, doc)) return fail(file, failure->where, failure->what);
#pragma once

#include "pathfile/detail/path_json.h"

#include <optional>
#include <string_view>

namespace flythrough::pathfile {

// Fills `doc`; the failure, if the text is not one valid JSON document without duplicate keys.
std::optional<Failure> parse_document(std::string_view text, Json& doc);

}  // namespace flythrough::pathfile

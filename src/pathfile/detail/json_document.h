// The first pass of reading a path file (internal to src/pathfile): JSON text into a document, like
// nlohmann's own parser, but rejecting duplicate keys (which nlohmann silently overwrites) and
// reporting the first syntax error as "L:C" with nlohmann's reason (a trailing comma at the comma itself).
//
//   Result<Json> doc = parse_document(text, "tour.json");
//   if (!doc) return fail(doc.error());   // "tour.json: 3:7: duplicate key \"fps\""
#pragma once

#include "base/error.h"
#include "pathfile/detail/path_json.h"

#include <string>
#include <string_view>

namespace flythrough::pathfile {

// The document, or why the text is not one valid JSON document without duplicate keys; `file_name`
// only labels the Error.
Result<Json> parse_document(std::string_view text, const std::string& file_name);

}  // namespace flythrough::pathfile

// The limits every reader of an untrusted glTF's JSON applies (src/scene's loader and src/interop's
// glTF reader, for `render` and `export --with-scene` alike), so one file is refused or accepted by
// both: a nesting depth (parsers and the DOM's copies recurse once per level) and a memory charge per
// JSON value (millions of tiny `extras` values are a lot of DOM).
//
//   if (depth > kGltfMaxJsonDepth) return fail(file, "JSON", json_too_deep(kGltfMaxJsonDepth));
//   const std::size_t dom = values * kJsonDomBytesPerValue;  // charged against the load's budget
#pragma once

#include <cstddef>
#include <string>

namespace flythrough {

// A glTF needs a depth of about 8 (extensions inside materials inside arrays); 256 leaves room for
// any real extras while bounding the recursion of nlohmann's and tinygltf's converters.
inline constexpr int kGltfMaxJsonDepth = 256;

// An nlohmann DOM holds about 128 bytes per JSON value (a 16-byte node plus its share of object-member
// map nodes and key strings), counted so that a file of millions of tiny values cannot exhaust memory.
inline constexpr std::size_t kJsonDomBytesPerValue = 128;

// The message for a document nested deeper than `max_depth` levels.
inline std::string json_too_deep(int max_depth) {
  return "JSON nesting is deeper than " + std::to_string(max_depth) + " levels";
}

}  // namespace flythrough

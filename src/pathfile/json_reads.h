// Checked reads of an nlohmann JSON document for the readers of untrusted JSON (the path-file reader
// and src/interop's importers): each checks the value's type, and range where it has one, and throws
// read_detail::Failure naming the value's JSON pointer and what was expected, so that no reader lets
// the library's own text ("[json.exception.type_error.302] ...") or a wrapped count through.
//
//   using namespace flythrough::json_reads;
//   const double fps = number_at(at_key(doc, "fps", ""), "/fps");             // "/fps: expected a number, got string"
//   const Json* count = find(accessor, "count");                               // nullptr when absent
//   const std::uint64_t n = count_at(*count, "/accessors/3/count", kMaxCount); // a non-negative integer <= max
#pragma once

#include "base/read_failure.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace flythrough::json_reads {

// Keeps document order (the path file's and the glTF editor's JSON type alike).
using Json = nlohmann::ordered_json;

// "got string", "got array", ...: the second half of every type message.
std::string got(const Json& value);

// The member `key` of `object`, or nullptr when `object` is not an object or has no such key.
const Json* find(const Json& object, std::string_view key);

// The member `key` of the object at `pointer`; fails "missing required key" at pointer/key.
const Json& at_key(const Json& object, std::string_view key, const std::string& pointer);

void check_object(const Json& value, const std::string& pointer);
void check_array(const Json& value, const std::string& pointer, std::string_view of_what);

double number_at(const Json& value, const std::string& pointer);  // finite
bool boolean_at(const Json& value, const std::string& pointer);
const std::string& string_at(const Json& value, const std::string& pointer);

// The value when it is a JSON integer >= 0 (signed or unsigned in the DOM), else nullopt; no failure.
std::optional<std::uint64_t> as_count(const Json& value);

// A non-negative integer (an integral float such as 3.0 too) at most `max`.
std::uint64_t count_at(const Json& value, const std::string& pointer, std::uint64_t max);

// The JSON pointer of a member or element (RFC 6901 escapes, one line).
std::string child(const std::string& pointer, std::string_view key);
std::string child(const std::string& pointer, std::size_t index);

}  // namespace flythrough::json_reads

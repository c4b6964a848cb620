#include "pathfile/json_reads.h"

#include "base/error.h"

#include <cmath>

namespace flythrough::json_reads {
namespace {

[[noreturn]] void fail(const std::string& pointer, std::string what) {
  read_detail::fail_at(pointer.empty() ? "(root)" : pointer, std::move(what));
}

}  // namespace

std::string got(const Json& value) { return std::string("got ") + value.type_name(); }

const Json* find(const Json& object, std::string_view key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const Json& at_key(const Json& object, std::string_view key, const std::string& pointer) {
  const Json* value = find(object, key);
  if (value == nullptr) fail(child(pointer, key), "missing required key");
  return *value;
}

void check_object(const Json& value, const std::string& pointer) {
  if (!value.is_object()) fail(pointer, "expected an object, " + got(value));
}

void check_array(const Json& value, const std::string& pointer, std::string_view of_what) {
  if (!value.is_array()) fail(pointer, "expected an array of " + std::string(of_what) + ", " + got(value));
}

double number_at(const Json& value, const std::string& pointer) {
  if (!value.is_number()) fail(pointer, "expected a number, " + got(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(pointer, "must be a finite number");
  return x;
}

bool boolean_at(const Json& value, const std::string& pointer) {
  if (!value.is_boolean()) fail(pointer, "expected true or false, " + got(value));
  return value.get<bool>();
}

const std::string& string_at(const Json& value, const std::string& pointer) {
  if (!value.is_string()) fail(pointer, "expected a string, " + got(value));
  return value.get_ref<const std::string&>();
}

std::optional<std::uint64_t> as_count(const Json& value) {
  // Parsed text holds a non-negative integer as unsigned; a document built in memory may hold it signed.
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) return std::uint64_t(value.get<std::int64_t>());
  return std::nullopt;
}

std::uint64_t count_at(const Json& value, const std::string& pointer, std::uint64_t max) {
  const std::string expected = "expected an integer from 0 to " + std::to_string(max);
  if (const std::optional<std::uint64_t> n = as_count(value)) {
    if (*n > max) fail(pointer, expected + ", got " + std::to_string(*n));
    return *n;
  }
  if (value.is_number_integer()) fail(pointer, expected + ", got " + std::to_string(value.get<std::int64_t>()));
  if (!value.is_number_float()) fail(pointer, expected + ", " + got(value));
  const double x = value.get<double>();
  // Compared in double before converting: a cast of 1e300 (or NaN) to an integer is undefined.
  if (!(x >= 0 && x <= double(max) && x < 0x1p64 && std::floor(x) == x))
    fail(pointer, expected + ", got " + value.dump());
  return static_cast<std::uint64_t>(x);
}

std::string child(const std::string& pointer, std::string_view key) {
  std::string token;
  for (char c : key) {
    if (c == '~') {
      token += "~0";
    } else if (c == '/') {
      token += "~1";
    } else {
      token += c;
    }
  }
  return pointer + "/" + one_line(token);
}

std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

}  // namespace flythrough::json_reads

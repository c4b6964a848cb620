#include "pathfile/detail/path_json.h"

#include "base/error.h"
#include "pathfile/json_reads.h"

#include <charconv>
#include <utility>

namespace flythrough::pathfile {

std::string number_text(double x) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, result.ptr);
}

std::string child(const std::string& pointer, std::string_view key) { return json_reads::child(pointer, key); }

std::string child(const std::string& pointer, std::size_t index) { return json_reads::child(pointer, index); }

[[noreturn]] void fail(const std::string& pointer, std::string what) {
  read_detail::fail_at(where_of(pointer), std::move(what));
}

}  // namespace flythrough::pathfile

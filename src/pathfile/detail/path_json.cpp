#include "pathfile/detail/path_json.h"

#include "base/error.h"

#include <charconv>
#include <utility>

namespace flythrough::pathfile {

std::string number_text(double x) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, result.ptr);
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

[[noreturn]] void fail(const std::string& pointer, std::string what) {
  read_detail::fail_at(where_of(pointer), std::move(what));
}

}  // namespace flythrough::pathfile

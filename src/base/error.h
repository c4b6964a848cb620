// The one error shape of flythrough: every fallible call returns a Result<T>,
// either a value or an Error {file, where, what} that prints as one line "FILE: WHERE: WHAT" (the CLI
// puts "flythrough: " in front and picks the exit code). Exceptions appear only where a library
// forces them (nlohmann-json, CLI11, std::bad_alloc) and are caught at the edge of the file that
// calls it (base/read_failure.h is the readers' one internal exception). src/motion uses this header
// too, so that a path it cannot build is the same Error as a file that does not parse.
//
//   flythrough::Result<Image> decode(const std::string& path) {
//     if (!exists) return flythrough::fail(path, "", "cannot open: No such file or directory");
//     return image;
//   }
//   auto image = decode("a.png");
//   if (!image) { std::fprintf(stderr, "flythrough: %s\n", image.error().message().c_str()); }
#pragma once

#include <tl/expected.hpp>

#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

namespace flythrough {

// Text from a file or the command line made safe for a one-line message: control bytes become
// \u00XX (JSON's escape, so a file name with a newline still prints on one line).
inline std::string one_line(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

// `text` in double quotes for a message, with quotes and backslashes escaped and one_line applied.
// A function object, not a function, so that argument-dependent lookup cannot pick std::quoted
// for a std::string argument.
struct Quoted {
  std::string operator()(std::string_view text) const {
    std::string inner;
    inner.reserve(text.size() + 2);
    for (const char c : text) {
      if (c == '"' || c == '\\') inner += '\\';
      inner += c;
    }
    std::string out(1, '"');  // built by appends: GCC 12 warns falsely (-Wrestrict) on "\"" + string
    out += one_line(inner);
    out += '"';
    return out;
  }
};
inline constexpr Quoted quoted{};

struct Error {
  std::string file;   // the file at fault, as the user named it; "" when no file is involved
  std::string where;  // the place inside it: a JSON pointer, "line:column", "frame 12"; "" if none
  std::string what;   // what is wrong, one line

  // "FILE: WHERE: WHAT", leaving out empty parts; the file name goes through one_line.
  std::string message() const {
    std::string out;
    const auto append = [&out](const std::string& part) {
      if (part.empty()) return;
      if (!out.empty()) out += ": ";
      out += part;
    };
    append(one_line(file));
    append(where);
    append(what);
    return out;
  }
};

template <class T>
using Result = tl::expected<T, Error>;
using Status = tl::expected<void, Error>;  // success carries nothing

// The failure branch of a Result: `return fail(file, where, what);`.
inline tl::unexpected<Error> fail(std::string file, std::string where, std::string what) {
  return tl::unexpected<Error>(Error{std::move(file), std::move(where), std::move(what)});
}
inline tl::unexpected<Error> fail(Error error) { return tl::unexpected<Error>(std::move(error)); }

// A problem a call recovered from (a fallback texture, an ignored key): the same three parts as an
// Error, printed after "warning: ". Calls that warn append to a std::vector<Warning>.
using Warning = Error;

}  // namespace flythrough

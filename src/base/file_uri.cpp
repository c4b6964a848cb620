#include "base/file_uri.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace flythrough {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The URI's scheme ("http" in "http://x"), or empty when it has none. A scheme is ALPHA *(ALPHA /
// DIGIT / "+" / "-" / ".") followed by ':' (RFC 3986 3.1).
std::string_view scheme_of(std::string_view uri) {
  if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) return {};
  for (std::size_t i = 1; i < uri.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(uri[i]);
    if (c == ':') return uri.substr(0, i);
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return {};
  }
  return {};
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string quoted_uri(std::string_view uri) {
  constexpr std::size_t kShown = 120;  // keep error lines readable for long URIs
  std::string s(uri.substr(0, kShown));
  if (uri.size() > kShown) s += "...";
  return "'" + s + "'";
}

}  // namespace

std::optional<std::string> percent_decode(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size()) return std::nullopt;
    const int hi = hex_value(text[i + 1]);
    const int lo = hex_value(text[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

bool is_data_uri(std::string_view uri) { return lower(scheme_of(uri)) == "data"; }

namespace {

// For a URI with a scheme: only file: with `allow_outside`, naming an absolute local path; `rest`
// becomes that path.
Status strip_file_scheme(std::string_view uri, const std::string& scheme, bool allow_outside, std::string_view& rest) {
  if (scheme != "file") {
    return fail("", "",
                "URI " + quoted_uri(uri) + " has scheme '" + scheme +
                    ":'; only relative file paths and data: URIs are allowed");
  }
  if (!allow_outside) {
    return fail("", "", "file: URI " + quoted_uri(uri) + " is not allowed (files must be inside the scene folder)");
  }
  rest.remove_prefix(5);  // "file:"
  if (rest.substr(0, 11) == "//localhost") rest.remove_prefix(11);
  else if (rest.substr(0, 2) == "//") rest.remove_prefix(2);
  if (rest.empty() || rest[0] != '/') {
    return fail("", "", "file: URI " + quoted_uri(uri) + " does not name an absolute local path");
  }
  return {};
}

// The relative `path` joined to base_dir, its '..' components resolved lexically; a '..' that would
// climb above base_dir is an escape (refused unless `allow_outside`).
Result<std::filesystem::path> join_relative(std::string_view uri, const std::string& path,
                                            const std::filesystem::path& base_dir, bool allow_outside) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    const std::string part = path.substr(start, end - start);
    if (part == "..") {
      if (parts.empty()) {
        if (!allow_outside) {
          return fail("", "", "URI " + quoted_uri(uri) + " escapes the scene folder");
        }
        parts.push_back(part);
      } else if (parts.back() == "..") {
        parts.push_back(part);
      } else {
        parts.pop_back();
      }
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    start = end + 1;
  }
  if (parts.empty()) {
    return fail("", "", "URI " + quoted_uri(uri) + " names the scene folder itself, not a file");
  }
  std::filesystem::path p = base_dir;
  for (const std::string& part : parts) p /= part;
  return p.lexically_normal();
}

}  // namespace

Result<std::filesystem::path> resolve_file_uri(std::string_view uri, const std::filesystem::path& base_dir,
                                               bool allow_outside) {
  if (uri.empty()) {
    return fail("", "", "empty URI");
  }
  std::string_view rest = uri;
  const std::string scheme = lower(scheme_of(uri));
  const bool absolute_file_uri = !scheme.empty();
  if (absolute_file_uri) {
    if (Status stripped = strip_file_scheme(uri, scheme, allow_outside, rest); !stripped) return fail(stripped.error());
  }
  std::optional<std::string> decoded = percent_decode(rest);
  if (!decoded) {
    return fail("", "", "URI " + quoted_uri(uri) + " has a malformed percent-escape");
  }
  std::string path = std::move(*decoded);
  if (path.find('\0') != std::string::npos) {
    return fail("", "", "URI " + quoted_uri(uri) + " contains a NUL byte");
  }
  for (char& c : path) {
    if (c == '\\') c = '/';
  }
  if (absolute_file_uri) {
    return std::filesystem::path(path).lexically_normal();
  }
  if (path.empty()) {
    return fail("", "", "URI " + quoted_uri(uri) + " decodes to an empty path");
  }
  const bool absolute = path[0] == '/' || (path.size() >= 2 && path[1] == ':');
  if (absolute && !allow_outside) {
    return fail("", "", "absolute path " + quoted_uri(uri) + " is not allowed (files must be inside the scene folder)");
  }
  if (path[0] == '~' && !allow_outside) {
    return fail("", "",
                "home-relative path " + quoted_uri(uri) + " is not allowed (files must be inside the scene folder)");
  }
  if (absolute) {
    return std::filesystem::path(path).lexically_normal();
  }
  if (base_dir.empty()) {
    return fail("", "", "external file " + quoted_uri(uri) + " cannot be resolved: no base folder was given");
  }
  return join_relative(uri, path, base_dir, allow_outside);
}

}  // namespace flythrough

namespace flythrough {

std::string file_kind(std::filesystem::file_type type) {
  using std::filesystem::file_type;
  switch (type) {
    case file_type::directory: return "a directory";
    case file_type::fifo: return "a FIFO";
    case file_type::character: return "a character device";
    case file_type::block: return "a block device";
    case file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

Status check_inside_folder(const std::filesystem::path& file, const std::filesystem::path& folder) {
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::weakly_canonical(file, ec);
  if (ec) return {};  // cannot be resolved: reading it reports why
  const std::filesystem::path root = std::filesystem::canonical(folder.empty() ? "." : folder, ec);
  if (ec) return {};
  const auto [root_end, unused] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
  if (root_end == root.end()) return {};
  std::string what(1, '\'');  // built by appends: GCC 12 warns falsely (-Wrestrict) on "x" + string
  what.append(file.string()).append("' resolves (through a symbolic link) to '").append(real.string());
  return fail("", "", what.append("', outside the scene folder; --allow-outside-links follows such links"));
}

Status check_regular_file(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  std::string named(1, '\'');  // built by appends: GCC 12 warns falsely (-Wrestrict) on "x" + string
  named.append(one_line(file.string())).append(1, '\'');
  if (ec || !std::filesystem::exists(status))
    return fail("", "",
                std::string("cannot open ").append(named).append(": ").append(ec ? ec.message() : "no such file"));
  if (!std::filesystem::is_regular_file(status))
    return fail("", "", named.append(" is ").append(file_kind(status.type())));
  return {};
}

}  // namespace flythrough

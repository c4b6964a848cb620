#include "scene/load_context.h"

#include <algorithm>
#include <cstdio>

namespace flythrough::detail {
namespace {

// Messages quote names and decoder reasons taken from the file (stb_image's reason copies raw PNG
// chunk bytes); control bytes are escaped as \xNN so that every message stays on one line.
std::string one_line(std::string text) {
  const auto control = [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7f;
  };
  if (std::none_of(text.begin(), text.end(), control)) return text;
  std::string out;
  out.reserve(text.size() + 8);
  for (const char c : text) {
    if (control(c)) {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

LoadContext::LoadContext(const SceneLoadOptions& opts, std::string file_name)
    : options(opts), file(std::move(file_name)) {
  const SceneLoadOptions defaults;
  if (options.max_bytes == 0) options.max_bytes = defaults.max_bytes;
  if (options.max_data_uri_bytes == 0) options.max_data_uri_bytes = defaults.max_data_uri_bytes;
  if (options.max_json_depth <= 0) options.max_json_depth = defaults.max_json_depth;
}

bool LoadContext::fail(std::string where, std::string what) {
  if (!error) error = SceneLoadError{file, one_line(std::move(where)), one_line(std::move(what))};
  return false;
}

void LoadContext::warn(std::string where, std::string what) {
  warnings.push_back(SceneWarning{one_line(std::move(where)), one_line(std::move(what))});
}

bool LoadContext::charge(std::size_t bytes, const std::string& where, const std::string& purpose) {
  if (bytes > options.max_bytes || bytes_charged > options.max_bytes - bytes) {
    return fail(where, purpose + " needs " + std::to_string(bytes) + " bytes, which exceeds the " +
                           std::to_string(options.max_bytes) + "-byte load limit (" +
                           std::to_string(bytes_charged) + " already used)");
  }
  bytes_charged += bytes;
  return true;
}

std::string indexed(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

}  // namespace flythrough::detail

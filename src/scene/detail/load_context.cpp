#include "scene/detail/load_context.h"

#include "base/error.h"

namespace flythrough::detail {

LoadContext::LoadContext(const SceneLoadOptions& opts, std::string file_name)
    : options(opts), file(std::move(file_name)) {
  const SceneLoadOptions defaults;
  if (options.max_bytes == 0) options.max_bytes = defaults.max_bytes;
  if (options.max_data_uri_bytes == 0) options.max_data_uri_bytes = defaults.max_data_uri_bytes;
  if (options.max_json_depth <= 0) options.max_json_depth = defaults.max_json_depth;
}

// Messages quote names and decoder reasons taken from the file (stb_image's reason copies raw PNG
// chunk bytes): one_line escapes control bytes so that every message stays on one line.
tl::unexpected<Error> LoadContext::fail(std::string where, std::string what) const {
  return flythrough::fail(file, one_line(std::move(where)), one_line(std::move(what)));
}

void LoadContext::warn(std::string where, std::string what) {
  warnings.push_back(Warning{file, one_line(std::move(where)), one_line(std::move(what))});
}

Status LoadContext::charge(std::size_t bytes, const std::string& where, const std::string& purpose) {
  if (bytes > options.max_bytes || bytes_charged > options.max_bytes - bytes) {
    return fail(where, purpose + " needs " + std::to_string(bytes) + " bytes, which exceeds the " +
                           std::to_string(options.max_bytes) + "-byte load limit (" + std::to_string(bytes_charged) +
                           " already used)");
  }
  bytes_charged += bytes;
  return {};
}

std::string indexed(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

}  // namespace flythrough::detail

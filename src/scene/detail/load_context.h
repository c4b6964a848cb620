// LoadContext: what one load threads through its stages (internal to src/scene): the options with
// defaults filled in, the memory budget, the warnings so far, and the first error.
//
//   LoadContext ctx(options, "scene.gltf");
//   if (!ctx.charge(n * 12, "accessors[3]", "decoded positions")) return false;  // ctx.error set
#pragma once

#include "scene/load_scene.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough::detail {

struct LoadContext {
  LoadContext(const SceneLoadOptions& opts, std::string file_name);

  SceneLoadOptions options;  // zero fields replaced by their defaults
  std::string file;
  std::vector<SceneWarning> warnings;
  std::optional<Error> error;  // the first one
  std::size_t bytes_charged = 0;

  // Records the first error and returns false, so callers can `return ctx.fail(...)`.
  bool fail(std::string where, std::string what);
  void warn(std::string where, std::string what);
  // Counts `bytes` against options.max_bytes before they are allocated; false (and an error naming
  // `where` and `purpose`) when the total would exceed it.
  bool charge(std::size_t bytes, const std::string& where, const std::string& purpose);
};

// "name[i]", the way errors name glTF objects.
std::string indexed(const char* name, std::size_t i);

}  // namespace flythrough::detail

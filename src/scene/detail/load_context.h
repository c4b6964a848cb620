// LoadContext: what one load threads through its stages (internal to src/scene): the options with
// defaults filled in, the memory budget and the warnings so far. Errors are not stored: every stage
// returns a Status or Result, and the first failure returns at once.
//
//   LoadContext ctx(options, "scene.gltf");
//   if (Status s = ctx.charge(n * 12, "accessors[3]", "decoded positions"); !s) return s;
//   if (bad) return ctx.fail("accessors[3]", "count is 0");  // an Error naming ctx.file
#pragma once

#include "base/error.h"
#include "scene/load_scene.h"

#include <string>
#include <vector>

namespace flythrough::detail {

struct LoadContext {
  LoadContext(const SceneLoadOptions& opts, std::string file_name);

  SceneLoadOptions options;  // zero fields replaced by their defaults
  std::string file;
  std::vector<Warning> warnings;
  std::size_t bytes_charged = 0;

  // The failure of a load of `file`, so callers can `return ctx.fail(...)` from any Status or Result.
  tl::unexpected<Error> fail(std::string where, std::string what) const;
  void warn(std::string where, std::string what);
  // Counts `bytes` against options.max_bytes before they are allocated; an error naming `where` and
  // `purpose` when the total would exceed it.
  Status charge(std::size_t bytes, const std::string& where, const std::string& purpose);
};

// "name[i]", the way errors name glTF objects.
std::string indexed(const char* name, std::size_t i);

}  // namespace flythrough::detail

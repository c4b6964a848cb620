// The checks that run on the scanned JSON before tinygltf allocates or reads anything (internal to
// src/scene): buffers, buffer views and images as declared, against the load limits and the URI
// policy; external files the policy allows are read here and served to tinygltf from memory.
//
//   ServedFiles served;
//   std::vector<bool> image_warned;
//   if (Status s = prepare(ctx, scan, binary, glb.bin.size(), base_dir, served, image_warned); !s) return s;
#pragma once

#include "scene/detail/json_scan.h"
#include "scene/detail/load_context.h"
#include "scene/detail/tinygltf_shims.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace flythrough::detail {

// Reads `path` whole, or only its first `limit` bytes when given; size-checked and charged to the
// budget before allocating. The error names `where` on failure.
Result<std::vector<unsigned char>> read_file(LoadContext& ctx, const std::filesystem::path& path,
                                             const std::string& where, const std::string& purpose,
                                             std::optional<std::size_t> limit);

// `binary`: the file is a GLB whose BIN chunk has `bin_size` bytes. `image_warned[i]` is set for
// images already reported (or skipped), so that they get the fallback without a second warning.
Status prepare(LoadContext& ctx, const JsonScan& scan, bool binary, std::size_t bin_size,
               const std::filesystem::path& base_dir, ServedFiles& served, std::vector<bool>& image_warned);

}  // namespace flythrough::detail

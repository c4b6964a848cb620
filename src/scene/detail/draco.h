// Decoding a KHR_draco_mesh_compression primitive with Debian's libdraco (internal to src/scene).
// The glTF accessors named by the primitive's attributes still give each attribute's element type
// and normalization; the compressed buffer view gives the data.
//
//   Result<DracoGeometry> g = decode_draco(ctx, model, prim, ext, where);
//   if (!g) return fail(g.error());
//   // g->vertex_count, g->indices (triangle list), g->attributes["POSITION"].values ...
#pragma once

#include "scene/detail/load_context.h"
#include "scene/detail/tinygltf_config.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace flythrough::detail {

struct DracoAttribute {
  int components = 0;
  std::vector<float> values;  // vertex_count * components
};

struct DracoGeometry {
  std::size_t vertex_count = 0;
  std::vector<std::uint32_t> indices;                // triangle list
  std::map<std::string, DracoAttribute> attributes;  // glTF semantic -> decoded floats
};

// `ext` is the primitive's KHR_draco_mesh_compression object. Decodes the attributes among
// POSITION, NORMAL, TANGENT, TEXCOORD_0, TEXCOORD_1 and COLOR_0 that the extension lists.
Result<DracoGeometry> decode_draco(LoadContext& ctx, const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                   const tinygltf::Value& ext, const std::string& where);

}  // namespace flythrough::detail

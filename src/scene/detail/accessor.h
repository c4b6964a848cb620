// Reading glTF accessors out of untrusted buffers (internal to src/scene). check_accessor validates
// everything a decode will touch (index, component type and element type for the attribute, count,
// stride, offsets against the buffer view and buffer, sparse indices and values); the decode_*
// functions then run without further checks.
//
//   Result<AccessorInfo> info = check_accessor(ctx, model, prim.indices, AccessorUse::Indices, where);
//   if (!info) return fail(info.error());
//   std::vector<std::uint32_t> idx(info->count);
//   decode_indices(model, *info, idx.data());
#pragma once

#include "scene/detail/load_context.h"
#include "scene/detail/tinygltf_config.h"

#include <cstdint>
#include <span>
#include <string>

namespace flythrough::detail {

// What an accessor is read as; decides the element and component types allowed (glTF 2.0 plus
// KHR_mesh_quantization).
enum class AccessorUse {
  Position,
  Normal,
  Tangent,
  Texcoord,
  Color,
  Indices,
  Joints,
  Weights,
  MorphDelta,
  InverseBind,
  InstanceTranslation,
  InstanceRotation,
  InstanceScale,
  // Animation samplers: key times; translation/scale values; rotation values; morph weights.
  AnimationInput,
  AnimationVec3,
  AnimationRotation,
  AnimationWeights,
};

struct AccessorInfo {
  int index = -1;
  const tinygltf::Accessor* accessor = nullptr;
  int components = 0;  // per element: 1 (SCALAR) .. 4 (VEC4)
  std::size_t component_size = 0;
  std::size_t count = 0;
  const std::uint8_t* data = nullptr;  // first element; null when the accessor has no buffer view
  std::size_t stride = 0;
};

// Validates accessor `index` for `use`; `user` names what refers to it (for the error message).
Result<AccessorInfo> check_accessor(const LoadContext& ctx, const tinygltf::Model& model, int index, AccessorUse use,
                                    const std::string& user);

// The bytes of buffer view `view`, bounds-checked against its buffer.
Result<std::span<const std::uint8_t>> view_bytes(const LoadContext& ctx, const tinygltf::Model& model, int view,
                                                 const std::string& user);

// Writes info.count elements of info.components floats each, `dst_components` apart (>=
// components; the extra slots are left as they are), normalizing integers when the accessor says so
// and applying sparse substitution.
void decode_floats(const tinygltf::Model& model, const AccessorInfo& info, float* dst, int dst_components);

// Writes info.count indices (SCALAR unsigned byte/short/int accessors) as uint32.
void decode_indices(const tinygltf::Model& model, const AccessorInfo& info, std::uint32_t* dst);

// glTF's normalized-integer decoding: signed c / (2^(b-1) - 1) clamped at -1, unsigned c / (2^b - 1).
float normalized_to_float(int component_type, std::int64_t value);

}  // namespace flythrough::detail

#include "scene/detail/accessor.h"

#include <algorithm>
#include <cstring>

namespace flythrough::detail {
namespace {

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// offset + length <= total, without overflow.
bool fits(std::size_t offset, std::size_t length, std::size_t total) {
  return offset <= total && length <= total - offset;
}

std::size_t component_size(int type) {
  switch (type) {
    case kByte:
    case kUByte: return 1;
    case kShort:
    case kUShort: return 2;
    case kUInt:
    case kFloat: return 4;
    default: return 0;  // INT (5124) and DOUBLE (5130) are not glTF 2.0 component types
  }
}

const char* component_name(int type) {
  switch (type) {
    case kByte: return "BYTE";
    case kUByte: return "UNSIGNED_BYTE";
    case kShort: return "SHORT";
    case kUShort: return "UNSIGNED_SHORT";
    case kUInt: return "UNSIGNED_INT";
    case kFloat: return "FLOAT";
    default: return "invalid";
  }
}

int element_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices: never an attribute we read
  }
}

const char* element_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "invalid";
  }
}

const char* use_name(AccessorUse use) {
  switch (use) {
    case AccessorUse::Position: return "POSITION";
    case AccessorUse::Normal: return "NORMAL";
    case AccessorUse::Tangent: return "TANGENT";
    case AccessorUse::Texcoord: return "TEXCOORD";
    case AccessorUse::Color: return "COLOR";
    case AccessorUse::Indices: return "indices";
    case AccessorUse::Joints: return "JOINTS";
    case AccessorUse::Weights: return "WEIGHTS";
    case AccessorUse::MorphDelta: return "morph target";
    case AccessorUse::InverseBind: return "inverseBindMatrices";
    case AccessorUse::InstanceTranslation: return "TRANSLATION";
    case AccessorUse::InstanceRotation: return "ROTATION";
    case AccessorUse::InstanceScale: return "SCALE";
    case AccessorUse::AnimationInput: return "an animation sampler's input";
    case AccessorUse::AnimationVec3: return "a translation or scale output";
    case AccessorUse::AnimationRotation: return "a rotation output";
    case AccessorUse::AnimationWeights: return "a weights output";
  }
  return "?";
}

// Skins, morph targets and EXT_mesh_gpu_instancing (the uses check_format leaves to it).
template <typename BadType, typename BadComponent>
std::string check_deform_format(AccessorUse use, int elements, int ctype, bool normalized, BadType bad_type,
                                BadComponent bad_component) {
  const bool is_int = ctype != kFloat;
  switch (use) {
    case AccessorUse::Joints:
      if (elements != 4) return bad_type("VEC4");
      if (normalized || (ctype != kUByte && ctype != kUShort))
        return bad_component("UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized");
      return {};
    case AccessorUse::Weights:
      if (elements != 4) return bad_type("VEC4");
      if (is_int && !((ctype == kUByte || ctype == kUShort) && normalized))
        return bad_component("FLOAT, normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
      return {};
    case AccessorUse::MorphDelta:
    case AccessorUse::InstanceTranslation:
    case AccessorUse::InstanceScale:
      if (elements != 3) return bad_type("VEC3");
      if (ctype == kUInt) return bad_component("FLOAT, or [UNSIGNED_]BYTE/SHORT");
      return {};
    case AccessorUse::InstanceRotation:
      if (elements != 4) return bad_type("VEC4");
      if (is_int && !((ctype == kByte || ctype == kShort) && normalized))
        return bad_component("FLOAT, normalized BYTE or SHORT");
      return {};
    case AccessorUse::InverseBind:
      if (elements != 16) return bad_type("MAT4");
      if (is_int) return bad_component("FLOAT");
      return {};
    default: return {};
  }
}

// The element/component combinations glTF 2.0 and KHR_mesh_quantization allow. Returns an empty
// string when allowed, else why not.
std::string check_format(AccessorUse use, int elements, int ctype, bool normalized) {
  auto bad_type = [&](const char* expected) { return std::string(use_name(use)) + " must be " + expected; };
  auto bad_component = [&](const char* expected) {
    return std::string(use_name(use)) + " cannot have " + (normalized ? "normalized " : "") + component_name(ctype) +
           " components (allowed: " + expected + ")";
  };
  const bool is_int = ctype != kFloat;
  switch (use) {
    case AccessorUse::Position:
      if (elements != 3) return bad_type("VEC3");
      if (ctype == kUInt) return bad_component("FLOAT, or [UNSIGNED_]BYTE/SHORT");
      return {};
    case AccessorUse::Normal:
      if (elements != 3) return bad_type("VEC3");
      if (is_int && !((ctype == kByte || ctype == kShort) && normalized))
        return bad_component("FLOAT, normalized BYTE or SHORT");
      return {};
    case AccessorUse::Tangent:
      if (elements != 4) return bad_type("VEC4");
      if (is_int && !((ctype == kByte || ctype == kShort) && normalized))
        return bad_component("FLOAT, normalized BYTE or SHORT");
      return {};
    case AccessorUse::Texcoord:
      if (elements != 2) return bad_type("VEC2");
      if (ctype == kUInt) return bad_component("FLOAT, or [UNSIGNED_]BYTE/SHORT");
      return {};
    case AccessorUse::Color:
      if (elements != 3 && elements != 4) return bad_type("VEC3 or VEC4");
      if (is_int && !((ctype == kUByte || ctype == kUShort) && normalized))
        return bad_component("FLOAT, normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
      return {};
    case AccessorUse::Indices:
      if (elements != 1) return bad_type("SCALAR");
      if (normalized || (ctype != kUByte && ctype != kUShort && ctype != kUInt))
        return bad_component("UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not normalized");
      return {};
    case AccessorUse::AnimationInput:
      if (elements != 1) return bad_type("SCALAR");
      if (is_int) return bad_component("FLOAT");
      return {};
    case AccessorUse::AnimationVec3:
      if (elements != 3) return bad_type("VEC3");
      if (is_int) return bad_component("FLOAT");
      return {};
    case AccessorUse::AnimationRotation:
    case AccessorUse::AnimationWeights:
      if (elements != (use == AccessorUse::AnimationRotation ? 4 : 1))
        return bad_type(use == AccessorUse::AnimationRotation ? "VEC4" : "SCALAR");
      if (is_int && !normalized) return bad_component("FLOAT, or normalized [UNSIGNED_]BYTE/SHORT");
      if (ctype == kUInt) return bad_component("FLOAT, or normalized [UNSIGNED_]BYTE/SHORT");
      return {};
    default: return check_deform_format(use, elements, ctype, normalized, bad_type, bad_component);
  }
  return {};
}

template <typename T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <typename T>
void decode_typed(const std::uint8_t* src, std::size_t stride, std::size_t count, int comps, bool normalized, int ctype,
                  float* dst, int dst_comps) {
  for (std::size_t e = 0; e < count; ++e) {
    const std::uint8_t* p = src + e * stride;
    float* out = dst + e * static_cast<std::size_t>(dst_comps);
    for (int c = 0; c < comps; ++c) {
      const T v = load<T>(p + static_cast<std::size_t>(c) * sizeof(T));
      if constexpr (std::is_same_v<T, float>) {
        out[c] = v;
      } else {
        out[c] = normalized ? normalized_to_float(ctype, static_cast<std::int64_t>(v)) : static_cast<float>(v);
      }
    }
  }
}

void decode_elements(const std::uint8_t* src, std::size_t stride, std::size_t count, int comps, int ctype,
                     bool normalized, float* dst, int dst_comps) {
  if (ctype == kFloat && stride == static_cast<std::size_t>(comps) * 4 && dst_comps == comps) {
    std::memcpy(dst, src, count * stride);  // tightly packed floats: the common case
    return;
  }
  switch (ctype) {
    case kByte: decode_typed<std::int8_t>(src, stride, count, comps, normalized, ctype, dst, dst_comps); break;
    case kUByte: decode_typed<std::uint8_t>(src, stride, count, comps, normalized, ctype, dst, dst_comps); break;
    case kShort: decode_typed<std::int16_t>(src, stride, count, comps, normalized, ctype, dst, dst_comps); break;
    case kUShort: decode_typed<std::uint16_t>(src, stride, count, comps, normalized, ctype, dst, dst_comps); break;
    case kUInt: decode_typed<std::uint32_t>(src, stride, count, comps, normalized, ctype, dst, dst_comps); break;
    case kFloat: decode_typed<float>(src, stride, count, comps, normalized, ctype, dst, dst_comps); break;
    default: break;  // rejected by check_accessor
  }
}

std::uint32_t load_index(const std::uint8_t* p, int ctype) {
  switch (ctype) {
    case kUByte: return *p;
    case kUShort: return load<std::uint16_t>(p);
    default: return load<std::uint32_t>(p);
  }
}

// The sparse arrays' locations; valid only after check_accessor accepted the accessor.
struct SparseView {
  const std::uint8_t* indices = nullptr;
  int index_type = 0;
  const std::uint8_t* values = nullptr;
  std::size_t count = 0;
};

SparseView sparse_view(const tinygltf::Model& model, const tinygltf::Accessor& acc) {
  SparseView s;
  const auto& sp = acc.sparse;
  const tinygltf::BufferView& iv = model.bufferViews[static_cast<std::size_t>(sp.indices.bufferView)];
  const tinygltf::BufferView& vv = model.bufferViews[static_cast<std::size_t>(sp.values.bufferView)];
  s.indices = model.buffers[static_cast<std::size_t>(iv.buffer)].data.data() + iv.byteOffset +
              static_cast<std::size_t>(sp.indices.byteOffset);
  s.values = model.buffers[static_cast<std::size_t>(vv.buffer)].data.data() + vv.byteOffset +
             static_cast<std::size_t>(sp.values.byteOffset);
  s.index_type = sp.indices.componentType;
  s.count = static_cast<std::size_t>(sp.count);
  return s;
}

}  // namespace

float normalized_to_float(int component_type, std::int64_t v) {
  switch (component_type) {
    case kByte: return std::max(static_cast<float>(v) / 127.0f, -1.0f);
    case kUByte: return static_cast<float>(v) / 255.0f;
    case kShort: return std::max(static_cast<float>(v) / 32767.0f, -1.0f);
    case kUShort: return static_cast<float>(v) / 65535.0f;
    case kUInt: return static_cast<float>(static_cast<double>(v) / 4294967295.0);
    default: return static_cast<float>(v);
  }
}

Result<std::span<const std::uint8_t>> view_bytes(const LoadContext& ctx, const tinygltf::Model& model, int view,
                                                 const std::string& user) {
  if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size()) {
    return ctx.fail(user, "buffer view " + std::to_string(view) + " does not exist (" +
                              std::to_string(model.bufferViews.size()) + " buffer views)");
  }
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(view)];
  const std::string where = indexed("bufferViews", static_cast<std::size_t>(view));
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) {
    return ctx.fail(where, "buffer " + std::to_string(bv.buffer) + " does not exist (" +
                               std::to_string(model.buffers.size()) + " buffers)");
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(bv.buffer)].data;
  if (!fits(bv.byteOffset, bv.byteLength, data.size())) {
    return ctx.fail(where, "byteOffset " + std::to_string(bv.byteOffset) + " + byteLength " +
                               std::to_string(bv.byteLength) + " is past the end of buffers[" +
                               std::to_string(bv.buffer) + "] (" + std::to_string(data.size()) + " bytes)");
  }
  return std::span<const std::uint8_t>(data.data() + bv.byteOffset, bv.byteLength);
}

namespace {

// The accessor's elements inside its buffer view: sets out.data and out.stride.
Status check_dense(const LoadContext& ctx, const tinygltf::Model& model, const tinygltf::Accessor& acc,
                   const std::string& where, const std::string& used, std::size_t elem, AccessorInfo& out) {
  const Result<std::span<const std::uint8_t>> viewed = view_bytes(ctx, model, acc.bufferView, where);
  if (!viewed) return fail(viewed.error());
  const std::span<const std::uint8_t> bytes = *viewed;
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(acc.bufferView)];
  const std::size_t stride = bv.byteStride != 0 ? bv.byteStride : elem;
  if (stride < elem) {
    return ctx.fail(where, "bufferViews[" + std::to_string(acc.bufferView) + "].byteStride " + std::to_string(stride) +
                               " is smaller than the " + std::to_string(elem) + "-byte element" + used);
  }
  // Bytes spanned: stride * (count - 1) + elem, computed without overflow.
  const bool span_ok = acc.count - 1 <= (SIZE_MAX - elem) / stride;
  const std::size_t span = span_ok ? stride * (acc.count - 1) + elem : SIZE_MAX;
  if (!span_ok || !fits(acc.byteOffset, span, bytes.size())) {
    return ctx.fail(where, std::to_string(acc.count) + " elements of " + std::to_string(elem) + " bytes (stride " +
                               std::to_string(stride) + ") at byteOffset " + std::to_string(acc.byteOffset) +
                               " run past the end of bufferViews[" + std::to_string(acc.bufferView) + "] (" +
                               std::to_string(bytes.size()) + " bytes)" + used);
  }
  out.data = bytes.data() + acc.byteOffset;
  out.stride = stride;
  return {};
}

// The sparse indices and values: inside their buffer views, indices below the accessor's count.
Status check_sparse(const LoadContext& ctx, const tinygltf::Model& model, const tinygltf::Accessor& acc,
                    const std::string& where, const std::string& used, std::size_t elem) {
  const auto& sp = acc.sparse;
  const std::string swhere = where + ".sparse";
  if (sp.count < 1 || static_cast<std::size_t>(sp.count) > acc.count) {
    return ctx.fail(swhere, "count " + std::to_string(sp.count) + " must be 1.." + std::to_string(acc.count) + used);
  }
  const std::size_t n = static_cast<std::size_t>(sp.count);
  const int itype = sp.indices.componentType;
  if (itype != kUByte && itype != kUShort && itype != kUInt) {
    return ctx.fail(swhere + ".indices", "componentType " + std::to_string(itype) +
                                             " must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT" + used);
  }
  const std::size_t isize = component_size(itype);
  const auto ibytes = view_bytes(ctx, model, sp.indices.bufferView, swhere + ".indices");
  if (!ibytes) return fail(ibytes.error());
  const auto vbytes = view_bytes(ctx, model, sp.values.bufferView, swhere + ".values");
  if (!vbytes) return fail(vbytes.error());
  if (sp.indices.byteOffset < 0 || !fits(static_cast<std::size_t>(sp.indices.byteOffset), n * isize, ibytes->size())) {
    return ctx.fail(swhere + ".indices",
                    std::to_string(n) + " indices at byteOffset " + std::to_string(sp.indices.byteOffset) +
                        " run past the end of their buffer view (" + std::to_string(ibytes->size()) + " bytes)" + used);
  }
  if (sp.values.byteOffset < 0 || !fits(static_cast<std::size_t>(sp.values.byteOffset), n * elem, vbytes->size())) {
    return ctx.fail(swhere + ".values",
                    std::to_string(n) + " values at byteOffset " + std::to_string(sp.values.byteOffset) +
                        " run past the end of their buffer view (" + std::to_string(vbytes->size()) + " bytes)" + used);
  }
  const std::uint8_t* ip = ibytes->data() + sp.indices.byteOffset;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = load_index(ip + k * isize, itype);
    if (i >= acc.count) {
      return ctx.fail(swhere + ".indices", "index " + std::to_string(i) + " at position " + std::to_string(k) +
                                               " is not below count " + std::to_string(acc.count) + used);
    }
  }
  return {};
}

}  // namespace

Result<AccessorInfo> check_accessor(const LoadContext& ctx, const tinygltf::Model& model, int index, AccessorUse use,
                                    const std::string& user) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return ctx.fail(user, "accessor " + std::to_string(index) + " does not exist (" +
                              std::to_string(model.accessors.size()) + " accessors)");
  }
  const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
  const std::string where = indexed("accessors", static_cast<std::size_t>(index));
  const std::string used = " (used as " + user + ")";
  const std::size_t csize = component_size(acc.componentType);
  if (csize == 0) {
    return ctx.fail(where,
                    "componentType " + std::to_string(acc.componentType) + " is not a glTF 2.0 component type" + used);
  }
  // MAT4 only where a matrix is read (inverseBindMatrices); elsewhere it stays an unknown element.
  const int comps =
      use == AccessorUse::InverseBind && acc.type == TINYGLTF_TYPE_MAT4 ? 16 : element_components(acc.type);
  const std::string format = comps == 0 ? std::string(use_name(use)) + " cannot be " + element_name(acc.type)
                                        : check_format(use, comps, acc.componentType, acc.normalized);
  if (!format.empty()) return ctx.fail(where, format + used);
  if (acc.count == 0) return ctx.fail(where, "count is 0 (must be at least 1)" + used);
  const std::size_t elem = csize * static_cast<std::size_t>(comps);
  AccessorInfo out;
  out.index = index;
  out.accessor = &acc;
  out.components = comps;
  out.component_size = csize;
  out.count = acc.count;
  out.data = nullptr;
  out.stride = elem;
  if (acc.bufferView >= 0)
    if (Status dense = check_dense(ctx, model, acc, where, used, elem, out); !dense) return fail(dense.error());
  // Without a buffer view the elements are zeros (then sparse substitution, if any).
  if (acc.sparse.isSparse)
    if (Status sparse = check_sparse(ctx, model, acc, where, used, elem); !sparse) return fail(sparse.error());
  return out;
}

void decode_floats(const tinygltf::Model& model, const AccessorInfo& info, float* dst, int dst_components) {
  const tinygltf::Accessor& acc = *info.accessor;
  if (info.data != nullptr) {
    decode_elements(info.data, info.stride, info.count, info.components, acc.componentType, acc.normalized, dst,
                    dst_components);
  } else {
    for (std::size_t e = 0; e < info.count; ++e) {
      std::fill_n(dst + e * static_cast<std::size_t>(dst_components), info.components, 0.0f);
    }
  }
  if (!acc.sparse.isSparse) return;
  const SparseView s = sparse_view(model, acc);
  const std::size_t isize = component_size(s.index_type);
  const std::size_t elem = info.component_size * static_cast<std::size_t>(info.components);
  for (std::size_t k = 0; k < s.count; ++k) {
    const std::uint32_t i = load_index(s.indices + k * isize, s.index_type);
    decode_elements(s.values + k * elem, elem, 1, info.components, acc.componentType, acc.normalized,
                    dst + static_cast<std::size_t>(i) * static_cast<std::size_t>(dst_components), dst_components);
  }
}

void decode_indices(const tinygltf::Model& model, const AccessorInfo& info, std::uint32_t* dst) {
  const tinygltf::Accessor& acc = *info.accessor;
  const int ctype = acc.componentType;
  if (info.data == nullptr) {
    std::fill_n(dst, info.count, 0u);
  } else if (ctype == kUInt && info.stride == 4) {
    std::memcpy(dst, info.data, info.count * 4);
  } else {
    for (std::size_t e = 0; e < info.count; ++e) dst[e] = load_index(info.data + e * info.stride, ctype);
  }
  if (!acc.sparse.isSparse) return;
  const SparseView s = sparse_view(model, acc);
  const std::size_t isize = component_size(s.index_type);
  const std::size_t vsize = component_size(ctype);
  for (std::size_t k = 0; k < s.count; ++k) {
    const std::uint32_t i = load_index(s.indices + k * isize, s.index_type);
    dst[i] = load_index(s.values + k * vsize, ctype);
  }
}

}  // namespace flythrough::detail

#include "scene/detail/draco.h"

#include "scene/detail/accessor.h"
#include "scene/detail/draco_header.h"

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cmath>

namespace flythrough::detail {
namespace {

int components_of(int gltf_type) {
  switch (gltf_type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

bool is_integer_type(draco::DataType t) {
  return t != draco::DT_FLOAT32 && t != draco::DT_FLOAT64 && t != draco::DT_BOOL && t != draco::DT_INVALID;
}

// What libdraco allocates for its own work before we see the mesh, per declared face and vertex:
// the corner table's corner-to-vertex and opposite-corner arrays (3 x 4 B each per face), the
// mesh's faces (12 B), the decoder's per-face bookkeeping (4-8 B), and per vertex its corner
// (4 B), valence and hole flags and point map (about 12 B). Decoded attribute values are charged
// separately, once known.
constexpr std::size_t kDracoBytesPerFace = 48;
constexpr std::size_t kDracoBytesPerVertex = 16;

// Charges what the stream's declared counts make libdraco allocate, before it runs: a 1 KB stream
// may declare 2^28 faces.
Status charge_declared_counts(LoadContext& ctx, std::span<const std::uint8_t> bytes, const std::string& where) {
  const Result<DracoCounts> counts = read_draco_counts(bytes);
  if (!counts) return ctx.fail(where, counts.error().what);
  const std::uint64_t declared = counts->faces * kDracoBytesPerFace + counts->vertices * kDracoBytesPerVertex;
  return ctx.charge(static_cast<std::size_t>(declared), where,
                    "Draco decoder (" + std::to_string(counts->faces) + " faces, " + std::to_string(counts->vertices) +
                        " vertices declared)");
}

// The mesh's faces into out.indices (a triangle list), each corner checked against the point count.
Status read_faces(const LoadContext& ctx, const draco::Mesh& mesh, const std::string& ewhere, DracoGeometry& out) {
  const std::size_t points = mesh.num_points();
  out.indices.resize(std::size_t(mesh.num_faces()) * 3);
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(f);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = face[k].value();
      if (v >= points)
        return ctx.fail(ewhere, "Draco face refers to point " + std::to_string(v) + " of " + std::to_string(points));
      out.indices[f.value() * 3 + static_cast<std::size_t>(k)] = v;
    }
  }
  return {};
}

}  // namespace

Result<DracoGeometry> decode_draco(LoadContext& ctx, const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                   const tinygltf::Value& ext, const std::string& where) {
  const std::string ewhere = where + ".extensions.KHR_draco_mesh_compression";
  if (!ext.IsObject() || !ext.Has("bufferView") || !ext.Get("bufferView").IsInt() || !ext.Has("attributes") ||
      !ext.Get("attributes").IsObject()) {
    return ctx.fail(ewhere, "needs an integer bufferView and an attributes object");
  }
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
    return ctx.fail(where, "Draco-compressed primitives must be TRIANGLES (mode " + std::to_string(prim.mode) + ")");
  }
  const auto viewed = view_bytes(ctx, model, ext.Get("bufferView").GetNumberAsInt(), ewhere);
  if (!viewed) return fail(viewed.error());
  const std::span<const std::uint8_t> bytes = *viewed;
  if (Status charged = charge_declared_counts(ctx, bytes, ewhere); !charged) return fail(charged.error());
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) {
    return ctx.fail(ewhere, std::string("Draco decoding failed: ") + decoded.status().error_msg());
  }
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const std::size_t points = mesh->num_points();
  const std::size_t faces = mesh->num_faces();
  if (points == 0 || faces == 0) return ctx.fail(ewhere, "Draco mesh has no points or no faces");
  if (points > UINT32_MAX || faces > SIZE_MAX / 12) return ctx.fail(ewhere, "Draco mesh is too large");
  if (Status charged = ctx.charge(faces * 12, ewhere, "Draco indices"); !charged) return fail(charged.error());
  DracoGeometry out;
  out.vertex_count = points;
  if (Status read = read_faces(ctx, *mesh, ewhere, out); !read) return fail(std::move(read.error()));

  const tinygltf::Value& attrs = ext.Get("attributes");
  for (const char* name : {"POSITION", "NORMAL", "TANGENT", "TEXCOORD_0", "TEXCOORD_1", "COLOR_0"}) {
    if (!attrs.Has(name)) continue;
    const tinygltf::Value& id = attrs.Get(name);
    const std::string awhere = ewhere + ".attributes." + name;
    if (!id.IsInt() || id.GetNumberAsInt() < 0) return ctx.fail(awhere, "must be a non-negative integer id");
    const auto acc_it = prim.attributes.find(name);
    if (acc_it == prim.attributes.end()) {
      return ctx.fail(awhere, "has no matching accessor in the primitive's attributes");
    }
    if (acc_it->second < 0 || static_cast<std::size_t>(acc_it->second) >= model.accessors.size()) {
      return ctx.fail(where + ".attributes." + name, "accessor " + std::to_string(acc_it->second) + " does not exist");
    }
    const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(acc_it->second)];
    const int comps = components_of(acc.type);
    if (comps == 0)
      return ctx.fail(indexed("accessors", static_cast<std::size_t>(acc_it->second)), "not a scalar or vector type");
    const draco::PointAttribute* attr = mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(id.GetNumberAsInt()));
    if (attr == nullptr) {
      return ctx.fail(awhere, "Draco mesh has no attribute with id " + std::to_string(id.GetNumberAsInt()));
    }
    if (Status charged = ctx.charge(points * static_cast<std::size_t>(comps) * 4, awhere, "decoded Draco attribute");
        !charged) {
      return fail(charged.error());
    }
    DracoAttribute& a = out.attributes[name];
    a.components = comps;
    a.values.resize(points * static_cast<std::size_t>(comps));
    for (draco::PointIndex p(0); p < static_cast<std::uint32_t>(points); ++p) {
      float* dst = a.values.data() + p.value() * static_cast<std::size_t>(comps);
      if (!attr->ConvertValue<float>(attr->mapped_index(p), static_cast<std::int8_t>(comps), dst)) {
        return ctx.fail(awhere, "Draco attribute value could not be read");
      }
    }
    // Integer data the glTF accessor calls normalized but Draco does not: normalize as glTF does.
    if (acc.normalized && is_integer_type(attr->data_type()) && !attr->normalized()) {
      for (float& v : a.values) v = normalized_to_float(acc.componentType, static_cast<std::int64_t>(v));
    }
    for (float v : a.values) {
      if (!std::isfinite(v)) return ctx.fail(awhere, "Draco attribute has a non-finite value");
    }
  }
  return out;
}

}  // namespace flythrough::detail

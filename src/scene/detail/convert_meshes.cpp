#include "scene/detail/converter.h"
#include "scene/material_extensions.h"

#include "scene/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flythrough::detail {

bool Converter::convert_mesh(std::size_t m, int& out) {
  if (mesh_map_[m] != kNotConverted) {
    out = mesh_map_[m];
    return true;
  }
  const tinygltf::Mesh& tm = model_.meshes[m];
  Mesh mesh;
  mesh.name = tm.name.empty() ? indexed("meshes", m) : tm.name;
  bool morphs = false;
  for (std::size_t p = 0; p < tm.primitives.size(); ++p) {
    int index = -1;
    if (!convert_primitive(m, p, mesh.name, index)) return false;
    if (index >= 0) {
      scene_.primitives[static_cast<std::size_t>(index)].mesh = static_cast<int>(scene_.meshes.size());
      mesh.primitives.push_back(index);
    }
    morphs = morphs || !tm.primitives[p].targets.empty();
  }
  if (morphs && !mesh_weights(m, mesh)) return false;
  out = static_cast<int>(scene_.meshes.size());
  mesh_map_[m] = out;
  scene_.meshes.push_back(std::move(mesh));
  return true;
}

template <int N>
bool Converter::read_attribute(const tinygltf::Primitive& tp, const char* name, AccessorUse use, std::size_t vertex_count,
                    const std::string& where, std::vector<glm::vec<N, float>>& out,
                    const DracoGeometry* draco) {
  if (draco != nullptr) {
    const auto it = draco->attributes.find(name);
    if (it != draco->attributes.end()) {
      const DracoAttribute& a = it->second;
      out.assign(draco->vertex_count, glm::vec<N, float>(1.0f));  // alpha 1 for vec3 colors
      const int comps = std::min(a.components, N);
      for (std::size_t v = 0; v < draco->vertex_count; ++v)
        for (int c = 0; c < comps; ++c)
          out[v][c] = a.values[v * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(c)];
      return true;
    }
  }
  const auto it = tp.attributes.find(name);
  if (it == tp.attributes.end()) return true;
  const std::string user = where + ".attributes." + name;
  AccessorInfo info;
  if (!check_accessor(ctx_, model_, it->second, use, user, info)) return false;
  if (info.count != vertex_count) {
    return ctx_.fail(user, std::string(name) + " has " + std::to_string(info.count) +
                               " elements but POSITION has " + std::to_string(vertex_count));
  }
  if (!ctx_.charge(vertex_count * sizeof(glm::vec<N, float>), user, "decoded attribute")) return false;
  out.assign(vertex_count, glm::vec<N, float>(1.0f));
  decode_floats(model_, info, &out[0][0], N);
  return true;
}

// The primitive's triangle topology; `skipped` (with a warning) for points and lines.
bool Converter::primitive_topology(const tinygltf::Primitive& tp, const std::string& where, Topology& topology,
                                   bool& skipped) {
  switch (tp.mode) {
    case TINYGLTF_MODE_TRIANGLES: topology = Topology::Triangles; return true;
    case TINYGLTF_MODE_TRIANGLE_STRIP: topology = Topology::Strip; return true;
    case TINYGLTF_MODE_TRIANGLE_FAN: topology = Topology::Fan; return true;
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
      ctx_.warn(where, std::string(tp.mode == TINYGLTF_MODE_POINTS ? "points" : "lines") +
                           " primitive skipped (only triangles are drawn)");
      ++scene_.stats.skipped_primitives;
      skipped = true;
      return true;
    default:
      return ctx_.fail(where, "mode " + std::to_string(tp.mode) + " is not a glTF primitive mode (0..6)");
  }
}

// The vertex count, and for Draco the decoded data; `skipped` (with a warning) without POSITION.
bool Converter::primitive_source(const tinygltf::Primitive& tp, const std::string& where, PrimitiveSource& source,
                                 bool& skipped) {
  const auto dext = tp.extensions.find("KHR_draco_mesh_compression");
  if (dext != tp.extensions.end()) {
    source.draco.emplace();
    if (!decode_draco(ctx_, model_, tp, dext->second, where, *source.draco)) return false;
    if (!source.draco->attributes.count("POSITION")) {
      return ctx_.fail(where + ".extensions.KHR_draco_mesh_compression", "has no POSITION attribute");
    }
    source.vertex_count = source.draco->vertex_count;
    source.raw = std::move(source.draco->indices);
  } else {
    const auto pos = tp.attributes.find("POSITION");
    if (pos == tp.attributes.end()) {
      ctx_.warn(where, "has no POSITION attribute; skipped");
      ++scene_.stats.skipped_primitives;
      skipped = true;
      return true;
    }
    AccessorInfo info;
    if (!check_accessor(ctx_, model_, pos->second, AccessorUse::Position, where + ".attributes.POSITION", info)) {
      return false;
    }
    source.vertex_count = info.count;
  }
  if (source.vertex_count > std::numeric_limits<std::uint32_t>::max()) {
    return ctx_.fail(where, std::to_string(source.vertex_count) + " vertices exceed the 32-bit index range");
  }
  return true;
}

bool Converter::primitive_attributes(const tinygltf::Primitive& tp, const std::string& where,
                                     const PrimitiveSource& source, Primitive& prim) {
  const std::size_t vertex_count = source.vertex_count;
  const DracoGeometry* dg = source.draco ? &*source.draco : nullptr;
  if (!read_attribute(tp, "POSITION", AccessorUse::Position, vertex_count, where, prim.positions, dg) ||
      !read_attribute(tp, "NORMAL", AccessorUse::Normal, vertex_count, where, prim.normals, dg) ||
      !read_attribute(tp, "TANGENT", AccessorUse::Tangent, vertex_count, where, prim.tangents, dg) ||
      !read_attribute(tp, "TEXCOORD_0", AccessorUse::Texcoord, vertex_count, where, prim.texcoords0, dg) ||
      !read_attribute(tp, "TEXCOORD_1", AccessorUse::Texcoord, vertex_count, where, prim.texcoords1, dg) ||
      !read_attribute(tp, "COLOR_0", AccessorUse::Color, vertex_count, where, prim.colors0, dg) ||
      !skin_attributes(tp, where, vertex_count, dg, prim) || !morph_targets(tp, where, vertex_count, prim)) {
    return false;
  }
  for (const glm::vec3& v : prim.positions) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      return ctx_.fail(where + ".attributes.POSITION", "contains a non-finite value");
    }
  }
  return true;
}

// prim.indices as a triangle list, from the indices accessor, Draco's faces or 0..n-1, all checked.
bool Converter::primitive_indices(const tinygltf::Primitive& tp, const std::string& where, Topology topology,
                                  PrimitiveSource& source, Primitive& prim) {
  const std::size_t vertex_count = source.vertex_count;
  std::vector<std::uint32_t>& raw = source.raw;
  std::string index_source = "implicit indices";
  if (!source.draco) {
    if (tp.indices >= 0) {
      AccessorInfo info;
      if (!check_accessor(ctx_, model_, tp.indices, AccessorUse::Indices, where + ".indices", info)) return false;
      if (!ctx_.charge(info.count * 4, where + ".indices", "decoded indices")) return false;
      raw.resize(info.count);
      decode_indices(model_, info, raw.data());
      index_source = "indices (accessors[" + std::to_string(tp.indices) + "])";
    } else {
      if (!ctx_.charge(vertex_count * 4, where, "implicit indices")) return false;
      raw.resize(vertex_count);
      for (std::size_t i = 0; i < vertex_count; ++i) raw[i] = static_cast<std::uint32_t>(i);
    }
  } else {
    index_source = "Draco faces";
  }
  for (std::size_t k = 0; k < raw.size(); ++k) {
    if (raw[k] >= vertex_count) {
      return ctx_.fail(where, index_source + " element " + std::to_string(k) + " is " + std::to_string(raw[k]) +
                                  ", not below the vertex count " + std::to_string(vertex_count));
    }
  }
  if (topology == Topology::Triangles) {
    if (raw.size() % 3 != 0) {
      return ctx_.fail(where, "TRIANGLES with " + std::to_string(raw.size()) + " indices (not a multiple of 3)");
    }
    prim.indices = std::move(raw);
  } else {
    if (!ctx_.charge(raw.size() * 12, where, "triangle list")) return false;
    prim.indices = triangle_list(topology, raw);
  }
  return true;
}

// Flat normals where the file has none, generated tangents for normal maps, and the bounds.
bool Converter::primitive_shading(const std::string& where, Primitive& prim) {
  if (prim.normals.empty()) {
    // Un-indexing gives each corner its own vertex: charge the copies before making them.
    const std::size_t per_vertex = sizeof(glm::vec3) * 2 + (prim.tangents.empty() ? 0 : sizeof(glm::vec4)) +
                                   (prim.texcoords0.empty() ? 0 : sizeof(glm::vec2)) +
                                   (prim.texcoords1.empty() ? 0 : sizeof(glm::vec2)) +
                                   (prim.colors0.empty() ? 0 : sizeof(glm::vec4));
    if (!ctx_.charge(prim.indices.size() * per_vertex, where, "flat-shaded vertices")) return false;
    compute_flat_normals(prim);
  }
  const Material& mat = scene_.materials[static_cast<std::size_t>(prim.material)];
  const int tangent_uv = tangent_texcoord(mat);  // the normal map's set, or a material extension's
  if (tangent_uv >= 0 && prim.tangents.empty() && ctx_.options.generate_tangents) {
    if (!ctx_.charge(prim.positions.size() * (sizeof(glm::vec4) + 2 * sizeof(glm::vec3)), where, "tangents")) {
      return false;
    }
    if (!generate_tangents(prim, tangent_uv)) {
      ctx_.warn(where, "normal map without TANGENT and without TEXCOORD_" + std::to_string(tangent_uv) +
                           "; no tangents generated");
    }
  }
  for (std::uint32_t i : prim.indices) prim.bounds.add(prim.positions[i]);
  return true;
}

bool Converter::convert_primitive(std::size_t m, std::size_t p, const std::string& mesh_name, int& out_index) {
  const tinygltf::Primitive& tp = model_.meshes[m].primitives[p];
  const std::string where = indexed("meshes", m) + ".primitives[" + std::to_string(p) + "]";
  out_index = -1;
  Topology topology = Topology::Triangles;
  bool skipped = false;
  if (!primitive_topology(tp, where, topology, skipped)) return false;
  if (skipped) return true;
  Primitive prim;
  prim.name = mesh_name + "#" + std::to_string(p);
  if (tp.material >= 0) {
    if (static_cast<std::size_t>(tp.material) >= model_.materials.size()) {
      return ctx_.fail(where + ".material", "material " + std::to_string(tp.material) + " does not exist (" +
                                                std::to_string(model_.materials.size()) + " materials)");
    }
    prim.material = tp.material;
  } else {
    prim.material = default_material();
  }
  if (!variant_material(tp, where, prim.material)) return false;
  PrimitiveSource source;
  if (!primitive_source(tp, where, source, skipped)) return false;
  if (skipped) return true;
  if (!primitive_attributes(tp, where, source, prim)) return false;
  if (!primitive_indices(tp, where, topology, source, prim)) return false;
  if (prim.indices.empty()) {
    ctx_.warn(where, "has no triangles; skipped");
    ++scene_.stats.skipped_primitives;
    return true;
  }
  if (!primitive_shading(where, prim)) return false;
  out_index = static_cast<int>(scene_.primitives.size());
  scene_.primitives.push_back(std::move(prim));
  return true;
}

// convert_skins.cpp reads JOINTS_n / WEIGHTS_n through it.
template bool Converter::read_attribute<4>(const tinygltf::Primitive&, const char*, AccessorUse, std::size_t,
                                           const std::string&, std::vector<glm::vec4>&, const DracoGeometry*);

}  // namespace flythrough::detail

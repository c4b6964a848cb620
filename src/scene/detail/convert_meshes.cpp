#include "scene/detail/converter.h"
#include "scene/material_extensions.h"

#include "scene/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flythrough::detail {

// The index in Scene::meshes of glTF mesh `m`, converted on first use.
Result<int> Converter::convert_mesh(std::size_t m) {
  if (mesh_map_[m] != kNotConverted) return mesh_map_[m];
  const tinygltf::Mesh& tm = model_.meshes[m];
  Mesh mesh;
  mesh.name = tm.name.empty() ? indexed("meshes", m) : tm.name;
  bool morphs = false;
  for (std::size_t p = 0; p < tm.primitives.size(); ++p) {
    const Result<int> index = convert_primitive(m, p, mesh.name);
    if (!index) return fail(index.error());
    if (*index >= 0) {
      scene_.primitives[static_cast<std::size_t>(*index)].mesh = static_cast<int>(scene_.meshes.size());
      mesh.primitives.push_back(*index);
    }
    morphs = morphs || !tm.primitives[p].targets.empty();
  }
  if (morphs)
    if (Status s = mesh_weights(m, mesh); !s) return fail(s.error());
  const int out = static_cast<int>(scene_.meshes.size());
  mesh_map_[m] = out;
  scene_.meshes.push_back(std::move(mesh));
  return out;
}

template <int N>
Status Converter::read_attribute(const tinygltf::Primitive& tp, const char* name, AccessorUse use,
                                 std::size_t vertex_count, const std::string& where,
                                 std::vector<glm::vec<N, float>>& out, const DracoGeometry* draco) {
  if (draco != nullptr) {
    const auto it = draco->attributes.find(name);
    if (it != draco->attributes.end()) {
      const DracoAttribute& a = it->second;
      out.assign(draco->vertex_count, glm::vec<N, float>(1.0f));  // alpha 1 for vec3 colors
      const int comps = std::min(a.components, N);
      for (std::size_t v = 0; v < draco->vertex_count; ++v)
        for (int c = 0; c < comps; ++c)
          out[v][c] = a.values[v * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(c)];
      return {};
    }
  }
  const auto it = tp.attributes.find(name);
  if (it == tp.attributes.end()) return {};
  const std::string user = where + ".attributes." + name;
  const Result<AccessorInfo> checked = check_accessor(ctx_, model_, it->second, use, user);
  if (!checked) return fail(checked.error());
  const AccessorInfo& info = *checked;
  if (info.count != vertex_count) {
    return ctx_.fail(user, std::string(name) + " has " + std::to_string(info.count) + " elements but POSITION has " +
                               std::to_string(vertex_count));
  }
  if (Status charged = ctx_.charge(vertex_count * sizeof(glm::vec<N, float>), user, "decoded attribute"); !charged) {
    return charged;
  }
  out.assign(vertex_count, glm::vec<N, float>(1.0f));
  decode_floats(model_, info, &out[0][0], N);
  return {};
}

// The primitive's triangle topology; nullopt (with a warning) for points and lines, which are skipped.
Result<std::optional<Topology>> Converter::primitive_topology(const tinygltf::Primitive& tp, const std::string& where) {
  switch (tp.mode) {
    case TINYGLTF_MODE_TRIANGLES: return Topology::Triangles;
    case TINYGLTF_MODE_TRIANGLE_STRIP: return Topology::Strip;
    case TINYGLTF_MODE_TRIANGLE_FAN: return Topology::Fan;
    case TINYGLTF_MODE_POINTS:
    case TINYGLTF_MODE_LINE:
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
      ctx_.warn(where, std::string(tp.mode == TINYGLTF_MODE_POINTS ? "points" : "lines") +
                           " primitive skipped (only triangles are drawn)");
      ++scene_.stats.skipped_primitives;
      return std::optional<Topology>();
    default: return ctx_.fail(where, "mode " + std::to_string(tp.mode) + " is not a glTF primitive mode (0..6)");
  }
}

// The vertex count, and for Draco the decoded data; nullopt (with a warning) without POSITION: skipped.
Result<std::optional<Converter::PrimitiveSource>> Converter::primitive_source(const tinygltf::Primitive& tp,
                                                                              const std::string& where) {
  PrimitiveSource source;
  const auto dext = tp.extensions.find("KHR_draco_mesh_compression");
  if (dext != tp.extensions.end()) {
    Result<DracoGeometry> draco = decode_draco(ctx_, model_, tp, dext->second, where);
    if (!draco) return fail(std::move(draco.error()));
    source.draco = std::move(*draco);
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
      return std::optional<PrimitiveSource>();
    }
    const Result<AccessorInfo> checked =
        check_accessor(ctx_, model_, pos->second, AccessorUse::Position, where + ".attributes.POSITION");
    if (!checked) return fail(checked.error());
    const AccessorInfo& info = *checked;
    source.vertex_count = info.count;
  }
  if (source.vertex_count > std::numeric_limits<std::uint32_t>::max()) {
    return ctx_.fail(where, std::to_string(source.vertex_count) + " vertices exceed the 32-bit index range");
  }
  return std::optional<PrimitiveSource>(std::move(source));
}

Status Converter::primitive_attributes(const tinygltf::Primitive& tp, const std::string& where,
                                       const PrimitiveSource& source, Primitive& prim) {
  const std::size_t vertex_count = source.vertex_count;
  const DracoGeometry* dg = source.draco ? &*source.draco : nullptr;
  const auto read = [&](const char* name, AccessorUse use, auto& out) {
    return read_attribute(tp, name, use, vertex_count, where, out, dg);
  };
  if (Status s = read("POSITION", AccessorUse::Position, prim.positions); !s) return s;
  if (Status s = read("NORMAL", AccessorUse::Normal, prim.normals); !s) return s;
  if (Status s = read("TANGENT", AccessorUse::Tangent, prim.tangents); !s) return s;
  if (Status s = read("TEXCOORD_0", AccessorUse::Texcoord, prim.texcoords0); !s) return s;
  if (Status s = read("TEXCOORD_1", AccessorUse::Texcoord, prim.texcoords1); !s) return s;
  if (Status s = read("COLOR_0", AccessorUse::Color, prim.colors0); !s) return s;
  if (Status s = skin_attributes(tp, where, vertex_count, dg, prim); !s) return s;
  if (Status s = morph_targets(tp, where, vertex_count, prim); !s) return s;
  for (const glm::vec3& v : prim.positions) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      return ctx_.fail(where + ".attributes.POSITION", "contains a non-finite value");
    }
  }
  return {};
}

// prim.indices as a triangle list, from the indices accessor, Draco's faces or 0..n-1, all checked.
Status Converter::primitive_indices(const tinygltf::Primitive& tp, const std::string& where, Topology topology,
                                    PrimitiveSource& source, Primitive& prim) {
  const std::size_t vertex_count = source.vertex_count;
  std::vector<std::uint32_t>& raw = source.raw;
  std::string index_source = "implicit indices";
  if (!source.draco) {
    if (tp.indices >= 0) {
      const Result<AccessorInfo> checked =
          check_accessor(ctx_, model_, tp.indices, AccessorUse::Indices, where + ".indices");
      if (!checked) return fail(checked.error());
      const AccessorInfo& info = *checked;
      if (Status charged = ctx_.charge(info.count * 4, where + ".indices", "decoded indices"); !charged) return charged;
      raw.resize(info.count);
      decode_indices(model_, info, raw.data());
      index_source = "indices (accessors[" + std::to_string(tp.indices) + "])";
    } else {
      if (Status charged = ctx_.charge(vertex_count * 4, where, "implicit indices"); !charged) return charged;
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
    if (Status charged = ctx_.charge(raw.size() * 12, where, "triangle list"); !charged) return charged;
    prim.indices = triangle_list(topology, raw);
  }
  return {};
}

// Flat normals where the file has none, generated tangents for normal maps, and the bounds.
Status Converter::primitive_shading(const std::string& where, Primitive& prim) {
  if (prim.normals.empty()) {
    // Un-indexing gives each corner its own vertex: charge the copies before making them.
    const std::size_t per_vertex = sizeof(glm::vec3) * 2 + (prim.tangents.empty() ? 0 : sizeof(glm::vec4)) +
                                   (prim.texcoords0.empty() ? 0 : sizeof(glm::vec2)) +
                                   (prim.texcoords1.empty() ? 0 : sizeof(glm::vec2)) +
                                   (prim.colors0.empty() ? 0 : sizeof(glm::vec4));
    if (Status charged = ctx_.charge(prim.indices.size() * per_vertex, where, "flat-shaded vertices"); !charged) {
      return charged;
    }
    compute_flat_normals(prim);
  }
  const Material& mat = scene_.materials[static_cast<std::size_t>(prim.material)];
  const int tangent_uv = tangent_texcoord(mat);  // the normal map's set, or a material extension's
  if (tangent_uv >= 0 && prim.tangents.empty() && ctx_.options.generate_tangents) {
    if (Status charged =
            ctx_.charge(prim.positions.size() * (sizeof(glm::vec4) + 2 * sizeof(glm::vec3)), where, "tangents");
        !charged) {
      return charged;
    }
    if (!generate_tangents(prim, tangent_uv)) {
      ctx_.warn(where, "normal map without TANGENT and without TEXCOORD_" + std::to_string(tangent_uv) +
                           "; no tangents generated");
    }
  }
  for (std::uint32_t i : prim.indices) prim.bounds.add(prim.positions[i]);
  return {};
}

// The index in Scene::primitives of primitive `p` of mesh `m`, or -1 when it is skipped (with a warning).
Result<int> Converter::convert_primitive(std::size_t m, std::size_t p, const std::string& mesh_name) {
  const tinygltf::Primitive& tp = model_.meshes[m].primitives[p];
  const std::string where = indexed("meshes", m) + ".primitives[" + std::to_string(p) + "]";
  const Result<std::optional<Topology>> topology = primitive_topology(tp, where);
  if (!topology) return fail(topology.error());
  if (!*topology) return -1;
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
  const Result<int> material = variant_material(tp, where, prim.material);
  if (!material) return fail(material.error());
  prim.material = *material;
  Result<std::optional<PrimitiveSource>> source = primitive_source(tp, where);
  if (!source) return fail(std::move(source.error()));
  if (!*source) return -1;
  if (Status s = primitive_attributes(tp, where, **source, prim); !s) return fail(std::move(s.error()));
  if (Status s = primitive_indices(tp, where, **topology, **source, prim); !s) return fail(std::move(s.error()));
  if (prim.indices.empty()) {
    ctx_.warn(where, "has no triangles; skipped");
    ++scene_.stats.skipped_primitives;
    return -1;
  }
  if (Status s = primitive_shading(where, prim); !s) return fail(std::move(s.error()));
  const int index = static_cast<int>(scene_.primitives.size());
  scene_.primitives.push_back(std::move(prim));
  return index;
}

// convert_skins.cpp reads JOINTS_n / WEIGHTS_n through it.
template Status Converter::read_attribute<4>(const tinygltf::Primitive&, const char*, AccessorUse, std::size_t,
                                             const std::string&, std::vector<glm::vec4>&, const DracoGeometry*);

}  // namespace flythrough::detail

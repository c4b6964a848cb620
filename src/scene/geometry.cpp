#include "scene/geometry.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace flythrough {
namespace {

// A unit vector perpendicular to unit `n`, for tangents that the UVs do not determine.
glm::vec3 any_perpendicular(const glm::vec3& n) {
  const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 t = axis - n * glm::dot(n, axis);
  return glm::normalize(t);
}

template <typename T>
void unindex(std::vector<T>& values, const std::vector<std::uint32_t>& indices) {
  if (values.empty()) return;
  std::vector<T> out;
  out.reserve(indices.size());
  for (std::uint32_t i : indices) out.push_back(values[i]);
  values.swap(out);
}

}  // namespace

std::vector<std::uint32_t> triangle_list(Topology topology, std::span<const std::uint32_t> indices) {
  std::vector<std::uint32_t> out;
  const std::size_t n = indices.size();
  switch (topology) {
    case Topology::Triangles:
      out.assign(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(n - n % 3));
      break;
    case Topology::Strip:
      if (n < 3) break;
      out.reserve((n - 2) * 3);
      for (std::size_t i = 0; i + 2 < n; ++i) {
        out.push_back(indices[i]);
        out.push_back(indices[i + 1 + i % 2]);
        out.push_back(indices[i + 2 - i % 2]);
      }
      break;
    case Topology::Fan:
      if (n < 3) break;
      out.reserve((n - 2) * 3);
      for (std::size_t i = 0; i + 2 < n; ++i) {
        out.push_back(indices[i + 1]);
        out.push_back(indices[i + 2]);
        out.push_back(indices[0]);
      }
      break;
  }
  return out;
}

void compute_flat_normals(Primitive& prim) {
  const std::vector<std::uint32_t> indices = std::move(prim.indices);
  unindex(prim.positions, indices);
  unindex(prim.tangents, indices);
  unindex(prim.texcoords0, indices);
  unindex(prim.texcoords1, indices);
  unindex(prim.colors0, indices);
  unindex(prim.joints0, indices);
  unindex(prim.joints1, indices);
  unindex(prim.weights0, indices);
  unindex(prim.weights1, indices);
  for (MorphTarget& t : prim.targets) {
    unindex(t.positions, indices);
    unindex(t.normals, indices);
    unindex(t.tangents, indices);
  }
  const std::size_t n = prim.positions.size();
  prim.normals.assign(n, glm::vec3(0, 0, 1));
  for (std::size_t i = 0; i + 2 < n; i += 3) {
    const glm::vec3 c =
        glm::cross(prim.positions[i + 1] - prim.positions[i], prim.positions[i + 2] - prim.positions[i]);
    const float len = glm::length(c);
    if (len > 0 && std::isfinite(len)) {
      const glm::vec3 normal = c / len;
      prim.normals[i] = prim.normals[i + 1] = prim.normals[i + 2] = normal;
    }
  }
  prim.indices.resize(n);
  for (std::size_t i = 0; i < n; ++i) prim.indices[i] = static_cast<std::uint32_t>(i);
  prim.normals_generated = true;
}

bool generate_tangents(Primitive& prim, int texcoord_set) {
  const std::vector<glm::vec2>& uv = texcoord_set == 1 ? prim.texcoords1 : prim.texcoords0;
  const std::size_t n = prim.positions.size();
  if (prim.normals.size() != n || uv.size() != n || n == 0) return false;
  std::vector<glm::vec3> du(n, glm::vec3(0)), dv(n, glm::vec3(0));
  const std::vector<std::uint32_t>& idx = prim.indices;
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    const std::uint32_t a = idx[t], b = idx[t + 1], c = idx[t + 2];
    const glm::vec3 e1 = prim.positions[b] - prim.positions[a];
    const glm::vec3 e2 = prim.positions[c] - prim.positions[a];
    const glm::vec2 w1 = uv[b] - uv[a];
    const glm::vec2 w2 = uv[c] - uv[a];
    const float det = w1.x * w2.y - w2.x * w1.y;
    if (det == 0 || !std::isfinite(det)) continue;
    // Solve [e1 e2] = [dP/du dP/dv] * [w1 w2] for the two gradients.
    const float r = 1.0f / det;
    const glm::vec3 s = (e1 * w2.y - e2 * w1.y) * r;
    const glm::vec3 u = (e2 * w1.x - e1 * w2.x) * r;
    if (!std::isfinite(s.x + s.y + s.z + u.x + u.y + u.z)) continue;
    for (std::uint32_t v : {a, b, c}) {
      du[v] += s;
      dv[v] += u;
    }
  }
  prim.tangents.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    glm::vec3 nrm = prim.normals[i];
    const float nl = glm::length(nrm);
    nrm = nl > 0 && std::isfinite(nl) ? nrm / nl : glm::vec3(0, 0, 1);
    glm::vec3 t = du[i] - nrm * glm::dot(nrm, du[i]);
    const float tl = glm::length(t);
    t = tl > 1e-20f && std::isfinite(tl) ? t / tl : any_perpendicular(nrm);
    // glTF: bitangent = cross(n, t) * w must point along -dP/dv (toward the image's top).
    const float w = glm::dot(glm::cross(nrm, t), dv[i]) > 0 ? -1.0f : 1.0f;
    prim.tangents[i] = glm::vec4(t, w);
  }
  prim.tangents_generated = true;
  return true;
}

}  // namespace flythrough

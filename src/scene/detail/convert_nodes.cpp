#include "scene/detail/converter.h"
#include "scene/detail/light_parameters.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace flythrough::detail {

Result<glm::dmat4> Converter::local_matrix(std::size_t i) {
  const tinygltf::Node& n = model_.nodes[i];
  const std::string where = indexed("nodes", i);
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) {
      return ctx_.fail(where, "matrix has " + std::to_string(n.matrix.size()) + " values, expected 16");
    }
    const glm::dmat4 out = glm::make_mat4(n.matrix.data());  // glTF stores column-major, as glm does
    scene_.nodes[i].has_matrix = true;
    scene_.nodes[i].matrix = out;
    return out;
  }
  glm::dvec3 t(0), s(1);
  glm::dquat q(1, 0, 0, 0);
  if (!n.translation.empty()) {
    if (n.translation.size() != 3) return ctx_.fail(where, "translation must have 3 values");
    t = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) return ctx_.fail(where, "rotation must have 4 values (x, y, z, w)");
    q = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    const double len = glm::length(q);
    if (!(len > 0) || !std::isfinite(len)) {
      ctx_.warn(where, "rotation quaternion has zero length; using identity");
      q = glm::dquat(1, 0, 0, 0);
    } else {
      q = q / len;  // glTF requires unit quaternions; exporters round
    }
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) return ctx_.fail(where, "scale must have 3 values");
    s = glm::dvec3(n.scale[0], n.scale[1], n.scale[2]);
  }
  SceneNode& node = scene_.nodes[i];
  node.translation = t;
  node.rotation = q;
  node.scale = s;
  return glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), s);
}

// parent[i]: the node listing node i as a child, or -1; fails on bad, self or second parents.
Result<std::vector<int>> Converter::link_parents() {
  const std::size_t n = model_.nodes.size();
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<int>& children = model_.nodes[i].children;
    for (std::size_t k = 0; k < children.size(); ++k) {
      const int c = children[k];
      const std::string where = indexed("nodes", i) + ".children[" + std::to_string(k) + "]";
      if (c < 0 || static_cast<std::size_t>(c) >= n) {
        return ctx_.fail(where, "node " + std::to_string(c) + " does not exist (" + std::to_string(n) + " nodes)");
      }
      if (static_cast<std::size_t>(c) == i) {
        return ctx_.fail(where, "cycle in the node hierarchy: node " + std::to_string(c) + " is its own child");
      }
      if (parent[static_cast<std::size_t>(c)] >= 0) {
        return ctx_.fail(where, "nodes[" + std::to_string(c) + "] already has parent nodes[" +
                                    std::to_string(parent[static_cast<std::size_t>(c)]) +
                                    "]; a glTF node has at most one parent");
      }
      parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
    }
  }
  return parent;
}

Status Converter::check_acyclic(const std::vector<int>& parent) {
  const std::size_t n = model_.nodes.size();
  // With single parents, a cycle is a parent chain that never reaches a root. Walk each chain
  // once (iteratively), marking nodes known to reach a root.
  std::vector<std::uint8_t> state(n, 0);  // 0 unknown, 1 on the current walk, 2 reaches a root
  std::vector<std::size_t> walk;
  for (std::size_t i = 0; i < n; ++i) {
    walk.clear();
    int j = static_cast<int>(i);
    while (j >= 0 && state[static_cast<std::size_t>(j)] == 0) {
      state[static_cast<std::size_t>(j)] = 1;
      walk.push_back(static_cast<std::size_t>(j));
      j = parent[static_cast<std::size_t>(j)];
    }
    if (j >= 0 && state[static_cast<std::size_t>(j)] == 1) {
      std::string chain = "nodes[" + std::to_string(j) + "]";
      int k = parent[static_cast<std::size_t>(j)];
      for (int shown = 0; k != j && shown < 8; ++shown, k = parent[static_cast<std::size_t>(k)]) {
        chain += " <- nodes[" + std::to_string(k) + "]";
      }
      chain += k == j ? " <- nodes[" + std::to_string(j) + "]" : " <- ...";
      return ctx_.fail(indexed("nodes", static_cast<std::size_t>(j)),
                       "cycle in the node hierarchy (child <- parent): " + chain);
    }
    for (std::size_t w : walk) state[w] = 2;
  }
  return {};
}

// The root nodes to draw: the chosen scene's, or every root when the file has no scenes.
Result<std::vector<int>> Converter::choose_roots(const std::vector<int>& parent) {
  const std::size_t n = model_.nodes.size();
  std::vector<int> roots;
  const int scene_count = static_cast<int>(model_.scenes.size());
  scene_.scene_count = scene_count;
  const int requested = ctx_.options.scene_index;
  if (model_.defaultScene >= scene_count || model_.defaultScene < -1) {
    return ctx_.fail("scene", "default scene " + std::to_string(model_.defaultScene) + " does not exist (" +
                                  std::to_string(scene_count) + " scenes)");
  }
  if (requested >= 0 && requested >= scene_count) {
    return ctx_.fail("scenes", "scene " + std::to_string(requested) + " was requested but the file has " +
                                   std::to_string(scene_count) + " scene" + (scene_count == 1 ? "" : "s"));
  }
  if (scene_count == 0) {
    scene_.scene_index = -1;
    for (std::size_t i = 0; i < n; ++i)
      if (parent[i] < 0) roots.push_back(static_cast<int>(i));
    if (n > 0) ctx_.warn("scenes", "the file has no scenes; drawing every root node");
  } else {
    const int s = requested >= 0 ? requested : std::max(model_.defaultScene, 0);
    scene_.scene_index = s;
    const std::vector<int>& nodes = model_.scenes[static_cast<std::size_t>(s)].nodes;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const int r = nodes[k];
      const std::string where = indexed("scenes", static_cast<std::size_t>(s)) + ".nodes[" + std::to_string(k) + "]";
      if (r < 0 || static_cast<std::size_t>(r) >= n) {
        return ctx_.fail(where, "node " + std::to_string(r) + " does not exist (" + std::to_string(n) + " nodes)");
      }
      if (parent[static_cast<std::size_t>(r)] >= 0) {
        return ctx_.fail(where, "nodes[" + std::to_string(r) + "] is a child of nodes[" +
                                    std::to_string(parent[static_cast<std::size_t>(r)]) + "], not a root");
      }
      roots.push_back(r);
    }
  }
  return roots;
}

Status Converter::walk_nodes(const std::vector<int>& roots) {
  const std::size_t n = model_.nodes.size();
  // Depth-first, iteratively (hierarchies may be arbitrarily deep): world = parent world * local.
  mesh_map_.assign(model_.meshes.size(), kNotConverted);
  std::vector<glm::dmat4> world(n);
  std::vector<std::uint8_t> reached(n, 0);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  for (int r : roots) {
    if (reached[static_cast<std::size_t>(r)]) {
      return ctx_.fail(indexed("scenes", static_cast<std::size_t>(std::max(scene_.scene_index, 0))),
                       "lists nodes[" + std::to_string(r) + "] more than once");
    }
    reached[static_cast<std::size_t>(r)] = 1;
    const Result<glm::dmat4> local = local_matrix(static_cast<std::size_t>(r));
    if (!local) return fail(local.error());
    world[static_cast<std::size_t>(r)] = *local;
  }
  while (!stack.empty()) {
    const std::size_t i = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    ++scene_.stats.nodes;
    if (!finite(world[i])) return ctx_.fail(indexed("nodes", i), "world transform is not finite");
    if (Status s = visit(i, world[i]); !s) return s;
    scene_.nodes[i].reached = true;  // visit() has set node_world[i]
    const std::vector<int>& children = model_.nodes[i].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      const std::size_t c = static_cast<std::size_t>(*it);
      reached[c] = 1;
      const Result<glm::dmat4> local = local_matrix(c);
      if (!local) return fail(local.error());
      world[c] = world[i] * *local;
      stack.push_back(*it);
    }
  }
  return {};
}

// Scene::nodes before the walk fills their transforms: names, links and meshes.
void Converter::record_nodes(const std::vector<int>& parent) {
  const std::size_t n = model_.nodes.size();
  scene_.nodes.assign(n, SceneNode{});
  scene_.node_world.assign(n, glm::mat4(1.0f));
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = model_.nodes[i];
    SceneNode& out = scene_.nodes[i];
    out.name = node.name.empty() ? indexed("nodes", i) : node.name;
    out.parent = parent[i];
    out.children = node.children;
    out.mesh = node.mesh;
  }
}

Status Converter::hierarchy() {
  const Result<std::vector<int>> parent = link_parents();
  if (!parent) return fail(parent.error());
  if (Status s = check_acyclic(*parent); !s) return s;
  const Result<std::vector<int>> roots = choose_roots(*parent);
  if (!roots) return fail(roots.error());
  record_nodes(*parent);  // also the rest pose's node_world, identity until the walk reaches a node
  visited_.assign(model_.nodes.size(), 0);
  scene_.root_nodes = *roots;
  return walk_nodes(*roots);
}

Status Converter::visit(std::size_t i, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[i];
  const std::string where = indexed("nodes", i);
  scene_.node_world[i] = glm::mat4(world);
  visited_[i] = 1;
  // Entries past 1e15 (a scale of 1e300) overflow float or leave no precision for the vertices.
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!(std::abs(world[c][r]) <= 1e15)) {
        return ctx_.fail(where, "world transform has an entry of " + short_number(world[c][r]) +
                                    " (translation, scale or matrix too large: the limit is 1e15)");
      }
    }
  }
  if (node.mesh >= 0) {
    if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) {
      return ctx_.fail(where + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist (" +
                                            std::to_string(model_.meshes.size()) + " meshes)");
    }
    const Result<int> mesh = convert_mesh(static_cast<std::size_t>(node.mesh));
    if (!mesh) return fail(mesh.error());
    const bool flips = glm::determinant(world) < 0;
    Result<std::vector<glm::mat4>> instances = node_instances(i);
    if (!instances) return fail(instances.error());
    const Mesh& converted = scene_.meshes[static_cast<std::size_t>(*mesh)];
    // One copy of the instance matrices per primitive drawn (node_instances charged the first).
    const std::size_t copies = converted.primitives.empty() ? 0 : converted.primitives.size() - 1;
    if (Status charged = ctx_.charge(copies * instances->size() * sizeof(glm::mat4), where,
                                     "the instance matrices of " + std::to_string(copies + 1) + " primitives");
        !charged) {
      return charged;
    }
    for (int p : converted.primitives) {
      DrawInstance d;
      d.primitive = p;
      d.node = static_cast<int>(i);
      d.node_name = node.name;
      d.world = glm::mat4(world);
      d.flips_winding = flips;
      d.instances = p == converted.primitives.back() ? std::move(*instances) : *instances;
      if (Status s = deform_draw(i, converted, d); !s) return s;
      scene_.draws.push_back(std::move(d));
    }
  }
  if (node.camera >= 0)
    if (Status s = camera(i, world); !s) return s;
  const auto lp = node.extensions.find("KHR_lights_punctual");
  if (lp != node.extensions.end()) return light(i, lp->second, world);
  return {};
}

Status Converter::camera(std::size_t i, const glm::dmat4& world) {
  const tinygltf::Node& node = model_.nodes[i];
  const std::string where = indexed("nodes", i) + ".camera";
  if (static_cast<std::size_t>(node.camera) >= model_.cameras.size()) {
    return ctx_.fail(where, "camera " + std::to_string(node.camera) + " does not exist (" +
                                std::to_string(model_.cameras.size()) + " cameras)");
  }
  const tinygltf::Camera& c = model_.cameras[static_cast<std::size_t>(node.camera)];
  SceneCamera out;
  out.name = c.name.empty() ? indexed("cameras", static_cast<std::size_t>(node.camera)) : c.name;
  if (c.type == "perspective") {
    out.type = SceneCamera::Type::Perspective;
    out.yfov = static_cast<float>(c.perspective.yfov);
    out.aspect_ratio = static_cast<float>(c.perspective.aspectRatio);
    out.znear = static_cast<float>(c.perspective.znear);
    out.zfar = static_cast<float>(c.perspective.zfar);
  } else if (c.type == "orthographic") {
    out.type = SceneCamera::Type::Orthographic;
    out.xmag = static_cast<float>(c.orthographic.xmag);
    out.ymag = static_cast<float>(c.orthographic.ymag);
    out.znear = static_cast<float>(c.orthographic.znear);
    out.zfar = static_cast<float>(c.orthographic.zfar);
  } else {
    ctx_.warn(indexed("cameras", static_cast<std::size_t>(node.camera)),
              "type '" + c.type + "' is not supported; camera ignored");
    return {};
  }
  out.world = glm::mat4(world);
  out.position = glm::vec3(world[3]);
  const glm::dmat3 basis(world);
  out.forward = unit_or(basis * glm::dvec3(0, 0, -1), glm::vec3(0, 0, -1));
  const glm::dvec3 up = basis * glm::dvec3(0, 1, 0);
  out.up = unit_or(up - glm::dvec3(out.forward) * glm::dot(up, glm::dvec3(out.forward)), glm::vec3(0, 1, 0));
  scene_.cameras.push_back(std::move(out));
  return {};
}

Status Converter::light(std::size_t i, const tinygltf::Value& ext, const glm::dmat4& world) {
  const std::string where = indexed("nodes", i) + ".extensions.KHR_lights_punctual";
  const std::optional<int> index = integer(member(ext, "light"));
  if (!index) return ctx_.fail(where, "light must be an integer index");
  if (*index < 0 || static_cast<std::size_t>(*index) >= model_.lights.size()) {
    return ctx_.fail(where, "light " + std::to_string(*index) + " does not exist (" +
                                std::to_string(model_.lights.size()) + " lights)");
  }
  const tinygltf::Light& l = model_.lights[static_cast<std::size_t>(*index)];
  const std::string lwhere = "extensions.KHR_lights_punctual.lights[" + std::to_string(*index) + "]";
  Light out;
  out.name = l.name.empty() ? lwhere : l.name;
  out.node = static_cast<int>(i);
  if (l.type == "point") out.type = Light::Type::Point;
  else if (l.type == "spot") out.type = Light::Type::Spot;
  else if (l.type == "directional") out.type = Light::Type::Directional;
  else {
    ctx_.warn(lwhere, "type '" + l.type + "' is not point, spot or directional; light ignored");
    return {};
  }
  // Warned once per light, however many nodes place it.
  lights_warned_.resize(model_.lights.size(), 0);
  light_parameters(l, lwhere, ctx_, !lights_warned_[static_cast<std::size_t>(*index)], out);
  lights_warned_[static_cast<std::size_t>(*index)] = 1;
  out.position = glm::vec3(world[3]);
  out.direction = unit_or(glm::dmat3(world) * glm::dvec3(0, 0, -1), glm::vec3(0, 0, -1));
  scene_.lights.push_back(std::move(out));
  return {};
}
}  // namespace flythrough::detail

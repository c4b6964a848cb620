// Scene: a glTF 2.0 scene decoded into flythrough's own plain types, ready to upload and draw. The
// loader (load_scene.h) fills it; nothing outside src/scene sees tinygltf. Geometry is always
// triangle lists of float attributes with uint32 indices; the node hierarchy is flattened into draw
// instances with world matrices; lights and cameras are in world space.
//
//   auto result = flythrough::load_scene("scenes/city/city.gltf", {});
//   if (!result) { std::cerr << result.error().message() << "\n"; return 1; }
//   const flythrough::Scene& scene = *result;
//   for (const flythrough::DrawInstance& draw : scene.draws) {
//     const flythrough::Primitive& prim = scene.primitives[draw.primitive];
//     const flythrough::Material& mat = scene.materials[prim.material];  // always a valid index
//     // upload prim.positions / prim.normals / ... once, draw with draw.world; flip the front face
//     // when draw.flips_winding
//   }
//
// Stable interface: the renderer is written against it; change it only by adding.
#pragma once

#include "scene/animation.h"

#include <glm/common.hpp>
#include <glm/ext/vector_uint4_sized.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace flythrough {

// Axis-aligned box. Empty (min > max) until a point is added.
struct Aabb {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{-std::numeric_limits<float>::max()};

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void add(const Aabb& b) {
    if (!b.empty()) {
      add(b.min);
      add(b.max);
    }
  }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return empty() ? glm::vec3(0) : max - min; }
};

// One morph target of a primitive: per-vertex deltas added with the target's weight; an absent
// attribute is empty (the others have the primitive's vertex count).
struct MorphTarget {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec3> tangents;  // xyz deltas; glTF morph targets never move the handedness
  Aabb bounds;                      // box of the position deltas (empty without positions)
};

// One drawable piece of a mesh: an indexed triangle list. Attribute arrays that are present all
// have the same length (the vertex count); absent ones are empty.
struct Primitive {
  std::string name;                    // "<mesh name>#<primitive index>"
  int mesh = -1;                       // index into Scene::meshes
  int material = 0;                    // index into Scene::materials; always valid
  std::vector<glm::vec3> positions;    // always present
  std::vector<glm::vec3> normals;      // always present (computed flat when the file has none)
  std::vector<glm::vec4> tangents;     // xyz + handedness w = +-1; present when the file has them
                                       // or the material has a normal map (then generated)
  std::vector<glm::vec2> texcoords0;   // TEXCOORD_0, glTF convention (v down, origin top-left)
  std::vector<glm::vec2> texcoords1;   // TEXCOORD_1
  std::vector<glm::vec4> colors0;      // COLOR_0 as linear RGBA (vec3 colors get alpha 1)
  std::vector<std::uint32_t> indices;  // triangle list, 3 per triangle, each < positions.size()
  // Skinning (JOINTS_n / WEIGHTS_n): joint indices into the drawing node's Skin::joints, weights
  // summing to 1 over all 8 (the loader renormalizes); set 1 is empty when the file has only set 0.
  std::vector<glm::u16vec4> joints0, joints1;
  std::vector<glm::vec4> weights0, weights1;
  std::vector<MorphTarget> targets;  // morph targets, in the file's order
  Aabb bounds;                       // local space, over the referenced vertices
  bool normals_generated = false;    // true when normals were computed (flat, vertices un-indexed)
  bool tangents_generated = false;   // true when tangents were computed from UVs

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// A glTF mesh: a name and its primitives (points/lines primitives are dropped with a warning).
struct Mesh {
  std::string name;
  std::vector<int> primitives;  // indices into Scene::primitives
  std::vector<float> weights;   // default morph weights (one per target; zeros when the file has none)
};

// A glTF skin: the joints (glTF node indices) and their inverse bind matrices (identity when the
// file has none). jointMatrix[k] = node_world[joints[k]] * inverse_bind[k].
struct Skin {
  std::string name;
  std::vector<int> joints;
  std::vector<glm::mat4> inverse_bind;  // one per joint
  int skeleton = -1;                    // the skeleton root node, -1 when not given (informative)
};

// KHR_texture_transform. uv' = T(offset) * R(rotation) * S(scale) * uv, applied to the slot's UVs.
struct TextureTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  // radians, counter-clockwise in glTF's v-down UV space
  glm::vec2 scale{1.0f};
};

// The 3x3 matrix of a texture transform, for a shader: uv' = (m * vec3(uv, 1)).xy, with
// R = [cos r, sin r; -sin r, cos r] (rows), i.e. u' = cos r u + sin r v, v' = -sin r u + cos r v:
// counter-clockwise with v pointing down, as the TextureTransformTest sample model and the
// Khronos sample viewer, three.js and Babylon.js read it (glTF issue #1563 on the README listing).
glm::mat3 texture_transform_matrix(const TextureTransform& t);

// A material's reference to a texture. Color space follows the slot: base color and emissive are
// sRGB, metallic-roughness, normal and occlusion are linear.
struct TextureSlot {
  int texture = -1;  // index into Scene::textures; -1 = no texture
  int texcoord = 0;  // UV set to sample (0 or 1), after KHR_texture_transform's texCoord override
  std::optional<TextureTransform> transform;  // KHR_texture_transform, when present

  bool present() const { return texture >= 0; }
};

enum class AlphaMode { Opaque, Mask, Blend };

// The KHR_materials_* extensions a material may carry (material_extensions.h tells how they are
// drawn). Each is present only when the file gives it; absent means the glTF 2.0 core material.
// Texture channels follow the extensions' specs; the sRGB ones are named so.
struct Clearcoat {  // KHR_materials_clearcoat
  float factor = 0.0f;
  TextureSlot texture;  // R
  float roughness = 0.0f;
  TextureSlot roughness_texture;  // G
  TextureSlot normal_texture;     // tangent-space normal of the coat
  float normal_scale = 1.0f;
};
struct Specular {  // KHR_materials_specular
  float factor = 1.0f;
  TextureSlot texture;        // A
  glm::vec3 color{1.0f};      // linear
  TextureSlot color_texture;  // RGB, sRGB
};
struct Sheen {                // KHR_materials_sheen
  glm::vec3 color{0.0f};      // linear
  TextureSlot color_texture;  // RGB, sRGB
  float roughness = 0.0f;
  TextureSlot roughness_texture;  // A
};
struct Transmission {  // KHR_materials_transmission
  float factor = 0.0f;
  TextureSlot texture;  // R
};
struct Volume {                                                         // KHR_materials_volume
  float thickness = 0.0f;                                               // in the mesh's own (local) units
  TextureSlot thickness_texture;                                        // G
  float attenuation_distance = std::numeric_limits<float>::infinity();  // world units
  glm::vec3 attenuation_color{1.0f};
};
struct Iridescence {  // KHR_materials_iridescence
  float factor = 0.0f;
  TextureSlot texture;  // R
  float ior = 1.3f;
  float thickness_min = 100.0f;  // nanometres
  float thickness_max = 400.0f;
  TextureSlot thickness_texture;  // G, between min and max
};
struct Anisotropy {  // KHR_materials_anisotropy
  float strength = 0.0f;
  float rotation = 0.0f;  // radians, counter-clockwise from the tangent
  TextureSlot texture;    // RG direction in tangent space, B strength
};

// Metallic-roughness PBR material, glTF defaults.
struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};
  TextureSlot base_color_texture;
  float metallic_factor = 1.0f;
  float roughness_factor = 1.0f;
  TextureSlot metallic_roughness_texture;  // B = metallic, G = roughness
  TextureSlot normal_texture;
  float normal_scale = 1.0f;
  TextureSlot occlusion_texture;  // R = occlusion
  float occlusion_strength = 1.0f;
  TextureSlot emissive_texture;
  glm::vec3 emissive_factor{0.0f};
  float emissive_strength = 1.0f;  // KHR_materials_emissive_strength multiplier
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  // used with AlphaMode::Mask
  bool double_sided = false;
  bool unlit = false;       // KHR_materials_unlit
  bool is_default = false;  // the loader's stand-in for primitives without material
  float ior = 1.5f;         // KHR_materials_ior (1.5 = the core material's F0 0.04)
  bool has_ior = false;     // the file gives KHR_materials_ior
  std::optional<Clearcoat> clearcoat;
  std::optional<Specular> specular;
  std::optional<Sheen> sheen;
  std::optional<Transmission> transmission;
  std::optional<Volume> volume;  // drawn only with transmission (the spec's rule)
  std::optional<Iridescence> iridescence;
  std::optional<Anisotropy> anisotropy;  // read, not drawn yet (the loader still warns)
};

// GL enum values, as glTF stores them, so a renderer can pass them straight to glTexParameteri.
enum class Wrap : std::uint32_t { Repeat = 10497, ClampToEdge = 33071, MirroredRepeat = 33648 };
enum class Filter : std::uint32_t {
  Nearest = 9728,
  Linear = 9729,
  NearestMipmapNearest = 9984,
  LinearMipmapNearest = 9985,
  NearestMipmapLinear = 9986,
  LinearMipmapLinear = 9987,
};

struct Sampler {
  Wrap wrap_s = Wrap::Repeat;
  Wrap wrap_t = Wrap::Repeat;
  Filter min_filter = Filter::LinearMipmapLinear;  // glTF leaves it to the viewer when unset
  Filter mag_filter = Filter::Linear;
};

// Decoded pixels: RGBA8, rows top to bottom (glTF's UV origin is the top-left corner).
struct SceneImage {
  std::string name;  // the glTF image name, else its URI, else "images[i]"
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;  // width * height * 4 bytes
  bool is_fallback = false;         // true: the image was missing or undecodable, this is the
                                    // 8x8 magenta/black checker that stands in for it
};

struct Texture {
  std::string name;
  int image = 0;  // index into Scene::images; always valid
  Sampler sampler;
};

// A primitive placed in the world by a node.
struct DrawInstance {
  int primitive = 0;           // index into Scene::primitives
  int node = -1;               // the glTF node index, for names and debugging
  std::string node_name;       // that node's name ("" when it has none): the dataset passes' id table
  glm::mat4 world{1.0f};       // local-to-world
  bool flips_winding = false;  // det(world) < 0: front faces wind clockwise; the renderer flips
  int skin = -1;               // index into Scene::skins: vertices are skinned, `world` is not used
  std::vector<float> weights;  // morph weights (the node's, else the mesh's); empty without targets
  // EXT_mesh_gpu_instancing: per-instance TRS matrices, drawn as world * instance; empty = one plain draw.
  std::vector<glm::mat4> instances;
};

struct SceneCamera {
  enum class Type { Perspective, Orthographic };
  std::string name;
  Type type = Type::Perspective;
  float yfov = 0.8f;          // radians, perspective
  float aspect_ratio = 0.0f;  // 0 = not given: use the viewport's
  float znear = 0.01f;
  float zfar = 0.0f;                     // 0 = infinite (perspective only)
  float xmag = 1.0f, ymag = 1.0f;        // orthographic half extents
  glm::mat4 world{1.0f};                 // camera-to-world; the camera looks down its local -Z, +Y up
  glm::vec3 position{0.0f};              // world
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // world, unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // world, unit
};

// KHR_lights_punctual light placed by a node. Spot and directional lights shine along the node's
// local -Z axis.
struct Light {
  enum class Type { Point, Spot, Directional };
  std::string name;
  Type type = Type::Point;
  glm::vec3 color{1.0f};                    // linear RGB
  float intensity = 1.0f;                   // candela (point, spot) or lux (directional)
  float range = 0.0f;                       // 0 = infinite
  float inner_cone_angle = 0.0f;            // radians, spot
  float outer_cone_angle = 0.78539816339f;  // radians, spot (glTF default pi/4)
  glm::vec3 position{0.0f};                 // world
  glm::vec3 direction{0.0f, 0.0f, -1.0f};   // world, unit
  int node = -1;
};

// What was loaded, for logs and `info` output.
struct SceneStats {
  std::size_t nodes = 0;  // nodes reached from the loaded scene
  std::size_t meshes = 0;
  std::size_t primitives = 0;        // triangle primitives kept
  std::size_t triangles = 0;         // summed over draw instances (what a frame draws)
  std::size_t unique_triangles = 0;  // summed over primitives (what is stored)
  std::size_t vertices = 0;          // summed over primitives
  std::size_t materials = 0;
  std::size_t textures = 0;
  std::size_t images = 0;
  std::size_t fallback_images = 0;
  std::size_t draws = 0;
  std::size_t lights = 0;
  std::size_t cameras = 0;
  std::size_t animations = 0;
  std::size_t skipped_primitives = 0;  // points/lines or otherwise dropped (each has a warning)
  std::vector<std::string> extensions_used;
  std::vector<std::string> extensions_required;
  double load_seconds = 0;  // wall time of the whole load
};

struct Scene {
  std::string source;   // the file it came from (or the name given to load_scene_from_memory)
  int scene_index = 0;  // which glTF scene was loaded (-1: the file has none; all roots drawn)
  int scene_count = 0;  // how many scenes the file has
  std::vector<Primitive> primitives;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<SceneImage> images;
  std::vector<DrawInstance> draws;
  std::vector<Skin> skins;
  std::vector<glm::mat4> node_world;  // rest-pose world matrix per glTF node (identity when unreached)
  std::vector<SceneCamera> cameras;
  std::vector<Light> lights;
  std::vector<SceneNode> nodes;       // every glTF node, by glTF index (scene/animation.h)
  std::vector<int> root_nodes;        // the roots drawn, in the scene's order
  std::vector<Animation> animations;  // by glTF animation index
  std::vector<std::string> variants;  // KHR_materials_variants names, in file order
  Aabb bounds;                        // world AABB of all drawn geometry
  SceneStats stats;
};

}  // namespace flythrough

// The Converter behind convert_model (internal to src/scene): one object per load that turns a
// tinygltf::Model into our Scene, stage by stage. Its methods live in convert.cpp (extensions, images,
// textures, totals), convert_materials.cpp, convert_material_extensions.cpp (KHR_materials_*),
// convert_nodes.cpp (hierarchy, cameras, lights), convert_meshes.cpp (primitives), convert_skins.cpp
// and convert_animations.cpp. Every stage returns a Status (or a Result where it makes a value) and
// stops at its first error, which the caller returns as it is.
//
//   Converter converter(ctx, model, image_warned, scene);
//   if (Status s = converter.run(); !s) return s;
#pragma once

#include "base/error.h"
#include "scene/detail/accessor.h"
#include "scene/detail/draco.h"
#include "scene/detail/load_context.h"
#include "scene/detail/tinygltf_config.h"
#include "scene/geometry.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flythrough::detail {

// Small readers of tinygltf values shared by the stages.
const tinygltf::Value* member(const tinygltf::Value& v, const char* key);  // null when absent
std::optional<double> number(const tinygltf::Value* v);
// A JSON integer that fits in int (tinygltf's own cast would overflow on huge values).
std::optional<int> integer(const tinygltf::Value* v);
bool finite(const glm::dmat4& m);
std::string short_number(double v);  // "1e+300": %g, for messages about out-of-range values
// Largest |coordinate| of a world-space vertex we draw: the camera math squares coordinates in float
// (max 3.4e38), so 1e18 leaves room; a larger scene is refused rather than drawn as NaN.
inline constexpr double kMaxWorldCoordinate = 1e18;
glm::vec3 unit_or(const glm::dvec3& v, const glm::vec3& fallback);  // v normalized, or fallback

class Converter {
 public:
  Converter(LoadContext& ctx, tinygltf::Model& model, const std::vector<bool>& image_warned, Scene& scene)
      : ctx_(ctx), model_(model), image_warned_(image_warned), scene_(scene) {}

  // The stages in order; the first that fails ends the conversion.
  Status run() {
    for (Status (Converter::*stage)() :
         {&Converter::asset, &Converter::extensions, &Converter::variants, &Converter::images, &Converter::textures,
          &Converter::materials, &Converter::hierarchy, &Converter::skins, &Converter::animations,
          &Converter::finish}) {
      if (Status s = (this->*stage)(); !s) return s;
    }
    return {};
  }

 private:
  // A primitive's vertex data before its index stream is known.
  struct PrimitiveSource {
    std::optional<DracoGeometry> draco;
    std::vector<std::uint32_t> raw;  // index stream in the primitive's topology (Draco faces)
    std::size_t vertex_count = 0;
  };

  // convert.cpp
  Status asset();
  Status extensions();
  Status images();
  int shared_fallback_image();
  Status sampler(int index, const std::string& user, Sampler& out);
  Status textures();
  Status finish();
  Status deformed_scene_bounds(const DrawInstance& d);

  // convert_materials.cpp
  template <typename Info>
  Status slot(const Info& info, const std::string& where, TextureSlot& out);
  Status factors(const std::vector<double>& v, std::size_t n, const std::string& where, float* dst);
  Status core_slots(const tinygltf::Material& m, const std::string& where, Material& out);
  Status materials();
  int default_material();

  // convert_material_extensions.cpp
  void ext_number(const tinygltf::Value& ext, const char* key, double lo, double hi, const std::string& where,
                  float& value);
  void ext_color(const tinygltf::Value& ext, const char* key, double hi, const std::string& where, glm::vec3& value);
  Status ext_texture(const tinygltf::Value& ext, const char* key, const std::string& where, TextureSlot& out,
                     float* scale = nullptr);
  Status clearcoat(const tinygltf::Value& x, const std::string& where, Material& out);
  Status specular(const tinygltf::Value& x, const std::string& where, Material& out);
  Status sheen(const tinygltf::Value& x, const std::string& where, Material& out);
  Status transmission(const tinygltf::Value& x, const std::string& where, Material& out);
  Status volume(const tinygltf::Value& x, const std::string& where, Material& out);
  Status iridescence(const tinygltf::Value& x, const std::string& where, Material& out);
  Status anisotropy(const tinygltf::Value& x, const std::string& where, Material& out);
  Status material_extensions(const tinygltf::Material& m, const std::string& where, Material& out);

  // convert_texture_sources.cpp
  int texture_source(const tinygltf::Texture& t, const std::string& where);

  // convert_variants.cpp
  Status variants();
  Result<int> variant_material(const tinygltf::Primitive& tp, const std::string& where, int material);

  // convert_nodes.cpp
  Result<glm::dmat4> local_matrix(std::size_t i);
  Result<std::vector<int>> link_parents();
  Status check_acyclic(const std::vector<int>& parent);
  Result<std::vector<int>> choose_roots(const std::vector<int>& parent);
  Status walk_nodes(const std::vector<int>& roots);
  void record_nodes(const std::vector<int>& parent);
  Status hierarchy();
  Status visit(std::size_t i, const glm::dmat4& world);
  Status camera(std::size_t i, const glm::dmat4& world);
  Status light(std::size_t i, const tinygltf::Value& ext, const glm::dmat4& world);

  // convert_animations.cpp
  Status sampler_times(const tinygltf::AnimationSampler& s, const std::string& where, AnimationSampler& out);
  Result<AnimationSampler> animation_sampler(const tinygltf::AnimationSampler& s, AnimationPath path,
                                             const std::string& where);
  Result<bool> check_channel(const tinygltf::AnimationChannel& c, std::size_t a, const std::string& where);
  Status animation(std::size_t a);
  Status animations();

  // convert_meshes.cpp
  static constexpr int kNotConverted = -2;
  Result<int> convert_mesh(std::size_t m);
  template <int N>
  Status read_attribute(const tinygltf::Primitive& tp, const char* name, AccessorUse use, std::size_t vertex_count,
                        const std::string& where, std::vector<glm::vec<N, float>>& out, const DracoGeometry* draco);
  Result<std::optional<Topology>> primitive_topology(const tinygltf::Primitive& tp, const std::string& where);
  Result<std::optional<PrimitiveSource>> primitive_source(const tinygltf::Primitive& tp, const std::string& where);
  Status primitive_attributes(const tinygltf::Primitive& tp, const std::string& where, const PrimitiveSource& source,
                              Primitive& prim);
  Status primitive_indices(const tinygltf::Primitive& tp, const std::string& where, Topology topology,
                           PrimitiveSource& source, Primitive& prim);
  Status primitive_shading(const std::string& where, Primitive& prim);
  Result<int> convert_primitive(std::size_t m, std::size_t p, const std::string& mesh_name);

  // convert_skins.cpp
  Result<std::vector<float>> read_floats(int accessor, AccessorUse use, const std::string& user, std::size_t count,
                                         int components);
  Status normalize_weights(const std::string& where, Primitive& prim);
  Status skin_attributes(const tinygltf::Primitive& tp, const std::string& where, std::size_t vertex_count,
                         const DracoGeometry* draco, Primitive& prim);
  Status morph_targets(const tinygltf::Primitive& tp, const std::string& where, std::size_t vertex_count,
                       Primitive& prim);
  Status mesh_weights(std::size_t m, Mesh& mesh);
  std::vector<float> fitted_weights(const std::vector<double>& given, std::size_t targets, const std::string& where,
                                    const std::vector<float>& fallback);
  Result<std::vector<glm::mat4>> node_instances(std::size_t i);
  Result<Skin> skin(std::size_t s, const std::vector<std::uint8_t>& reached);
  Status check_draw_joints(DrawInstance& d);
  Status skins();
  Status deform_draw(std::size_t i, const Mesh& mesh, DrawInstance& d);

  LoadContext& ctx_;
  tinygltf::Model& model_;
  const std::vector<bool>& image_warned_;
  Scene& scene_;
  std::vector<int> mesh_map_;
  int default_material_ = -1;
  int variant_ = -1;  // index of SceneLoadOptions::variant in Scene::variants; -1: none asked
  int fallback_index_ = -1;
  std::vector<std::uint8_t> visited_;        // per glTF node: reached from the drawn scene
  std::vector<std::uint8_t> lights_warned_;  // per KHR_lights_punctual light: its parameters were checked
  bool warned_pointer_ = false;              // KHR_animation_pointer, warned once
  bool warned_basisu_ = false;
};

}  // namespace flythrough::detail

#include "render/gpu_scene.h"

#include <glm/matrix.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>

namespace flythrough {

namespace {

constexpr int kMaxErrorsDrained = 64;  // bounded in case of a lost context

bool uses_mipmaps(Filter min_filter) { return min_filter != Filter::Nearest && min_filter != Filter::Linear; }

// Halves an RGBA8 image with a 2x2 box filter (odd last rows/columns are folded into the previous).
void halve_image(int& width, int& height, std::vector<std::uint8_t>& rgba) {
  const int w = std::max(1, width / 2), h = std::max(1, height / 2);
  std::vector<std::uint8_t> out(std::size_t(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int x0 = std::min(2 * x, width - 1), x1 = std::min(2 * x + 1, width - 1);
      const int y0 = std::min(2 * y, height - 1), y1 = std::min(2 * y + 1, height - 1);
      for (int c = 0; c < 4; ++c) {
        const auto at = [&](int px, int py) { return int(rgba[(std::size_t(py) * width + px) * 4 + c]); };
        out[(std::size_t(y) * w + x) * 4 + c] =
            static_cast<std::uint8_t>((at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1) + 2) / 4);
      }
    }
  }
  width = w;
  height = h;
  rgba = std::move(out);
}

// A material's texture slots in slot order, each with whether it holds color (sRGB) data.
std::array<std::pair<const TextureSlot*, bool>, pbr::kMaterialSlotCount> material_slots(const Material& m) {
  return {{{&m.base_color_texture, true},
           {&m.metallic_roughness_texture, false},
           {&m.normal_texture, false},
           {&m.occlusion_texture, false},
           {&m.emissive_texture, true}}};
}

// Which GL texture an (image, sRGB) pair became, and whether it has mipmaps.
struct ImageUse {
  bool mipmaps = false;
  int index = -1;  // into GpuScene::textures
};
using ImageUses = std::map<std::pair<int, bool>, ImageUse>;

// The (image, color space) pairs the materials use, with mipmaps when any sampler reading one
// filters between levels.
ImageUses find_image_uses(const Scene& scene) {
  ImageUses uses;
  for (const Material& m : scene.materials) {
    const auto add = [&](const TextureSlot* slot, bool srgb) {
      if (!slot->present()) return;
      const Texture& t = scene.textures[slot->texture];
      ImageUse& use = uses[{t.image, srgb}];
      use.mipmaps = use.mipmaps || uses_mipmaps(t.sampler.min_filter);
    };
    for (const auto& [slot, srgb] : material_slots(m)) add(slot, srgb);
    for (const auto& [slot, srgb] : material_extension_slots(m)) add(slot, srgb);
  }
  return uses;
}

void upload_textures(GlContext& context, const Scene& scene, ImageUses& uses, std::vector<GlTexture>& textures,
                     std::vector<std::string>& warnings) {
  const GladGLContext& gl = context.gl();
  const int max_texture = gl_get_integer(gl, GL_MAX_TEXTURE_SIZE);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  for (auto& [key, use] : uses) {
    const SceneImage& image = scene.images[key.first];
    int w = image.width, h = image.height;
    std::vector<std::uint8_t> scaled;
    const std::uint8_t* pixels = image.rgba8.data();
    if (w > max_texture || h > max_texture) {
      scaled = image.rgba8;
      while (w > max_texture || h > max_texture) halve_image(w, h, scaled);
      pixels = scaled.data();
      warnings.push_back("images[" + std::to_string(key.first) + "] \"" + image.name +
                         "\": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " is larger than GL_MAX_TEXTURE_SIZE " + std::to_string(max_texture) + ", drawn at " +
                         std::to_string(w) + "x" + std::to_string(h));
    }
    GlTexture tex(context);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    gl.TexImage2D(GL_TEXTURE_2D, 0, key.second ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  pixels);
    if (use.mipmaps) {
      gl.GenerateMipmap(GL_TEXTURE_2D);
    } else {
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // complete without mip levels
    }
    use.index = static_cast<int>(textures.size());
    textures.push_back(std::move(tex));
  }
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

// One sampler object per distinct glTF sampler state; returns each scene texture's sampler index.
std::vector<int> upload_samplers(GlContext& context, const Scene& scene, GpuScene& gpu) {
  const GladGLContext& gl = context.gl();
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>, int> sampler_index;
  std::vector<int> texture_sampler(scene.textures.size(), 0);
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Sampler& s = scene.textures[i].sampler;
    const auto key =
        std::make_tuple(static_cast<std::uint32_t>(s.wrap_s), static_cast<std::uint32_t>(s.wrap_t),
                        static_cast<std::uint32_t>(s.min_filter), static_cast<std::uint32_t>(s.mag_filter));
    auto [it, inserted] = sampler_index.try_emplace(key, static_cast<int>(gpu.samplers.size()));
    if (inserted) {
      GlSampler sampler(context);
      // glTF magnification takes only NEAREST or LINEAR; a mipmap mode there means its base mode.
      GLint mag = static_cast<GLint>(s.mag_filter);
      if (mag == GL_NEAREST_MIPMAP_NEAREST || mag == GL_NEAREST_MIPMAP_LINEAR) mag = GL_NEAREST;
      if (mag == GL_LINEAR_MIPMAP_NEAREST || mag == GL_LINEAR_MIPMAP_LINEAR) mag = GL_LINEAR;
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(s.wrap_s));
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(s.wrap_t));
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(s.min_filter));
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_MAG_FILTER, mag);
      gpu.samplers.push_back(std::move(sampler));
      gpu.sampler_mipmapped.push_back(uses_mipmaps(s.min_filter));
    }
    texture_sampler[i] = it->second;
  }
  return texture_sampler;
}

GpuMaterial make_material(const Scene& scene, const Material& m, const GpuScene& gpu, const ImageUses& uses,
                          const std::vector<int>& texture_sampler) {
  GpuMaterial g;
  g.base_color_factor = m.base_color_factor;
  g.metallic = m.metallic_factor;
  g.roughness = m.roughness_factor;
  g.normal_scale = m.normal_scale;
  g.occlusion_strength = m.occlusion_strength;
  g.emissive = m.emissive_factor * m.emissive_strength;
  g.alpha_cutoff = m.alpha_cutoff;
  g.double_sided = m.double_sided;
  g.alpha_mode = m.alpha_mode;
  const auto slots = material_slots(m);
  for (int k = 0; k < pbr::kMaterialSlotCount; ++k) {
    const TextureSlot& slot = *slots[k].first;
    g.uv_transforms[k] = slot.transform ? texture_transform_matrix(*slot.transform) : glm::mat3(1.0f);
    g.uv_sets[k] = slot.texcoord;
    if (!slot.present()) continue;
    const Texture& t = scene.textures[slot.texture];
    g.textures[k] = gpu.textures[uses.at({t.image, slots[k].second}).index].id();
    g.samplers[k] = gpu.samplers[texture_sampler[slot.texture]].id();
  }
  g.ext = make_material_extensions(m, [&](const TextureSlot& slot, bool srgb) {
    const Texture& t = scene.textures[slot.texture];
    return std::make_pair(gpu.textures[uses.at({t.image, srgb}).index].id(),
                          gpu.samplers[texture_sampler[slot.texture]].id());
  });
  return g;
}

// One VAO per primitive, its attributes in consecutive blocks of one buffer.
GpuPrimitive upload_primitive(GlContext& context, const Primitive& p) {
  const GladGLContext& gl = context.gl();
  GpuPrimitive g;
  g.vao = GlVertexArray(context);
  g.vertices = GlBuffer(context);
  g.indices = GlBuffer(context);
  g.has_tangents = !p.tangents.empty();
  g.has_colors = !p.colors0.empty();
  g.has_uv1 = !p.texcoords1.empty();
  struct Block {
    GLuint location;
    GLint components;
    const void* data;
    std::size_t bytes;
  };
  const std::size_t n = p.positions.size();
  std::vector<Block> blocks = {{pbr::kPositionAttribute, 3, p.positions.data(), n * sizeof(glm::vec3)},
                               {pbr::kNormalAttribute, 3, p.normals.data(), n * sizeof(glm::vec3)}};
  if (!p.tangents.empty()) blocks.push_back({pbr::kTangentAttribute, 4, p.tangents.data(), n * sizeof(glm::vec4)});
  if (!p.texcoords0.empty())
    blocks.push_back({pbr::kTexcoord0Attribute, 2, p.texcoords0.data(), n * sizeof(glm::vec2)});
  if (!p.texcoords1.empty())
    blocks.push_back({pbr::kTexcoord1Attribute, 2, p.texcoords1.data(), n * sizeof(glm::vec2)});
  if (!p.colors0.empty()) blocks.push_back({pbr::kColor0Attribute, 4, p.colors0.data(), n * sizeof(glm::vec4)});
  std::size_t total = 0;
  for (const Block& b : blocks) total += b.bytes;
  gl.BindVertexArray(g.vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices.id());
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(total), nullptr, GL_STATIC_DRAW);
  std::size_t offset = 0;
  for (const Block& b : blocks) {
    if (b.bytes > 0) {
      gl.BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(b.bytes), b.data);
    }
    gl.EnableVertexAttribArray(b.location);
    gl.VertexAttribPointer(b.location, b.components, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(offset));
    offset += b.bytes;
  }
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices.id());
  g.index_count = static_cast<GLsizei>(p.indices.size());
  if (n <= 65536) {
    // 16-bit indices halve the index bandwidth of most meshes.
    std::vector<std::uint16_t> narrow(p.indices.begin(), p.indices.end());
    g.index_type = GL_UNSIGNED_SHORT;
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(narrow.size() * 2), narrow.data(), GL_STATIC_DRAW);
  } else {
    g.index_type = GL_UNSIGNED_INT;
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(p.indices.size() * 4), p.indices.data(),
                  GL_STATIC_DRAW);
  }
  gl.BindVertexArray(0);
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  return g;
}

// Draw items with world bounds from the vertices the indices use (not from trusted fields).
void make_draw_items(const Scene& scene, GpuScene& gpu) {
  std::vector<DoubleAabb>& local_bounds = gpu.primitive_bounds;
  local_bounds.assign(scene.primitives.size(), DoubleAabb{});
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    for (std::uint32_t index : p.indices) local_bounds[i].add(glm::dvec3(p.positions[index]));
  }
  for (const DrawInstance& d : scene.draws) {
    const Primitive& p = scene.primitives[d.primitive];
    if (p.indices.empty() || local_bounds[d.primitive].empty()) continue;
    DrawItem item;
    item.primitive = d.primitive;
    item.node = d.node;
    item.scene_draw = static_cast<int>(&d - scene.draws.data());
    item.material = p.material;
    item.node = d.node;
    item.world = glm::dmat4(d.world);
    item.normal_world = glm::transpose(glm::inverse(glm::dmat3(item.world)));
    item.flips_winding = d.flips_winding;
    item.triangles = p.indices.size() / 3;
    const DoubleAabb& lb = local_bounds[d.primitive];
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner((c & 1) ? lb.max.x : lb.min.x, (c & 2) ? lb.max.y : lb.min.y,
                              (c & 4) ? lb.max.z : lb.min.z);
      item.bounds.add(glm::dvec3(item.world * glm::dvec4(corner, 1.0)));
    }
    item.center = (item.bounds.min + item.bounds.max) * 0.5;
    gpu.world_bounds.add(item.bounds.min);
    gpu.world_bounds.add(item.bounds.max);
    gpu.draws.push_back(item);
  }
}

}  // namespace

GpuScene GpuScene::upload(GlContext& context, const Scene& scene, std::vector<std::string>& warnings) {
  drain_gl_errors(context.gl(), kMaxErrorsDrained);
  GpuScene gpu;
  ImageUses uses = find_image_uses(scene);
  upload_textures(context, scene, uses, gpu.textures, warnings);
  const std::vector<int> texture_sampler = upload_samplers(context, scene, gpu);
  for (const Material& m : scene.materials)
    gpu.materials.push_back(make_material(scene, m, gpu, uses, texture_sampler));
  for (const Primitive& p : scene.primitives) gpu.primitives.push_back(upload_primitive(context, p));
  make_draw_items(scene, gpu);
  return gpu;
}

void GpuScene::set_max_anisotropy(const GladGLContext& gl, float anisotropy) const {
  for (std::size_t i = 0; i < samplers.size(); ++i) {
    gl.SamplerParameterf(samplers[i].id(), GL_TEXTURE_MAX_ANISOTROPY, sampler_mipmapped[i] ? anisotropy : 1.0f);
  }
}

}  // namespace flythrough

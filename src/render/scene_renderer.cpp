#include "render/scene_renderer.h"

#include "render/embedded_shaders.h"
#include "render/gl_objects.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>
#include <tuple>
#include <utility>

namespace flythrough {

namespace {

// ---------------------------------------------------------------------------------------------
// Scene validation: a Scene may be built in memory, so every index and size the upload trusts is
// checked here, in every build type.

std::string scene_label(const Scene& scene) {
  return "scene \"" + (scene.source.empty() ? std::string("(in memory)") : scene.source) + "\"";
}

bool valid_wrap(Wrap w) {
  return w == Wrap::Repeat || w == Wrap::ClampToEdge || w == Wrap::MirroredRepeat;
}

bool valid_filter(Filter f) {
  switch (f) {
    case Filter::Nearest:
    case Filter::Linear:
    case Filter::NearestMipmapNearest:
    case Filter::LinearMipmapNearest:
    case Filter::NearestMipmapLinear:
    case Filter::LinearMipmapLinear:
      return true;
  }
  return false;
}

bool uses_mipmaps(Filter min_filter) {
  return min_filter != Filter::Nearest && min_filter != Filter::Linear;
}

std::string check_slot(const Scene& scene, const TextureSlot& slot, const std::string& where) {
  if (slot.texture < -1 || slot.texture >= static_cast<int>(scene.textures.size())) {
    return where + ": texture " + std::to_string(slot.texture) + " is out of range (" +
           std::to_string(scene.textures.size()) + " textures)";
  }
  if (slot.texcoord != 0 && slot.texcoord != 1) {
    return where + ": texcoord " + std::to_string(slot.texcoord) + " is not 0 or 1";
  }
  return {};
}

// Empty when the scene can be uploaded as is; else what is wrong, naming the object.
std::string validate_scene(const Scene& scene) {
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const SceneImage& image = scene.images[i];
    const std::string where = "images[" + std::to_string(i) + "]";
    if (image.width <= 0 || image.height <= 0) {
      return where + ": size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
             " is not positive";
    }
    const std::uint64_t bytes = std::uint64_t(image.width) * std::uint64_t(image.height) * 4u;
    if (image.rgba8.size() != bytes) {
      return where + ": has " + std::to_string(image.rgba8.size()) + " bytes, expected " +
             std::to_string(bytes) + " (RGBA8 " + std::to_string(image.width) + "x" +
             std::to_string(image.height) + ")";
    }
  }
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    const std::string where = "textures[" + std::to_string(i) + "]";
    if (t.image < 0 || t.image >= static_cast<int>(scene.images.size())) {
      return where + ": image " + std::to_string(t.image) + " is out of range (" +
             std::to_string(scene.images.size()) + " images)";
    }
    if (!valid_wrap(t.sampler.wrap_s) || !valid_wrap(t.sampler.wrap_t)) {
      return where + ".sampler: wrap mode is not REPEAT, CLAMP_TO_EDGE or MIRRORED_REPEAT";
    }
    if (!valid_filter(t.sampler.min_filter) || !valid_filter(t.sampler.mag_filter)) {
      return where + ".sampler: filter is not a glTF texture filter";
    }
  }
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    const std::string where = "materials[" + std::to_string(i) + "]";
    const std::pair<const TextureSlot*, const char*> slots[] = {
        {&m.base_color_texture, ".base_color_texture"},
        {&m.metallic_roughness_texture, ".metallic_roughness_texture"},
        {&m.normal_texture, ".normal_texture"},
        {&m.occlusion_texture, ".occlusion_texture"},
        {&m.emissive_texture, ".emissive_texture"}};
    for (const auto& [slot, name] : slots) {
      std::string e = check_slot(scene, *slot, where + name);
      if (!e.empty()) return e;
    }
  }
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const std::string where = "primitives[" + std::to_string(i) + "]";
    const std::size_t n = p.positions.size();
    if (p.material < 0 || p.material >= static_cast<int>(scene.materials.size())) {
      return where + ": material " + std::to_string(p.material) + " is out of range (" +
             std::to_string(scene.materials.size()) + " materials)";
    }
    if (n > std::numeric_limits<std::uint32_t>::max()) return where + ": too many vertices";
    auto check_count = [&](std::size_t count, const char* name, bool optional) -> std::string {
      if (count == n || (optional && count == 0)) return {};
      return where + ": " + name + " has " + std::to_string(count) + " entries, expected " +
             std::to_string(n) + " (one per position)";
    };
    for (const std::string& e :
         {check_count(p.normals.size(), "normals", false), check_count(p.tangents.size(), "tangents", true),
          check_count(p.texcoords0.size(), "texcoords0", true),
          check_count(p.texcoords1.size(), "texcoords1", true),
          check_count(p.colors0.size(), "colors0", true)}) {
      if (!e.empty()) return e;
    }
    if (p.indices.size() % 3 != 0) {
      return where + ": " + std::to_string(p.indices.size()) + " indices is not a multiple of 3";
    }
    for (std::size_t k = 0; k < p.indices.size(); ++k) {
      if (p.indices[k] >= n) {
        return where + ": indices[" + std::to_string(k) + "] = " + std::to_string(p.indices[k]) +
               " is out of range (" + std::to_string(n) + " vertices)";
      }
    }
  }
  for (std::size_t i = 0; i < scene.draws.size(); ++i) {
    const DrawInstance& d = scene.draws[i];
    if (d.primitive < 0 || d.primitive >= static_cast<int>(scene.primitives.size())) {
      return "draws[" + std::to_string(i) + "]: primitive " + std::to_string(d.primitive) +
             " is out of range (" + std::to_string(scene.primitives.size()) + " primitives)";
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Small GL helpers.

// A GL sampler object (gl_objects.h has no sampler handle); deleted with the renderer.
class GlSampler {
 public:
  GlSampler() = default;
  explicit GlSampler(GlContext& context) : context_(&context) { context.gl().GenSamplers(1, &id_); }
  GlSampler(GlSampler&& o) noexcept
      : context_(std::exchange(o.context_, nullptr)), id_(std::exchange(o.id_, 0)) {}
  GlSampler& operator=(GlSampler&& o) noexcept {
    if (this != &o) {
      reset();
      context_ = std::exchange(o.context_, nullptr);
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  ~GlSampler() { reset(); }
  GLuint id() const { return id_; }

 private:
  void reset() {
    if (id_ != 0 && context_ != nullptr && context_->make_current()) context_->gl().DeleteSamplers(1, &id_);
    id_ = 0;
  }
  GlContext* context_ = nullptr;
  GLuint id_ = 0;
};

GLint get_integer(const GladGLContext& gl, GLenum name) {
  GLint v = 0;
  gl.GetIntegerv(name, &v);
  return v;
}

void drain_gl_errors(const GladGLContext& gl) {
  for (int i = 0; i < 64 && gl.GetError() != GL_NO_ERROR; ++i) {
  }
}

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

// ---------------------------------------------------------------------------------------------
// Shader variants.

enum ProgramFeature : std::uint32_t {
  kBaseColorTexture = 1u << 0,
  kMetallicRoughnessTexture = 1u << 1,
  kNormalTexture = 1u << 2,
  kOcclusionTexture = 1u << 3,
  kEmissiveTexture = 1u << 4,
  kVertexColor = 1u << 5,
  kAlphaMask = 1u << 6,
  kAlphaBlend = 1u << 7,
  kUnlit = 1u << 8,
};
constexpr std::uint32_t kAnyTexture =
    kBaseColorTexture | kMetallicRoughnessTexture | kNormalTexture | kOcclusionTexture | kEmissiveTexture;

struct FeatureName {
  std::uint32_t bit;
  const char* define;
};
constexpr FeatureName kFeatureNames[] = {
    {kBaseColorTexture, "HAS_BASE_COLOR_TEXTURE"},
    {kMetallicRoughnessTexture, "HAS_METALLIC_ROUGHNESS_TEXTURE"},
    {kNormalTexture, "HAS_NORMAL_TEXTURE"},
    {kOcclusionTexture, "HAS_OCCLUSION_TEXTURE"},
    {kEmissiveTexture, "HAS_EMISSIVE_TEXTURE"},
    {kVertexColor, "HAS_VERTEX_COLOR"},
    {kAlphaMask, "ALPHA_MASK"},
    {kAlphaBlend, "ALPHA_BLEND"},
    {kUnlit, "UNLIT"},
};

// `source` with `defines` inserted after its first (#version) line.
std::string with_defines(std::string_view source, const std::string& defines) {
  const std::size_t eol = source.find('\n');
  const std::size_t split = eol == std::string_view::npos ? source.size() : eol + 1;
  std::string out(source.substr(0, split));
  if (eol == std::string_view::npos) out += '\n';
  out += defines;
  out += "#line 2\n";  // driver logs keep the file's own line numbers
  out += source.substr(split);
  return out;
}

struct PbrProgram {
  std::uint32_t features = 0;
  GlProgram program;
  GLint model_view = -1, normal_matrix = -1, handedness = -1;
  GLint base_color_factor = -1, metallic_factor = -1, roughness_factor = -1, normal_scale = -1;
  GLint occlusion_strength = -1, emissive = -1, alpha_cutoff = -1, double_sided = -1;
  GLint uv_transform = -1, uv_set = -1;
  GLint exposure = -1, tone_mapper = -1;
};

constexpr GLuint kCameraBinding = 0;
constexpr GLuint kLightsBinding = 1;
// Texture units of the material slots, in TextureSlot order of the shader's u_uv_* arrays.
constexpr int kSlotCount = 5;
constexpr GLuint kStagingUnit = 5;  // the unpremultiply pass reads the resolved frame here

// Light types as the shader numbers them (LIGHT_TYPES): 0 point, 1 spot, 2 directional.
int light_type_index(Light::Type type) {
  return type == Light::Type::Point ? 0 : type == Light::Type::Spot ? 1 : 2;
}

Result<PbrProgram> build_pbr_program(GlContext& context, std::uint32_t features,
                                       const std::vector<int>& light_types) {
  std::string defines = "#define LIGHT_COUNT " + std::to_string(light_types.size()) + "\n";
  if (!light_types.empty()) {
    defines += "#define LIGHT_TYPES ";
    for (std::size_t i = 0; i < light_types.size(); ++i) {
      defines += (i ? ", " : "") + std::to_string(light_types[i]);
    }
    defines += "\n";
  }
  std::string name = "pbr";
  if (features & kAnyTexture) defines += "#define HAS_UV\n";
  for (const FeatureName& f : kFeatureNames) {
    if (features & f.bit) {
      defines += std::string("#define ") + f.define + "\n";
      name += std::string(name.size() == 3 ? "[" : ",") + f.define;
    }
  }
  if (name.size() > 3) name += "]";
  const std::string vs = with_defines(shaders::kPbrVert, defines);
  const std::string fs = with_defines(shaders::kPbrFrag, defines);
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, vs}, {GL_FRAGMENT_SHADER, fs}};
  Result<GlProgram> built = build_program(context, name, stages);
  if (!built) return fail(built.error());

  const GladGLContext& gl = context.gl();
  PbrProgram p;
  p.features = features;
  p.program = std::move(*built);
  const GLuint id = p.program.id();
  // Attribute locations are fixed in the shader (layout qualifiers); blocks get fixed bindings.
  const GLuint camera_block = gl.GetUniformBlockIndex(id, "Camera");
  if (camera_block != GL_INVALID_INDEX) gl.UniformBlockBinding(id, camera_block, kCameraBinding);
  const GLuint lights_block = gl.GetUniformBlockIndex(id, "Lights");
  if (lights_block != GL_INVALID_INDEX) gl.UniformBlockBinding(id, lights_block, kLightsBinding);
  const GlProgram& g = p.program;
  p.model_view = g.uniform_location("u_model_view");
  p.normal_matrix = g.uniform_location("u_normal_matrix");
  p.handedness = g.uniform_location("u_handedness");
  p.base_color_factor = g.uniform_location("u_base_color_factor");
  p.metallic_factor = g.uniform_location("u_metallic_factor");
  p.roughness_factor = g.uniform_location("u_roughness_factor");
  p.normal_scale = g.uniform_location("u_normal_scale");
  p.occlusion_strength = g.uniform_location("u_occlusion_strength");
  p.emissive = g.uniform_location("u_emissive");
  p.alpha_cutoff = g.uniform_location("u_alpha_cutoff");
  p.double_sided = g.uniform_location("u_double_sided");
  p.uv_transform = g.uniform_location("u_uv_transform[0]");
  p.uv_set = g.uniform_location("u_uv_set[0]");
  p.exposure = g.uniform_location("u_exposure");
  p.tone_mapper = g.uniform_location("u_tone_mapper");
  gl.UseProgram(id);
  const char* samplers[kSlotCount] = {"u_base_color_texture", "u_metallic_roughness_texture",
                                      "u_normal_texture", "u_occlusion_texture", "u_emissive_texture"};
  for (int unit = 0; unit < kSlotCount; ++unit) {
    const GLint loc = g.uniform_location(samplers[unit]);
    if (loc >= 0) gl.Uniform1i(loc, unit);
  }
  gl.UseProgram(0);
  return Result<PbrProgram>(std::move(p));
}

// The transparent-output pass (shaders/unpremultiply.frag).
Result<GlProgram> build_unpremultiply_program(GlContext& context) {
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, shaders::kFullscreenVert},
                                {GL_FRAGMENT_SHADER, shaders::kUnpremultiplyFrag}};
  Result<GlProgram> built = build_program(context, "unpremultiply", stages);
  if (!built) return built;
  const GladGLContext& gl = context.gl();
  gl.UseProgram(built->id());
  gl.Uniform1i(built->uniform_location("u_frame"), static_cast<GLint>(kStagingUnit));
  gl.UseProgram(0);
  return built;
}

// ---------------------------------------------------------------------------------------------
// Uploaded scene data.

struct GpuPrimitive {
  GlVertexArray vao;
  GlBuffer vertices;
  GlBuffer indices;
  GLsizei index_count = 0;
  GLenum index_type = GL_UNSIGNED_INT;
  bool has_tangents = false;
  bool has_colors = false;
  bool has_uv1 = false;
};

struct GpuMaterial {
  std::array<GLuint, kSlotCount> textures{};  // 0: slot unused
  std::array<GLuint, kSlotCount> samplers{};
  std::array<glm::mat3, kSlotCount> uv_transforms{};
  std::array<GLint, kSlotCount> uv_sets{};
  glm::vec4 base_color_factor{1.0f};
  float metallic = 1.0f, roughness = 1.0f, normal_scale = 1.0f, occlusion_strength = 1.0f;
  glm::vec3 emissive{0.0f};
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  AlphaMode alpha_mode = AlphaMode::Opaque;
};

struct DBox {
  glm::dvec3 min{std::numeric_limits<double>::max()};
  glm::dvec3 max{-std::numeric_limits<double>::max()};
  bool empty() const { return min.x > max.x; }
  void add(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
};

struct DrawItem {
  int primitive = 0;
  int material = 0;
  int program = 0;
  glm::dmat4 world{1.0};
  glm::dmat3 normal_world{1.0};  // inverse transpose of the world matrix' 3x3
  bool flips_winding = false;
  DBox bounds;                    // world space
  glm::dvec3 center{0.0};
  std::size_t triangles = 0;
};

// A single-sample RGBA8 copy of the frame for the transparent-output pass (MSAA resolved by the blit).
struct StagingBuffer {
  int width = 0, height = 0;
  GlFramebuffer fbo;
  GlTexture color;
};

// std140 images of the shaders' uniform blocks.
struct LightStd140 {
  float position_range[4];
  float direction_type[4];
  float color[4];
  float spot[4];
};
static_assert(sizeof(LightStd140) == 64);

void put(float (&dst)[4], glm::vec3 v, float w) {
  dst[0] = v.x;
  dst[1] = v.y;
  dst[2] = v.z;
  dst[3] = w;
}

// Frustum planes (a, b, c, d with a x + b y + c z + d >= 0 inside) of a clip matrix.
std::array<glm::dvec4, 6> frustum_planes(const glm::dmat4& clip) {
  auto row = [&](int r) { return glm::dvec4(clip[0][r], clip[1][r], clip[2][r], clip[3][r]); };
  const glm::dvec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  return {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
}

// Distance from p to the farthest corner of the box.
double farthest_distance(const DBox& box, const glm::dvec3& p) {
  const glm::dvec3 d = glm::max(glm::abs(box.min - p), glm::abs(box.max - p));
  return glm::length(d);
}

bool box_outside(const std::array<glm::dvec4, 6>& planes, const DBox& box) {
  for (const glm::dvec4& p : planes) {
    const glm::dvec3 far_corner(p.x >= 0 ? box.max.x : box.min.x, p.y >= 0 ? box.max.y : box.min.y,
                                p.z >= 0 ? box.max.z : box.min.z);
    if (p.x * far_corner.x + p.y * far_corner.y + p.z * far_corner.z + p.w < 0.0) return true;
  }
  return false;
}

}  // namespace

// -------------------------------------------------------------------------------------------------

struct SceneRenderer::Impl {
  GlContext* context = nullptr;
  RendererOptions options;
  std::string source_label;
  int max_lights = 16;
  bool clip_control = false;
  float max_anisotropy_supported = 1.0f;
  bool software_rasterizer = false;  // llvmpipe / softpipe: anisotropic filtering is very slow there
  std::vector<std::string> warnings;
  std::string last_error;
  Stats stats;

  std::vector<GpuPrimitive> primitives;
  std::vector<GlTexture> textures;  // by (image, sRGB) as created
  std::vector<GlSampler> samplers;  // one per distinct glTF sampler
  std::vector<bool> sampler_mipmapped;
  std::vector<GpuMaterial> materials;
  std::vector<PbrProgram> programs;
  std::vector<DrawItem> opaque;  // opaque and MASK, in state-sorted order
  std::vector<DrawItem> blend;
  std::vector<Light> lights;
  std::vector<int> program_light_types;  // the lights the programs are compiled for
  DBox world_bounds;

  GlProgram unpremultiply;
  GlVertexArray empty_vao;
  GlBuffer camera_ubo;
  GlBuffer lights_ubo;
  StagingBuffer staging;
  int tone_mapper_index = 0;  // u_tone_mapper of the frame being drawn

  // Scratch, kept to avoid allocating every frame.
  std::vector<std::pair<double, const DrawItem*>> blend_order;
  std::vector<std::pair<double, const DrawItem*>> opaque_order;
  std::vector<LightStd140> light_data;

  Result<bool> upload(const Scene& scene);
  void apply_sampler_anisotropy();
  bool ensure_staging(int width, int height);
  // The lights a frame draws with the current options: the scene's, else the default key light.
  std::vector<Light> frame_lights() const;
  // Recompiles every program when the frame's light types differ from the compiled ones.
  bool ensure_programs(const std::vector<Light>& frame);
  bool render(GLuint destination, int width, int height, bool float_depth, const ViewCamera& camera);
  void draw_items(const std::vector<const DrawItem*>& items, const glm::dmat4& view);
};

Result<bool> SceneRenderer::Impl::upload(const Scene& scene) {
  const GladGLContext& gl = context->gl();
  drain_gl_errors(gl);

  // Textures: one GL texture per (image, color space) the materials use, with mipmaps when any of
  // the samplers reading it filters between levels.
  struct ImageUse {
    bool mipmaps = false;
    int index = -1;  // into textures
  };
  std::map<std::pair<int, bool>, ImageUse> image_uses;
  auto note_slot = [&](const TextureSlot& slot, bool srgb) {
    if (!slot.present()) return;
    const Texture& t = scene.textures[slot.texture];
    ImageUse& use = image_uses[{t.image, srgb}];
    use.mipmaps = use.mipmaps || uses_mipmaps(t.sampler.min_filter);
  };
  for (const Material& m : scene.materials) {
    note_slot(m.base_color_texture, true);
    note_slot(m.metallic_roughness_texture, false);
    note_slot(m.normal_texture, false);
    note_slot(m.occlusion_texture, false);
    note_slot(m.emissive_texture, true);
  }
  const int max_texture = get_integer(gl, GL_MAX_TEXTURE_SIZE);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  for (auto& [key, use] : image_uses) {
    const SceneImage& image = scene.images[key.first];
    int w = image.width, h = image.height;
    std::vector<std::uint8_t> scaled;
    const std::uint8_t* pixels = image.rgba8.data();
    if (w > max_texture || h > max_texture) {
      scaled = image.rgba8;
      while (w > max_texture || h > max_texture) halve_image(w, h, scaled);
      pixels = scaled.data();
      warnings.push_back("images[" + std::to_string(key.first) + "] \"" + image.name + "\": " +
                         std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " is larger than GL_MAX_TEXTURE_SIZE " + std::to_string(max_texture) +
                         ", drawn at " + std::to_string(w) + "x" + std::to_string(h));
    }
    GlTexture tex(*context);
    gl.BindTexture(GL_TEXTURE_2D, tex.id());
    gl.TexImage2D(GL_TEXTURE_2D, 0, key.second ? GL_SRGB8_ALPHA8 : GL_RGBA8, w, h, 0, GL_RGBA,
                  GL_UNSIGNED_BYTE, pixels);
    if (use.mipmaps) {
      gl.GenerateMipmap(GL_TEXTURE_2D);
    } else {
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // complete without mip levels
    }
    use.index = static_cast<int>(textures.size());
    textures.push_back(std::move(tex));
  }
  gl.BindTexture(GL_TEXTURE_2D, 0);

  // Samplers, one per distinct glTF sampler state.
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>, int> sampler_index;
  std::vector<int> texture_sampler(scene.textures.size(), 0);
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const Sampler& s = scene.textures[i].sampler;
    const auto key = std::make_tuple(static_cast<std::uint32_t>(s.wrap_s), static_cast<std::uint32_t>(s.wrap_t),
                                     static_cast<std::uint32_t>(s.min_filter),
                                     static_cast<std::uint32_t>(s.mag_filter));
    auto [it, inserted] = sampler_index.try_emplace(key, static_cast<int>(samplers.size()));
    if (inserted) {
      GlSampler sampler(*context);
      // glTF magnification takes only NEAREST or LINEAR; a mipmap mode there means its base mode.
      GLint mag = static_cast<GLint>(s.mag_filter);
      if (mag == GL_NEAREST_MIPMAP_NEAREST || mag == GL_NEAREST_MIPMAP_LINEAR) mag = GL_NEAREST;
      if (mag == GL_LINEAR_MIPMAP_NEAREST || mag == GL_LINEAR_MIPMAP_LINEAR) mag = GL_LINEAR;
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(s.wrap_s));
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(s.wrap_t));
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(s.min_filter));
      gl.SamplerParameteri(sampler.id(), GL_TEXTURE_MAG_FILTER, mag);
      samplers.push_back(std::move(sampler));
      sampler_mipmapped.push_back(uses_mipmaps(s.min_filter));
    }
    texture_sampler[i] = it->second;
  }
  apply_sampler_anisotropy();

  // Materials.
  for (const Material& m : scene.materials) {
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
    const std::pair<const TextureSlot*, bool> slots[kSlotCount] = {
        {&m.base_color_texture, true}, {&m.metallic_roughness_texture, false}, {&m.normal_texture, false},
        {&m.occlusion_texture, false}, {&m.emissive_texture, true}};
    for (int k = 0; k < kSlotCount; ++k) {
      const TextureSlot& slot = *slots[k].first;
      g.uv_transforms[k] = slot.transform ? texture_transform_matrix(*slot.transform) : glm::mat3(1.0f);
      g.uv_sets[k] = slot.texcoord;
      if (!slot.present()) continue;
      const Texture& t = scene.textures[slot.texture];
      g.textures[k] = textures[image_uses.at({t.image, slots[k].second}).index].id();
      g.samplers[k] = samplers[texture_sampler[slot.texture]].id();
    }
    materials.push_back(g);
  }

  // Geometry: one VAO per primitive, its attributes in consecutive blocks of one buffer.
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    GpuPrimitive g;
    g.vao = GlVertexArray(*context);
    g.vertices = GlBuffer(*context);
    g.indices = GlBuffer(*context);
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
    std::vector<Block> blocks = {{0, 3, p.positions.data(), n * sizeof(glm::vec3)},
                                 {1, 3, p.normals.data(), n * sizeof(glm::vec3)}};
    if (!p.tangents.empty()) blocks.push_back({2, 4, p.tangents.data(), n * sizeof(glm::vec4)});
    if (!p.texcoords0.empty()) blocks.push_back({3, 2, p.texcoords0.data(), n * sizeof(glm::vec2)});
    if (!p.texcoords1.empty()) blocks.push_back({4, 2, p.texcoords1.data(), n * sizeof(glm::vec2)});
    if (!p.colors0.empty()) blocks.push_back({5, 4, p.colors0.data(), n * sizeof(glm::vec4)});
    std::size_t total = 0;
    for (const Block& b : blocks) total += b.bytes;
    gl.BindVertexArray(g.vao.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices.id());
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(total), nullptr, GL_STATIC_DRAW);
    std::size_t offset = 0;
    for (const Block& b : blocks) {
      if (b.bytes > 0) {
        gl.BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(b.bytes),
                         b.data);
      }
      gl.EnableVertexAttribArray(b.location);
      gl.VertexAttribPointer(b.location, b.components, GL_FLOAT, GL_FALSE, 0,
                             reinterpret_cast<const void*>(offset));
      offset += b.bytes;
    }
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices.id());
    g.index_count = static_cast<GLsizei>(p.indices.size());
    if (n <= 65536) {
      // 16-bit indices halve the index bandwidth of most meshes.
      std::vector<std::uint16_t> narrow(p.indices.begin(), p.indices.end());
      g.index_type = GL_UNSIGNED_SHORT;
      gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(narrow.size() * 2), narrow.data(),
                    GL_STATIC_DRAW);
    } else {
      g.index_type = GL_UNSIGNED_INT;
      gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(p.indices.size() * 4), p.indices.data(),
                    GL_STATIC_DRAW);
    }
    gl.BindVertexArray(0);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    primitives.push_back(std::move(g));
  }

  // Draw items, their program variants and world bounds (from the vertices, not trusted fields).
  std::vector<DBox> local_bounds(scene.primitives.size());
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    for (std::uint32_t index : p.indices) local_bounds[i].add(glm::dvec3(p.positions[index]));
  }
  // Lights first: the programs are compiled for their types.
  lights = scene.lights;
  if (static_cast<int>(lights.size()) > max_lights) {
    warnings.push_back(std::to_string(lights.size()) + " lights, only the first " + std::to_string(max_lights) +
                       " are drawn (RendererOptions::max_lights)");
    lights.resize(static_cast<std::size_t>(max_lights));
  }
  for (const Light& l : frame_lights()) program_light_types.push_back(light_type_index(l.type));

  std::map<std::uint32_t, int> program_index;
  for (std::size_t i = 0; i < scene.draws.size(); ++i) {
    const DrawInstance& d = scene.draws[i];
    const Primitive& p = scene.primitives[d.primitive];
    if (p.indices.empty() || local_bounds[d.primitive].empty()) continue;
    const Material& m = scene.materials[p.material];
    std::uint32_t features = 0;
    if (m.unlit) {
      features |= kUnlit;
      if (m.base_color_texture.present()) features |= kBaseColorTexture;
    } else {
      if (m.base_color_texture.present()) features |= kBaseColorTexture;
      if (m.metallic_roughness_texture.present()) features |= kMetallicRoughnessTexture;
      if (m.occlusion_texture.present()) features |= kOcclusionTexture;
      if (m.emissive_texture.present()) features |= kEmissiveTexture;
      if (m.normal_texture.present()) {
        if (!p.tangents.empty()) {
          features |= kNormalTexture;
        } else {
          warnings.push_back("primitives[" + std::to_string(d.primitive) + "] \"" + p.name +
                             "\": material \"" + m.name +
                             "\" has a normal map but the primitive has no tangents; drawn without it");
        }
      }
    }
    if (!p.colors0.empty()) features |= kVertexColor;
    if (m.alpha_mode == AlphaMode::Mask) features |= kAlphaMask;
    if (m.alpha_mode == AlphaMode::Blend) features |= kAlphaBlend;
    auto [it, inserted] = program_index.try_emplace(features, static_cast<int>(programs.size()));
    if (inserted) {
      Result<PbrProgram> built = build_pbr_program(*context, features, program_light_types);
      if (!built) return fail(built.error());
      programs.push_back(std::move(*built));
    }
    DrawItem item;
    item.primitive = d.primitive;
    item.material = p.material;
    item.program = it->second;
    item.world = glm::dmat4(d.world);
    item.normal_world = glm::transpose(glm::inverse(glm::dmat3(item.world)));
    item.flips_winding = d.flips_winding;
    item.triangles = p.indices.size() / 3;
    const DBox& lb = local_bounds[d.primitive];
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner((c & 1) ? lb.max.x : lb.min.x, (c & 2) ? lb.max.y : lb.min.y,
                              (c & 4) ? lb.max.z : lb.min.z);
      item.bounds.add(glm::dvec3(item.world * glm::dvec4(corner, 1.0)));
    }
    item.center = (item.bounds.min + item.bounds.max) * 0.5;
    world_bounds.add(item.bounds.min);
    world_bounds.add(item.bounds.max);
    (m.alpha_mode == AlphaMode::Blend ? blend : opaque).push_back(item);
  }
  // State order (program, material, mesh): the per-frame near-to-far sort is stable, so draws at
  // equal distances (instances of one mesh in a row) keep it.
  std::stable_sort(opaque.begin(), opaque.end(), [&](const DrawItem& a, const DrawItem& b) {
    const bool mask_a = materials[a.material].alpha_mode == AlphaMode::Mask;
    const bool mask_b = materials[b.material].alpha_mode == AlphaMode::Mask;
    return std::tie(mask_a, a.program, a.material, a.primitive) <
           std::tie(mask_b, b.program, b.material, b.primitive);
  });

  // Frame-level objects.
  empty_vao = GlVertexArray(*context);
  camera_ubo = GlBuffer(*context);
  lights_ubo = GlBuffer(*context);
  {
    Result<GlProgram> built = build_unpremultiply_program(*context);
    if (!built) return fail(built.error());
    unpremultiply = std::move(*built);
  }

  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) {
    return fail("", "", source_label + ": uploading to the GPU failed: " + gl_error_name(error));
  }
  return Result<bool>(true);
}

void SceneRenderer::Impl::apply_sampler_anisotropy() {
  if (max_anisotropy_supported <= 1.0f) return;
  const float wanted = options.max_anisotropy > 0.0f ? options.max_anisotropy : software_rasterizer ? 1.0f : 8.0f;
  const float a = std::clamp(wanted, 1.0f, max_anisotropy_supported);
  const GladGLContext& gl = context->gl();
  for (std::size_t i = 0; i < samplers.size(); ++i) {
    gl.SamplerParameterf(samplers[i].id(), GL_TEXTURE_MAX_ANISOTROPY, sampler_mipmapped[i] ? a : 1.0f);
  }
}

std::vector<Light> SceneRenderer::Impl::frame_lights() const {
  if (!lights.empty()) return lights;
  if (!options.default_lighting.enabled_when_scene_has_none) return {};
  Light key;
  key.name = "default key light";
  key.type = Light::Type::Directional;
  key.color = options.default_lighting.key_color;
  key.intensity = options.default_lighting.key_illuminance;
  const glm::vec3 d = options.default_lighting.key_direction;
  key.direction = glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec3(0.0f, -1.0f, 0.0f);
  return {key};
}

bool SceneRenderer::Impl::ensure_programs(const std::vector<Light>& frame) {
  std::vector<int> types;
  for (const Light& l : frame) types.push_back(light_type_index(l.type));
  if (types == program_light_types) return true;
  for (PbrProgram& program : programs) {
    Result<PbrProgram> built = build_pbr_program(*context, program.features, types);
    if (!built) {
      last_error = built.error().message();
      return false;
    }
    program = std::move(*built);
  }
  program_light_types = std::move(types);
  return true;
}

bool SceneRenderer::Impl::ensure_staging(int width, int height) {
  if (staging.fbo && staging.width == width && staging.height == height) return true;
  const GladGLContext& gl = context->gl();
  drain_gl_errors(gl);
  StagingBuffer b;
  b.width = width;
  b.height = height;
  b.fbo = GlFramebuffer(*context);
  b.color = GlTexture(*context);
  gl.BindTexture(GL_TEXTURE_2D, b.color.id());
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, b.fbo.id());
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, b.color.id(), 0);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  const GLenum error = gl.GetError();
  if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
    last_error = "renderer: staging framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                 " for transparent output failed: " +
                 (error != GL_NO_ERROR ? gl_error_name(error)
                                       : "incomplete (status " + std::to_string(status) + ")");
    return false;
  }
  staging = std::move(b);
  return true;
}

void SceneRenderer::Impl::draw_items(const std::vector<const DrawItem*>& items, const glm::dmat4& view) {
  const GladGLContext& gl = context->gl();
  const glm::dmat3 view_rotation(view);
  int current_program = -1, current_material = -1, current_primitive = -1;
  int cull = -1, clockwise = -1;
  std::array<GLuint, kSlotCount> bound_textures{}, bound_samplers{};
  for (const DrawItem* item : items) {
    const PbrProgram& program = programs[item->program];
    if (item->program != current_program) {
      gl.UseProgram(program.program.id());
      gl.Uniform1f(program.exposure, options.exposure);
      gl.Uniform1i(program.tone_mapper, tone_mapper_index);
      current_program = item->program;
      current_material = -1;  // material uniforms live in the program
    }
    const GpuMaterial& m = materials[item->material];
    if (item->material != current_material) {
      current_material = item->material;
      gl.Uniform4fv(program.base_color_factor, 1, &m.base_color_factor.x);
      gl.Uniform1f(program.metallic_factor, m.metallic);
      gl.Uniform1f(program.roughness_factor, m.roughness);
      gl.Uniform1f(program.normal_scale, m.normal_scale);
      gl.Uniform1f(program.occlusion_strength, m.occlusion_strength);
      gl.Uniform3fv(program.emissive, 1, &m.emissive.x);
      gl.Uniform1f(program.alpha_cutoff, m.alpha_cutoff);
      gl.Uniform1i(program.double_sided, m.double_sided ? 1 : 0);
      gl.UniformMatrix3fv(program.uv_transform, kSlotCount, GL_FALSE, &m.uv_transforms[0][0][0]);
      gl.Uniform1iv(program.uv_set, kSlotCount, m.uv_sets.data());
      for (int k = 0; k < kSlotCount; ++k) {
        if (m.textures[k] == 0) continue;
        if (bound_textures[k] != m.textures[k]) {
          gl.ActiveTexture(GL_TEXTURE0 + k);
          gl.BindTexture(GL_TEXTURE_2D, m.textures[k]);
          bound_textures[k] = m.textures[k];
        }
        if (bound_samplers[k] != m.samplers[k]) {
          gl.BindSampler(static_cast<GLuint>(k), m.samplers[k]);
          bound_samplers[k] = m.samplers[k];
        }
      }
      const int want_cull = m.double_sided ? 0 : 1;
      if (want_cull != cull) {
        if (want_cull) gl.Enable(GL_CULL_FACE); else gl.Disable(GL_CULL_FACE);
        cull = want_cull;
      }
    }
    const int want_cw = item->flips_winding ? 1 : 0;
    if (want_cw != clockwise) {
      gl.FrontFace(want_cw ? GL_CW : GL_CCW);
      clockwise = want_cw;
    }
    // Eye-space transforms multiplied in double: precision stays where the camera is.
    const glm::mat4 model_view(view * item->world);
    const glm::mat3 normal_matrix(view_rotation * item->normal_world);
    gl.UniformMatrix4fv(program.model_view, 1, GL_FALSE, &model_view[0][0]);
    gl.UniformMatrix3fv(program.normal_matrix, 1, GL_FALSE, &normal_matrix[0][0]);
    gl.Uniform1f(program.handedness, item->flips_winding ? -1.0f : 1.0f);
    const GpuPrimitive& prim = primitives[item->primitive];
    if (item->primitive != current_primitive) {
      gl.BindVertexArray(prim.vao.id());
      current_primitive = item->primitive;
    }
    gl.DrawElements(GL_TRIANGLES, prim.index_count, prim.index_type, nullptr);
    stats.draw_calls += 1;
    stats.triangles += item->triangles;
  }
}

bool SceneRenderer::Impl::render(GLuint destination, int width, int height, bool float_depth,
                                 const ViewCamera& camera) {
  const GladGLContext& gl = context->gl();
  stats = {};
  // Reversed-Z needs float depth: fixed point would keep its precision at the near plane again.
  const bool reversed = options.reversed_z && clip_control && float_depth;
  const double aspect = double(width) / double(height);
  tone_mapper_index = options.tone_mapper == ToneMapper::PbrNeutral ? 0
                      : options.tone_mapper == ToneMapper::Aces     ? 1
                                                                    : 2;

  // Camera.
  Aabb bounds;
  if (!world_bounds.empty()) {
    bounds.add(glm::vec3(world_bounds.min));
    bounds.add(glm::vec3(world_bounds.max));
  }
  ClipPlaneOptions clip_options;
  clip_options.max_far_over_near = reversed ? kReversedZFarOverNear : kDepth24FarOverNear;
  const ClipPlanes clip = clip_planes(bounds, camera, clip_options);
  const glm::dmat4 view = view_matrix(camera);
  const glm::dmat4 cull_projection = projection_matrix(camera.fov_y_deg, aspect, clip);
  const glm::mat4 projection(reversed ? projection_matrix_reversed_z(camera.fov_y_deg, aspect, clip)
                                      : cull_projection);
  const std::array<glm::dvec4, 6> planes = frustum_planes(cull_projection * view);

  // Per-frame uniform blocks.
  gl.BindBuffer(GL_UNIFORM_BUFFER, camera_ubo.id());
  gl.BufferData(GL_UNIFORM_BUFFER, sizeof(glm::mat4), &projection[0][0], GL_STREAM_DRAW);
  const glm::dmat3 view_rotation(view);
  const std::vector<Light> frame = frame_lights();
  if (!ensure_programs(frame)) return false;
  light_data.assign(1 + std::max<std::size_t>(1, frame.size()), LightStd140{});
  LightStd140& header = light_data[0];  // up, sky, ground, count: 64 bytes like one light
  const glm::vec3 up_eye(glm::normalize(view_rotation * glm::dvec3(0.0, 1.0, 0.0)));
  put(header.position_range, up_eye, 0.0f);
  put(header.direction_type, options.ambient * options.ambient_sky_color, 0.0f);
  put(header.color, options.ambient * options.ambient_ground_color, 0.0f);
  int count = 0;
  for (const Light& l : frame) {
    LightStd140& out = light_data[1 + static_cast<std::size_t>(count++)];
    const glm::dvec3 pos = glm::dvec3(view * glm::dvec4(glm::dvec3(l.position), 1.0));
    glm::dvec3 dir = view_rotation * glm::dvec3(l.direction);
    dir = glm::length(dir) > 0.0 ? glm::normalize(dir) : glm::dvec3(0.0, 0.0, -1.0);
    put(out.position_range, glm::vec3(pos), std::max(l.range, 0.0f));
    put(out.direction_type, glm::vec3(dir), static_cast<float>(light_type_index(l.type)));
    put(out.color, l.color * l.intensity, 0.0f);
    const float cos_outer = std::cos(l.outer_cone_angle);
    const float scale = 1.0f / std::max(0.001f, std::cos(l.inner_cone_angle) - cos_outer);
    out.spot[0] = scale;
    out.spot[1] = -cos_outer * scale;
  }
  const GLint count_value[4] = {count, 0, 0, 0};
  std::memcpy(header.spot, count_value, sizeof count_value);
  gl.BindBuffer(GL_UNIFORM_BUFFER, lights_ubo.id());
  gl.BufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(light_data.size() * sizeof(LightStd140)),
                light_data.data(), GL_STREAM_DRAW);
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, kCameraBinding, camera_ubo.id());
  gl.BindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lights_ubo.id());

  // Scene pass state: everything the pass relies on, set here.
  gl.BindFramebuffer(GL_FRAMEBUFFER, destination);
  gl.Viewport(0, 0, width, height);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.Disable(GL_FRAMEBUFFER_SRGB);
  gl.Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.Disable(GL_BLEND);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.CullFace(GL_BACK);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_DEPTH_TEST);
  gl.Enable(GL_MULTISAMPLE);
  if (reversed) {
    gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl.ClearDepth(0.0);
    gl.DepthFunc(GL_GREATER);
  } else {
    gl.ClearDepth(1.0);
    gl.DepthFunc(GL_LESS);
  }
  // The framebuffer holds display values (no GL_FRAMEBUFFER_SRGB), so the background is exact.
  const glm::vec3 background = glm::clamp(options.background_srgb, 0.0f, 1.0f);
  if (options.transparent) {
    gl.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  } else {
    gl.ClearColor(background.x, background.y, background.z, 1.0f);
  }
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Attributes a primitive lacks read these constants: UV (0, 0).
  gl.VertexAttrib4f(3, 0.0f, 0.0f, 0.0f, 1.0f);
  gl.VertexAttrib4f(4, 0.0f, 0.0f, 0.0f, 1.0f);

  std::vector<const DrawItem*> visible;
  visible.reserve(opaque.size());
  opaque_order.clear();
  for (const DrawItem& item : opaque) {
    if (box_outside(planes, item.bounds)) {
      ++stats.culled;
    } else {
      opaque_order.emplace_back(farthest_distance(item.bounds, camera.position), &item);
    }
  }
  // Near to far by each draw's farthest bounds corner (large enclosing draws like a ground plane go
  // last): llvmpipe then skips shading hidden fragments (early depth test; measured 51 vs 346 ms
  // for 10 stacked fullscreen quads at 720p without MSAA; with MSAA llvmpipe tests depth late).
  // Opaque before MASK, whose discard defeats the early test.
  std::stable_sort(opaque_order.begin(), opaque_order.end(), [&](const auto& a, const auto& b) {
    const bool mask_a = materials[a.second->material].alpha_mode == AlphaMode::Mask;
    const bool mask_b = materials[b.second->material].alpha_mode == AlphaMode::Mask;
    return std::tie(mask_a, a.first) < std::tie(mask_b, b.first);
  });
  for (const auto& [distance, item] : opaque_order) visible.push_back(item);
  draw_items(visible, view);

  // BLEND: back to front by the distance of the world bounds' center, no depth writes.
  blend_order.clear();
  for (const DrawItem& item : blend) {
    if (box_outside(planes, item.bounds)) {
      ++stats.culled;
    } else {
      blend_order.emplace_back(glm::length(item.center - camera.position), &item);
    }
  }
  if (!blend_order.empty()) {
    std::stable_sort(blend_order.begin(), blend_order.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    visible.clear();
    for (const auto& [distance, item] : blend_order) visible.push_back(item);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
    gl.DepthMask(GL_FALSE);
    draw_items(visible, view);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
  }

  // Back to GL defaults for anything drawn after us.
  if (reversed) gl.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  gl.ClearDepth(1.0);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
  for (int k = 0; k < kSlotCount; ++k) {
    gl.ActiveTexture(GL_TEXTURE0 + k);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindSampler(static_cast<GLuint>(k), 0);
  }

  // Transparent output: resolve a copy, then write it back un-premultiplied (straight alpha).
  bool ok = true;
  if (options.transparent) {
    ok = ensure_staging(width, height);
    if (ok) {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, destination);
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, staging.fbo.id());
      gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl.BindFramebuffer(GL_FRAMEBUFFER, destination);
      gl.UseProgram(unpremultiply.id());
      gl.ActiveTexture(GL_TEXTURE0 + kStagingUnit);
      gl.BindSampler(kStagingUnit, 0);
      gl.BindTexture(GL_TEXTURE_2D, staging.color.id());
      gl.BindVertexArray(empty_vao.id());
      gl.DrawArrays(GL_TRIANGLES, 0, 3);
      gl.BindTexture(GL_TEXTURE_2D, 0);
      gl.ActiveTexture(GL_TEXTURE0);
    }
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, destination);
  gl.Viewport(0, 0, width, height);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  return ok;
}

// -------------------------------------------------------------------------------------------------

SceneRenderer::SceneRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;
SceneRenderer::~SceneRenderer() {
  // GL objects are deleted by their handles, each making the context current first.
}

Result<SceneRenderer> SceneRenderer::create(GlContext& context, const Scene& scene,
                                              const RendererOptions& options) {
  const std::string label = scene_label(scene);
  if (const std::string problem = validate_scene(scene); !problem.empty()) {
    return fail("", "", label + ": " + problem);
  }
  std::string error;
  if (!context.make_current(&error)) {
    return fail("", "", "renderer: cannot make the GL context current: " + error);
  }
  auto impl = std::make_unique<Impl>();
  impl->context = &context;
  impl->options = options;
  impl->source_label = label;
  // 1..255: the Lights block holds 64 bytes per light plus a 64-byte header, and GL 3.3 guarantees
  // 16 KiB per block.
  impl->max_lights = std::clamp(options.max_lights, 1, 255);
  const GladGLContext& gl = context.gl();
  impl->clip_control = gl.ARB_clip_control != 0 && gl.ClipControl != nullptr;
  if (gl.ARB_texture_filter_anisotropic || gl.EXT_texture_filter_anisotropic) {
    GLfloat max_aniso = 1.0f;
    gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max_aniso);
    impl->max_anisotropy_supported = max_aniso;
  }
  const std::string renderer_name = context.renderer_string();
  impl->software_rasterizer = renderer_name.find("llvmpipe") != std::string::npos ||
                              renderer_name.find("softpipe") != std::string::npos;
  Result<bool> uploaded = impl->upload(scene);
  if (!uploaded) return fail("", "", label + ": " + uploaded.error().message());
  return SceneRenderer(std::move(impl));
}

bool SceneRenderer::draw(RenderTarget& target, const ViewCamera& camera) {
  Impl& r = *impl_;
  r.last_error.clear();
  if (&target.context() != r.context) {
    r.last_error = "renderer: the render target belongs to another GL context than the renderer";
    return false;
  }
  if (!r.context->make_current(&r.last_error)) return false;
  target.bind();
  const bool ok = r.render(target.framebuffer(), target.width(), target.height(),
                           target.depth() == DepthFormat::Depth32F, camera);
  target.bind();
  return ok;
}

bool SceneRenderer::draw_to_bound_framebuffer(int width, int height, const ViewCamera& camera) {
  Impl& r = *impl_;
  r.last_error.clear();
  if (width <= 0 || height <= 0) {
    r.last_error = "renderer: framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                   " is not positive";
    return false;
  }
  if (!r.context->make_current(&r.last_error)) return false;
  const GladGLContext& gl = r.context->gl();
  const GLuint destination = static_cast<GLuint>(get_integer(gl, GL_DRAW_FRAMEBUFFER_BINDING));
  // The default framebuffer names its depth buffer GL_DEPTH, a framebuffer object GL_DEPTH_ATTACHMENT.
  const GLenum depth = destination == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  GLint object_type = GL_NONE, component_type = GL_NONE;
  gl.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                                         &object_type);
  if (object_type == GL_NONE) {
    drain_gl_errors(gl);
    r.last_error = "renderer: the bound framebuffer has no depth buffer";
    return false;
  }
  gl.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
                                         &component_type);
  drain_gl_errors(gl);
  return r.render(destination, width, height, component_type == GL_FLOAT, camera);
}

SceneRenderer::Stats SceneRenderer::last_stats() const { return impl_->stats; }
const std::string& SceneRenderer::last_error() const { return impl_->last_error; }
const RendererOptions& SceneRenderer::options() const { return impl_->options; }

void SceneRenderer::set_options(const RendererOptions& options) {
  const int max_lights = impl_->max_lights;  // compiled into the shaders at create()
  impl_->options = options;
  impl_->options.max_lights = max_lights;
  if (impl_->context->make_current()) impl_->apply_sampler_anisotropy();
}

const std::vector<std::string>& SceneRenderer::warnings() const { return impl_->warnings; }
bool SceneRenderer::reversed_z_available() const { return impl_->options.reversed_z && impl_->clip_control; }

}  // namespace flythrough

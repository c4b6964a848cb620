#include "render/material_extensions.h"

#include "scene/material_extensions.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace flythrough {

namespace {

bool any_present(const std::array<std::pair<const TextureSlot*, bool>, pbr::kMaterialExtensionSlotCount>& slots) {
  return std::any_of(slots.begin(), slots.end(), [](const auto& s) { return s.first->present(); });
}

}  // namespace

std::array<std::pair<const TextureSlot*, bool>, pbr::kMaterialExtensionSlotCount> material_extension_slots(
    const Material& m) {
  static const TextureSlot kNone;
  const Clearcoat* c = m.clearcoat ? &*m.clearcoat : nullptr;
  const Specular* s = m.specular ? &*m.specular : nullptr;
  const Sheen* sh = m.sheen ? &*m.sheen : nullptr;
  // Volume is drawn only with transmission (the spec: volume alone has no effect).
  const Transmission* t = transmits(m) ? &*m.transmission : nullptr;
  const Volume* v = t != nullptr && m.volume ? &*m.volume : nullptr;
  const Iridescence* i = m.iridescence ? &*m.iridescence : nullptr;
  const Anisotropy* a = m.anisotropy ? &*m.anisotropy : nullptr;
  return {{{c ? &c->texture : &kNone, false},
           {c ? &c->roughness_texture : &kNone, false},
           {c ? &c->normal_texture : &kNone, false},
           {s ? &s->texture : &kNone, false},
           {s ? &s->color_texture : &kNone, true},
           {sh ? &sh->color_texture : &kNone, true},
           {sh ? &sh->roughness_texture : &kNone, false},
           {t ? &t->texture : &kNone, false},
           {v ? &v->thickness_texture : &kNone, false},
           {i ? &i->texture : &kNone, false},
           {i ? &i->thickness_texture : &kNone, false},
           {a ? &a->texture : &kNone, false}}};
}

std::uint32_t material_extension_features(const Material& m, const Primitive& p) {
  if (m.unlit) return 0;
  std::uint32_t bits = 0;
  if (m.clearcoat && (m.clearcoat->factor > 0.0f)) bits |= kClearcoat;
  if (m.sheen && (m.sheen->color != glm::vec3(0.0f) || m.sheen->color_texture.present())) bits |= kSheen;
  if (m.specular || m.has_ior) bits |= kSpecularIor;
  if (transmits(m)) {
    bits |= kTransmission | kSpecularIor;  // the refraction reads the ior
    if (m.volume && (m.volume->thickness > 0.0f || m.volume->thickness_texture.present())) bits |= kVolume;
  }
  if (m.iridescence && m.iridescence->factor > 0.0f) bits |= kIridescence;
  if (m.anisotropy && m.anisotropy->strength > 0.0f && !p.tangents.empty()) bits |= kAnisotropy | kExtensionTangents;
  if (bits != 0 && any_present(material_extension_slots(m))) bits |= kExtensionTextures;
  if ((bits & kClearcoat) && m.clearcoat->normal_texture.present() && !p.tangents.empty()) bits |= kExtensionTangents;
  return bits;
}

GpuMaterialExtensions make_material_extensions(const Material& m, const TextureLookup& texture_of) {
  GpuMaterialExtensions g;
  if (m.clearcoat) g.clearcoat = {m.clearcoat->factor, m.clearcoat->roughness, m.clearcoat->normal_scale, 0.0f};
  if (m.specular) g.specular = glm::vec4(m.specular->color, m.specular->factor);
  g.ior = m.ior;
  if (m.sheen) g.sheen = glm::vec4(m.sheen->color, m.sheen->roughness);
  g.transmits = transmits(m);
  if (g.transmits) g.transmission = m.transmission->factor;
  if (g.transmits && m.volume) {
    g.thickness = m.volume->thickness;
    const float d = m.volume->attenuation_distance;
    g.attenuation = glm::vec4(m.volume->attenuation_color, std::isinf(d) ? 0.0f : d);
  }
  if (m.iridescence) {
    const Iridescence& i = *m.iridescence;
    g.iridescence = {i.factor, i.ior, i.thickness_min, i.thickness_max};
  }
  if (m.anisotropy) {
    g.anisotropy = {std::cos(m.anisotropy->rotation), std::sin(m.anisotropy->rotation), m.anisotropy->strength};
  }
  const auto slots = material_extension_slots(m);
  for (int k = 0; k < pbr::kMaterialExtensionSlotCount; ++k) {
    const TextureSlot& slot = *slots[k].first;
    g.uv_transforms[k] = slot.transform ? texture_transform_matrix(*slot.transform) : glm::mat3(1.0f);
    g.uv_sets[k] = slot.texcoord;
    if (!slot.present()) continue;
    std::tie(g.textures[k], g.samplers[k]) = texture_of(slot, slots[k].second);
    g.texture_mask |= 1 << k;
  }
  return g;
}

MaterialExtensionUniforms find_material_extension_uniforms(const GladGLContext& gl, const GlProgram& p) {
  MaterialExtensionUniforms u;
  u.clearcoat = p.uniform_location("u_mx_clearcoat");
  u.specular = p.uniform_location("u_mx_specular");
  u.ior = p.uniform_location("u_mx_ior");
  u.sheen = p.uniform_location("u_mx_sheen");
  u.transmission = p.uniform_location("u_mx_transmission");
  u.attenuation = p.uniform_location("u_mx_attenuation");
  u.thickness = p.uniform_location("u_mx_thickness");
  u.iridescence = p.uniform_location("u_mx_iridescence");
  u.anisotropy = p.uniform_location("u_mx_anisotropy");
  u.uv_transform = p.uniform_location("u_mx_uv_transform[0]");
  u.uv_set = p.uniform_location("u_mx_uv_set[0]");
  u.texture_mask = p.uniform_location("u_mx_texture_mask");
  for (int k = 0; k < pbr::kMaterialExtensionSlotCount; ++k) {
    const std::string name = "u_mx_texture[" + std::to_string(k) + "]";
    const GLint loc = p.uniform_location(name.c_str());
    if (loc >= 0) gl.Uniform1i(loc, static_cast<GLint>(pbr::kMaterialExtensionUnit0) + k);
  }
  const GLint background = p.uniform_location("u_mx_background");
  if (background >= 0) gl.Uniform1i(background, static_cast<GLint>(pbr::kMaterialBackgroundUnit));
  return u;
}

void bind_material_extensions(const GladGLContext& gl, const MaterialExtensionUniforms& u,
                              const GpuMaterialExtensions& m) {
  gl.Uniform4fv(u.clearcoat, 1, &m.clearcoat.x);
  gl.Uniform4fv(u.specular, 1, &m.specular.x);
  gl.Uniform1f(u.ior, m.ior);
  gl.Uniform4fv(u.sheen, 1, &m.sheen.x);
  gl.Uniform1f(u.transmission, m.transmission);
  gl.Uniform4fv(u.attenuation, 1, &m.attenuation.x);
  gl.Uniform1f(u.thickness, m.thickness);
  gl.Uniform4fv(u.iridescence, 1, &m.iridescence.x);
  gl.Uniform3fv(u.anisotropy, 1, &m.anisotropy.x);
  gl.UniformMatrix3fv(u.uv_transform, pbr::kMaterialExtensionSlotCount, GL_FALSE, &m.uv_transforms[0][0][0]);
  gl.Uniform1iv(u.uv_set, pbr::kMaterialExtensionSlotCount, m.uv_sets.data());
  gl.Uniform1i(u.texture_mask, m.texture_mask);
  for (int k = 0; k < pbr::kMaterialExtensionSlotCount; ++k) {
    if (m.textures[k] == 0) continue;
    gl.ActiveTexture(GL_TEXTURE0 + pbr::kMaterialExtensionUnit0 + k);
    gl.BindTexture(GL_TEXTURE_2D, m.textures[k]);
    gl.BindSampler(pbr::kMaterialExtensionUnit0 + k, m.samplers[k]);
  }
}

void unbind_material_extensions(const GladGLContext& gl) {
  for (GLuint unit = pbr::kMaterialExtensionUnit0; unit <= pbr::kMaterialBackgroundUnit; ++unit) {
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindSampler(unit, 0);
  }
  gl.ActiveTexture(GL_TEXTURE0);
}

Status TransmissionBackground::capture(GlContext& context, GLuint source, int width, int height) {
  const GladGLContext& gl = context.gl();
  if (!fbo_ || width != width_ || height != height_) {
    drain_gl_errors(gl, 64);
    fbo_ = GlFramebuffer(context);
    color_ = GlTexture(context);
    gl.BindTexture(GL_TEXTURE_2D, color_.id());
    const int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(width, height))));
    for (int level = 0, w = width, h = height; level < levels;
         ++level, w = std::max(1, w / 2), h = std::max(1, h / 2)) {
      gl.TexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    }
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.id(), 0);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    const GLenum error = gl.GetError();
    if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
      fbo_ = GlFramebuffer();
      return fail("", "",
                  "renderer: transmission background " + std::to_string(width) + "x" + std::to_string(height) +
                      " failed: " + (error != GL_NO_ERROR ? gl_error_name(error) : "incomplete framebuffer"));
    }
    width_ = width;
    height_ = height;
  }
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, source);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.id());
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, source);
  gl.ActiveTexture(GL_TEXTURE0 + pbr::kMaterialBackgroundUnit);
  gl.BindSampler(pbr::kMaterialBackgroundUnit, 0);
  gl.BindTexture(GL_TEXTURE_2D, color_.id());
  gl.GenerateMipmap(GL_TEXTURE_2D);
  gl.ActiveTexture(GL_TEXTURE0);
  return {};
}

}  // namespace flythrough

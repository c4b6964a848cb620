#include "scene/material_extensions.h"

namespace flythrough {

int tangent_texcoord(const Material& m) {
  if (m.normal_texture.present()) return m.normal_texture.texcoord;
  if (m.clearcoat && m.clearcoat->normal_texture.present()) return m.clearcoat->normal_texture.texcoord;
  if (m.anisotropy && m.anisotropy->strength > 0.0f) {
    // The spec's tangent frame is TEXCOORD_0's, or the anisotropy texture's set.
    return m.anisotropy->texture.present() ? m.anisotropy->texture.texcoord : 0;
  }
  return -1;
}

bool transmits(const Material& m) {
  return !m.unlit && m.transmission && (m.transmission->factor > 0.0f || m.transmission->texture.present());
}

}  // namespace flythrough

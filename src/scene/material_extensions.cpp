#include "scene/material_extensions.h"

namespace flythrough {

int tangent_texcoord(const Material& m) {
  if (m.normal_texture.present()) return m.normal_texture.texcoord;
  if (m.clearcoat && m.clearcoat->normal_texture.present()) return m.clearcoat->normal_texture.texcoord;
  return -1;
}

bool transmits(const Material& m) {
  return !m.unlit && m.transmission && (m.transmission->factor > 0.0f || m.transmission->texture.present());
}

}  // namespace flythrough

// Questions about a material's KHR_materials_* extensions (scene.h: Material's optional members)
// that both the loader and the renderer ask: which UV set the tangent frame follows, and whether
// a material draws with transmission.
//
//   const flythrough::Material& m = scene.materials[prim.material];
//   if (int uv = flythrough::tangent_texcoord(m); uv >= 0 && prim.tangents.empty()) { /* generate */ }
//   bool refracts = flythrough::transmits(m);
#pragma once

#include "scene/scene.h"

namespace flythrough {

// The UV set whose derivatives give the tangent frame a material needs (its normal map, else its
// clearcoat normal map, else its anisotropy), or -1 when it needs none.
int tangent_texcoord(const Material& m);

// True when the material has KHR_materials_transmission with a factor or texture that can make it
// see-through (then it is drawn after the opaque scene, refracting it).
bool transmits(const Material& m);

}  // namespace flythrough

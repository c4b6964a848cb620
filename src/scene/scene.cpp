#include "scene/load_scene.h"
#include "scene/scene.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace flythrough {

glm::mat3 texture_transform_matrix(const TextureTransform& t) {
  const float c = std::cos(t.rotation);
  const float s = std::sin(t.rotation);
  // Column-major: the columns of T * R * S.
  return glm::mat3(glm::vec3(c * t.scale.x, -s * t.scale.x, 0.0f), glm::vec3(s * t.scale.y, c * t.scale.y, 0.0f),
                   glm::vec3(t.offset.x, t.offset.y, 1.0f));
}

std::string describe(const Scene& scene) {
  const SceneStats& s = scene.stats;
  std::ostringstream out;
  out << scene.source << ": scene " << scene.scene_index << " of " << scene.scene_count << "\n";
  out << "  nodes " << s.nodes << ", meshes " << s.meshes << ", primitives " << s.primitives << ", draws " << s.draws
      << "\n";
  out << "  triangles " << s.triangles << " drawn (" << s.unique_triangles << " stored), vertices " << s.vertices
      << "\n";
  out << "  materials " << s.materials << ", textures " << s.textures << ", images " << s.images;
  if (s.fallback_images) out << " (" << s.fallback_images << " missing: fallback checker)";
  out << "\n  lights " << s.lights << ", cameras " << s.cameras;
  if (s.skipped_primitives) out << ", skipped primitives " << s.skipped_primitives;
  out << "\n";
  if (scene.bounds.empty()) {
    out << "  bounds: empty\n";
  } else {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  bounds: (%g, %g, %g) .. (%g, %g, %g)\n", scene.bounds.min.x, scene.bounds.min.y,
                  scene.bounds.min.z, scene.bounds.max.x, scene.bounds.max.y, scene.bounds.max.z);
    out << buf;
  }
  auto list = [&out](const char* label, const std::vector<std::string>& items) {
    if (items.empty()) return;
    out << "  " << label << ":";
    for (const std::string& e : items) out << " " << e;
    out << "\n";
  };
  list("extensions used", s.extensions_used);
  list("extensions required", s.extensions_required);
  char t[64];
  std::snprintf(t, sizeof t, "  loaded in %.3f s\n", s.load_seconds);
  out << t;
  return out.str();
}

}  // namespace flythrough

// What the scene tests look at after a load, in one value: the Result and the warnings
// (load_scene hands its warnings to a vector the caller gives, so that they outlive a failure).
//
//   Loaded r = loaded_scene(dir / "model.gltf");
//   ASSERT_TRUE(r) << r.scene.error().message();
//   EXPECT_TRUE(r.warnings.empty());
#pragma once

#include "scene/load_scene.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace flythrough {

struct Loaded {
  Result<Scene> scene;
  std::vector<Warning> warnings;

  explicit operator bool() const { return scene.has_value(); }
};

inline Loaded loaded_scene(const std::filesystem::path& path, const SceneLoadOptions& options = {}) {
  Loaded r;
  r.scene = load_scene(path, options, &r.warnings);
  return r;
}

inline Loaded loaded_scene_from_memory(std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir,
                                       const std::string& name, const SceneLoadOptions& options = {}) {
  Loaded r;
  r.scene = load_scene_from_memory(bytes, base_dir, name, options, &r.warnings);
  return r;
}

}  // namespace flythrough

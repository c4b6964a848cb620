// The embedded default scene and path (scenes/default.glb, scenes/default.path.json), compiled into
// the binary so `flythrough render` and `view` work from any directory with no arguments.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace flythrough {

std::span<const std::uint8_t> default_scene_glb();
std::string_view default_path_json();

inline constexpr const char* kDefaultSceneName = "<embedded>/default.glb";
inline constexpr const char* kDefaultPathName = "<embedded>/default.path.json";

}  // namespace flythrough

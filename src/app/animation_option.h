// `--animation NAME|INDEX|all|none` (repeatable) of `render` and `view`: which of the scene's glTF
// animations play. No option (or `all`) plays every animation; `none` plays none (today's static
// frames, byte-identical); a number is an animation index, anything else an animation's name. The
// timing (offset, speed, loop) comes from the path file's "animation" key, else the defaults
// (from scene time 0, speed 1, looping). docs/animation.md has the rules.
//
//   auto chosen = choose_animations(scene, "scene.glb", {"Walk", "2"}, {});
//   if (!chosen) { std::cerr << "flythrough: " << chosen.error().message() << "\n"; return 2; }
//   run_frame_loop(renderer, target, {path, fps, frames, stop, &scene, &*chosen}, sink);
#pragma once

#include "base/error.h"
#include "motion/path_spec.h"
#include "scene/animate.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace flythrough {

inline constexpr const char* kAnimationOptionHelp =
    "Scene animation to play: NAME, INDEX, all or none; repeatable (default: the path file's choice, else all)";

// The plays' clock: applied to every chosen animation.
struct AnimationTiming {
  double offset = 0;  // scene seconds before it starts
  double speed = 1;   // > 0
  bool loop = true;
};

// The animations `choices` name in `scene` (loaded from `scene_name`), lowest index first, each
// once, with `timing`. Empty choices = all. Errors (where "--animation"): an empty value, "none"
// with other choices, an index past the scene's animations, a name no animation has.
Result<AnimationSelection> choose_animations(const Scene& scene, const std::string& scene_name,
                                             const std::vector<std::string>& choices, const AnimationTiming& timing);

// What plays along a path: `cli` (--animation) when given, else the path file's "play", else all;
// the path file's offset, speed and loop either way. A bad name in the file's "play" is an error
// naming `path_name` and "/animation/play".
Result<AnimationSelection> animations_for_path(const Scene& scene, const std::string& scene_name,
                                               const std::vector<std::string>& cli,
                                               const std::optional<AnimationSpec>& file, const std::string& path_name);

// "Walk, Run" for the HUD and messages; "none" for an empty selection.
std::string describe_animations(const Scene& scene, const AnimationSelection& selection);

}  // namespace flythrough

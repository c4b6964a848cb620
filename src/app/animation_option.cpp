#include "app/animation_option.h"

#include <algorithm>
#include <charconv>
#include <set>

namespace flythrough {

namespace {

std::string names_of(const Scene& scene) {
  if (scene.animations.empty()) return "the scene has no animations";
  std::string names;
  for (std::size_t i = 0; i < scene.animations.size() && i < 8; ++i)
    names += (i ? ", " : "") + quoted(scene.animations[i].name);
  if (scene.animations.size() > 8) names += ", ...";
  return "animations: " + names;
}

// The index `choice` names, or an error.
Result<int> resolve_choice(const Scene& scene, const std::string& scene_name, const std::string& choice) {
  const int count = static_cast<int>(scene.animations.size());
  int index = -1;
  const auto [end, ec] = std::from_chars(choice.data(), choice.data() + choice.size(), index);
  if (ec == std::errc() && end == choice.data() + choice.size() && choice[0] != '-') {
    if (index < count) return index;
    return fail("", "--animation",
                "animation " + choice + " does not exist in " + one_line(scene_name) + " (" + std::to_string(count) +
                    " animation" + (count == 1 ? "" : "s") + ")");
  }
  for (int i = 0; i < count; ++i)
    if (scene.animations[static_cast<std::size_t>(i)].name == choice) return i;
  return fail("", "--animation",
              "no animation named " + quoted(choice) + " in " + one_line(scene_name) + " (" + names_of(scene) + ")");
}

}  // namespace

Result<AnimationSelection> choose_animations(const Scene& scene, const std::string& scene_name,
                                             const std::vector<std::string>& choices, const AnimationTiming& timing) {
  std::set<int> chosen;
  bool all = choices.empty(), none = false;
  for (const std::string& choice : choices) {
    if (choice.empty()) return fail("", "--animation", "is empty (give NAME, INDEX, all or none)");
    if (choice == "all") all = true;
    else if (choice == "none") none = true;
    else {
      auto index = resolve_choice(scene, scene_name, choice);
      if (!index) return fail(index.error());
      chosen.insert(*index);
    }
  }
  if (none && choices.size() > 1) return fail("", "--animation", "none cannot be combined with other choices");
  AnimationSelection selection;
  if (none) return selection;
  if (all)
    for (std::size_t i = 0; i < scene.animations.size(); ++i) chosen.insert(static_cast<int>(i));
  for (int i : chosen) selection.push_back({i, timing.offset, timing.speed, timing.loop});
  return selection;
}

Result<AnimationSelection> animations_for_path(const Scene& scene, const std::string& scene_name,
                                               const std::vector<std::string>& cli,
                                               const std::optional<AnimationSpec>& file, const std::string& path_name) {
  AnimationTiming timing;
  if (file) timing = {file->offset, file->speed, file->loop};
  if (!cli.empty() || !file) return choose_animations(scene, scene_name, cli, timing);
  auto chosen = choose_animations(scene, scene_name, file->play, timing);
  if (!chosen) return fail(path_name, "/animation/play", chosen.error().what);
  return chosen;
}

std::string describe_animations(const Scene& scene, const AnimationSelection& selection) {
  if (selection.empty()) return "none";
  std::string text;
  for (const AnimationPlay& play : selection) {
    if (!text.empty()) text += ", ";
    text += scene.animations[static_cast<std::size_t>(play.animation)].name;
  }
  return text;
}

}  // namespace flythrough

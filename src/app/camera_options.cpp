#include "app/camera_options.h"

#include "app/animation_option.h"
#include "app/arc_length_option.h"
#include "app/option_checks.h"

#include <functional>

namespace flythrough {

namespace {

// The scene and which of its parts play: the same for every command that draws.
void add_scene_options(CLI::App* sub, CameraArguments& a) {
  sub->add_option("--scene", a.scene_index, "Which scene of the glTF file (default: its default scene)")
      ->check(integer_in(0, 1 << 30));
  sub->add_option("--variant", a.variant, "KHR_materials_variants variant to draw (default: the default materials)")
      ->check(non_empty("leave --variant out for the default materials"));
  sub->add_option("--animation", a.animations, kAnimationOptionHelp);
  sub->add_option("--camera", a.camera,
                  "gltf:N or gltf:NAME: fly the scene's own camera (animated, or one frame of a still one)")
      ->check(non_empty("leave --camera out to use the path"));
  sub->add_option("--fps", a.fps,
                  "Frame rate of the frame grid (default: the path's fps, else " + number_text(kDefaultFps) + ")")
      ->check(fps_number());
  sub->add_option("--arc-length", a.arc_length, kArcLengthOptionHelp);
  sub->add_flag("--allow-outside-links", a.allow_outside_links,
                "Follow symbolic links in the scene folder that lead out of it");
}

// The image and how it is lit; a window shows no transparency and has keys for some.
void add_image_options(CLI::App* sub, CameraArguments& a, bool window) {
  sub->add_option(
         "--size", a.size,
         "Image size WIDTHxHEIGHT in pixels (a window's framebuffer; on HiDPI the window is smaller in screen units)")
      ->capture_default_str();
  sub->add_option("--samples", a.samples, "MSAA samples per pixel (1 = off)")
      ->check(integer_in(1, 16))
      ->capture_default_str();
  sub->add_option(
         "--background", a.background,
         window ? "auto (blurred with an environment, else grey), environment, blurred (the environment, rough), grey, "
                  "black, white, #RRGGBB or R,G,B"
                : "auto (blurred with an environment, else grey), environment, blurred (the environment, rough), "
                  "transparent, grey, black, white, #RRGGBB or R,G,B")
      ->capture_default_str();
  add_lighting_options(sub, a.lighting);
  sub->add_option("--exposure", a.exposure, "Linear exposure multiplier before tone mapping")
      ->check(positive_number())
      ->capture_default_str();
  sub->add_option("--shadows", a.shadows,
                  window ? "Shadow maps of directional, spot and point lights and the default key light (key G toggles)"
                         : "Shadow maps of directional, spot and point lights and the default key light")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  sub->add_option("--point-shadows", a.point_shadows,
                  "With --shadows on: point lights cast too (off: only directional and spot lights)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
}

}  // namespace

std::string default_size_text() {
  return std::to_string(kDefaultFrameWidth) + "x" + std::to_string(kDefaultFrameHeight);
}

void in_option_group(CLI::App* sub, const std::string& group, const std::function<void()>& add) {
  const size_t before = sub->get_options().size();
  add();
  const std::vector<CLI::Option*> options = sub->get_options();
  for (size_t i = before; i < options.size(); ++i) options[i]->group(group);
}

void add_camera_options(CLI::App* sub, CameraArguments& a, CameraOptionsFor purpose) {
  const bool window = purpose == CameraOptionsFor::View;
  sub->add_option(
         "inputs", a.inputs,
         "[SCENE.gltf|.glb] [PATH.json]; none: the embedded default scene and path; a scene alone: an orbit around it")
      ->expected(0, 2);
  sub->add_flag("--quiet", a.quiet,
                window ? "No scene warnings while loading" : "No progress, summary, scene warnings or lighting log");
  in_option_group(sub, "Scene and camera", [&] { add_scene_options(sub, a); });
  in_option_group(sub, "Image and lighting", [&] { add_image_options(sub, a, window); });
}

Result<CheckedArguments> check_camera_arguments(const CameraArguments& a, CameraOptionsFor purpose) {
  const bool window = purpose == CameraOptionsFor::View;
  auto checked = check_arguments({a.inputs, a.size, a.background, window, a.arc_length});
  if (!checked) return checked;
  checked->files.gltf_camera = a.camera;
  return checked;
}

LoadOptions load_options(const CameraArguments& a, const CheckedArguments& checked) {
  return LoadOptions{a.scene_index,
                     a.fps,
                     a.quiet,
                     checked.arc_length,
                     a.allow_outside_links,
                     double(checked.size.width) / checked.size.height,
                     a.animations,
                     a.variant};
}

RendererOptions renderer_options(const CameraArguments& a, const CheckedArguments& checked,
                                 const ResolvedLighting& lighting) {
  RendererOptions options;
  options.background_srgb = checked.background.color;
  options.transparent = checked.background.transparent;
  options.exposure = a.exposure;
  apply_lighting(lighting, options);
  options.shadows.enabled = a.shadows == "on";
  options.shadows.point_lights = a.point_shadows == "on";
  return options;
}

}  // namespace flythrough

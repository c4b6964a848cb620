// `flythrough path orbit [SCENE]`: prints the automatic orbit path of a scene as a path file
// (format v1) to start editing from; the from-* imports are in path_import_command.cpp.
#include "app/command.h"
#include "app/exit_codes.h"
#include "app/option_checks.h"
#include "app/orbit_framing.h"
#include "app/orbit_path.h"
#include "app/render_inputs.h"

#include "pathfile/path_file.h"
#include "scene/animate.h"

#include <iostream>

namespace flythrough {

void add_path_command(CLI::App& app, Command& command) {
  CLI::App* sub = app.add_subcommand("path", "Make camera path files");
  sub->require_subcommand(1);
  CLI::App* orbit = sub->add_subcommand(
      "orbit", "Print the orbit path framed to a scene's bounds (the path render uses for a scene alone)");
  orbit->formatter(std::make_shared<UsageLine>("flythrough path orbit [SCENE] [--scene N]"));
  auto scene_file = std::make_shared<std::string>();
  auto scene_index = std::make_shared<int>(-1);
  orbit->add_option("scene", *scene_file, "Scene file (.gltf or .glb); default: the embedded default scene");
  orbit->add_option("--scene", *scene_index, "Which scene of the glTF file")->check(integer_in(0, 1 << 30));
  auto outside_links = std::make_shared<bool>(false);
  orbit->add_flag("--allow-outside-links", *outside_links,
                  "Follow symbolic links in the scene folder that lead out of it");
  add_examples(orbit, {{"flythrough path orbit model.glb > my.json", "a path file to start from"}});
  orbit->callback([&command, scene_file, scene_index, outside_links] {
    command.run = [scene_file, scene_index, outside_links] {
      auto scene = load_render_scene(*scene_file, *scene_index, false, *outside_links);
      if (!scene) {
        std::cerr << "flythrough: " << scene.error().message() << "\n";
        return kExitBadInput;
      }
      // Framed like render's orbit: over the scene's animations (all play by default).
      std::cout << write_path_json(orbit_path(orbit_target(*scene, all_animations(*scene))));
      return std::cout.flush() ? kExitOk : kExitRuntime;
    };
  });
  add_path_import_commands(*sub, command);
}

}  // namespace flythrough

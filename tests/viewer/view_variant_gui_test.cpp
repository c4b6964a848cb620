// The viewer's M key switches KHR_materials_variants in a real window: after each press the
// paused frame is what `render --variant NAME` writes (the same limits as FrameMatchesRender), and
// a press past the last variant brings back the default materials.
#include "view_gui_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace flythrough {
namespace {

using namespace gui_test;

// tests/data/gltf/quad.gltf, red by default and blue under the variant "blue".
std::string quad_with_a_blue_variant() {
  nlohmann::json gltf = nlohmann::json::parse(slurp(fs::path(FLYTHROUGH_SOURCE_DIR) / "tests/data/gltf/quad.gltf"));
  gltf["materials"] = {{{"name", "red"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.05, 0.05, 1.0}}}}},
                       {{"name", "blue"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.05, 0.05, 0.8, 1.0}}}}}};
  gltf["extensionsUsed"] = {"KHR_materials_variants"};
  gltf["extensions"]["KHR_materials_variants"]["variants"] = {{{"name", "blue"}}};
  nlohmann::json& primitive = gltf["meshes"][0]["primitives"][0];
  primitive["material"] = 0;
  primitive["extensions"]["KHR_materials_variants"]["mappings"] = {{{"material", 1}, {"variants", {0}}}};
  return gltf.dump();
}

TEST_F(ViewGui, MSwitchesMaterialVariantsAsRenderDrawsThem) {
  write_text(file("quad.gltf"), quad_with_a_blue_variant());
  // Straight at the quad from 3 m.
  write_text(file("path.json"), R"({"version": 1, "duration": 1, "fps": 10, "fov": 60,
    "curve": {"type": "centripetal", "closed": false, "points": [[0, 0, 3], [0, 0, 2.9], [0, 0, 2.8]]},
    "orientation": {"mode": "look-ahead", "distance": 1.0, "up": [0, 1, 0]}})");
  write_text(file("script.txt"), "key m\nscreenshot " + file("blue.png").string() + "\nkey m\nscreenshot " +
                                     file("default.png").string() + "\nquit\n");
  const std::string inputs = quote(file("quad.gltf")) + " " + quote(file("path.json")) + " --size 160x90";
  const RunResult view = run("view " + inputs + " --frame 0 --script " + quote(file("script.txt")));
  ASSERT_EQ(view.exit_code, 0) << view.err;
  ASSERT_EQ(run("render " + inputs + " --frames 0 --quiet -o " + quote(file("render"))).exit_code, 0);
  const RunResult blue =
      run("render " + inputs + " --frames 0 --quiet --variant blue -o " + quote(file("render_blue")));
  ASSERT_EQ(blue.exit_code, 0) << blue.err;
  const Image red_frame = load(file("render/frame_00000.png")), blue_frame = load(file("render_blue/frame_00000.png"));
  ASSERT_TRUE(clearly_differs(red_frame, blue_frame));  // the variant is visible
  const CompareReport after_one = compare_images(blue_frame, load(file("blue.png")), same_frame());
  EXPECT_TRUE(after_one.passed) << describe(after_one);
  const CompareReport after_two = compare_images(red_frame, load(file("default.png")), same_frame());
  EXPECT_TRUE(after_two.passed) << describe(after_two);
}

}  // namespace
}  // namespace flythrough

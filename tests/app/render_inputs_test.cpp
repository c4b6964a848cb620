// The input resolver shared by `render` and `view` (render_inputs.h), GL-free: argument checks in
// their order and with their messages, and the path chosen for each combination of inputs.
#include "app/default_assets.h"
#include "app/render_inputs.h"
#include "input_arguments.h"

#include <gtest/gtest.h>

namespace flythrough {
namespace {

std::string problem(const InputArguments& given) {
  auto checked = check_arguments(given);
  return checked ? std::string("(accepted)") : checked.error().message();
}

TEST(CheckArguments, SizeBackgroundAndInputs) {
  auto checked = check_arguments(arguments({"a.glb", "b.json"}, "640x360", "#ff0000", false));
  ASSERT_TRUE(checked) << checked.error().message();
  EXPECT_EQ(checked->size.width, 640);
  EXPECT_EQ(checked->size.height, 360);
  EXPECT_FLOAT_EQ(checked->background.color.x, 1.0f);
  EXPECT_EQ(checked->files.scene_file, "a.glb");
  EXPECT_EQ(checked->files.path_file, "b.json");
  checked = check_arguments(arguments({"only.path.json"}, "1x1", "grey", true));
  ASSERT_TRUE(checked);
  EXPECT_EQ(checked->files.scene_file, "");
  EXPECT_EQ(checked->files.path_file, "only.path.json");
}

TEST(CheckArguments, MessagesInOrder) {
  EXPECT_EQ(problem(arguments({}, "0x5", "nope", false)),
            "--size: expected WIDTHxHEIGHT with 1..16384 each, got \"0x5\"");
  EXPECT_EQ(
      problem(arguments({}, "8x8", "nope", false)),
      "--background: expected auto, environment, blurred, transparent, a name (grey, black, white), #RRGGBB or R,G,B in 0..1, got \"nope\"");
  EXPECT_EQ(
      problem(arguments({}, "8x8", "nope", true)),
      "--background: expected auto, environment, blurred, a name (grey, black, white), #RRGGBB or R,G,B in 0..1, got \"nope\"");
  EXPECT_EQ(
      problem(arguments({}, "8x8", "transparent", true)),
      "--background: expected auto, environment, blurred, a name (grey, black, white), #RRGGBB or R,G,B in 0..1 (a window shows no "
      "transparency; render has --background transparent), got \"transparent\"");
  EXPECT_EQ(problem(arguments({}, "8x8", "transparent", false)), "(accepted)");
  // Which input is which is checked from the content when loading (InputKinds below), not by name.
  EXPECT_EQ(problem(arguments({"p.json", "s.glb"}, "8x8", "grey", false)), "(accepted)");
  EXPECT_EQ(
      problem(arguments({}, "8x8", "#-1-1-1", false)),
      "--background: expected auto, environment, blurred, transparent, a name (grey, black, white), #RRGGBB or R,G,B in 0..1, got \"#-1-1-1\"");
  EXPECT_EQ(problem(arguments({}, "8x8", "nan,0,0", false)).substr(0, 13), "--background:");
  EXPECT_EQ(problem(arguments({"a", "b", "c"}, "8x8", "grey", false)),
            "expected at most two inputs, [SCENE.gltf|.glb] [PATH.json]");
}

TEST(LoadInputs, NoInputsIsTheEmbeddedDefault) {
  auto inputs = load_inputs({}, {});
  ASSERT_TRUE(inputs) << inputs.error().message();
  EXPECT_EQ(inputs->path_name, kDefaultPathName);
  EXPECT_EQ(inputs->fps, inputs->path.fps());
  EXPECT_EQ(inputs->frame_count, frame_count(inputs->path.duration(), inputs->fps, inputs->path.closed()));
  EXPECT_GT(inputs->frame_count, 0);
}

TEST(LoadInputs, FpsOverridesThePath) {
  auto inputs = load_inputs({}, quietly(7.0));
  ASSERT_TRUE(inputs);
  EXPECT_EQ(inputs->fps, 7.0);
  EXPECT_EQ(inputs->frame_count, frame_count(inputs->path.duration(), 7.0, inputs->path.closed()));
}

TEST(LoadInputs, ASceneAloneGetsAnOrbit) {
  const std::string scene = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/test/course.gltf";
  auto inputs = load_inputs(files(scene, ""), quietly());
  ASSERT_TRUE(inputs) << inputs.error().message();
  EXPECT_EQ(inputs->path_name, "orbit of " + scene);
  EXPECT_EQ(inputs->fps, 30);
}

TEST(LoadInputs, APathBeforeTheSceneIsTakenInEitherOrder) {
  // Both kinds are known from the content, so PATH SCENE means SCENE PATH; files says which is which.
  const std::string scene = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/test/course.gltf";
  const std::string path = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/default.path.json";
  auto inputs = load_inputs(files(path, scene), quietly());
  ASSERT_TRUE(inputs) << inputs.error().message();
  EXPECT_EQ(inputs->files.scene_file, scene);
  EXPECT_EQ(inputs->files.path_file, path);
  EXPECT_EQ(inputs->path_name, path);
  // Two paths stay an error naming the first: it is where a scene was expected.
  auto two_paths = load_inputs(files(path, path), quietly());
  ASSERT_FALSE(two_paths);
  EXPECT_EQ(two_paths.error().message(),
            path + ": file: expected a glTF scene (.gltf or .glb), found a camera path file");
}

TEST(LoadInputs, MissingFilesAreErrors) {
  // The same shape as the path reader's I/O errors: FILE, "file", what failed; the name once.
  const auto scene = load_inputs(files("/nonexistent/scene.glb", ""), quietly());
  ASSERT_FALSE(scene);
  EXPECT_EQ(scene.error().message(), "/nonexistent/scene.glb: file: cannot open: no such file");
  const auto path = load_inputs(files("", "/nonexistent/path.json"), {});
  ASSERT_FALSE(path);
  EXPECT_EQ(path.error().message(), "/nonexistent/path.json: file: cannot open: no such file");
}

// Each input's kind comes from its content; the message says what was expected and what was found.
TEST(LoadInputs, InputKindsFromContent) {
  const std::string dir = std::string(FLYTHROUGH_SOURCE_DIR);
  const std::string scene = dir + "/scenes/test/course.gltf", readme = dir + "/README.md";
  const std::string path = dir + "/tests/robustness/corpus/kinds/path.json";
  const auto message = [](const Result<LoadedInputs>& r) { return r ? std::string("(loaded)") : r.error().message(); };
  EXPECT_EQ(message(load_inputs(files(path, path), quietly())),
            path + ": file: expected a glTF scene (.gltf or .glb), found a camera path file");
  EXPECT_EQ(message(load_inputs(files(scene, scene), quietly())),
            scene + ": file: expected a camera path file, found a glTF scene");
  EXPECT_EQ(
      message(load_inputs(files(readme, ""), quietly())),
      readme +
          ": file: expected a glTF scene (.gltf or .glb) or a camera path file, found a text file that is not JSON");
  // A lone path file named like a scene is still the path, for the default scene.
  const auto lone = load_inputs(files(path, ""), quietly());
  ASSERT_TRUE(lone) << lone.error().message();
  EXPECT_EQ(lone->path_name, path);
}

}  // namespace
}  // namespace flythrough

// The semantic pass and its class table (app/class_table.h, docs/dataset.md): patterns matched
// against node names in the file's order, class ids in cameras.json, each pixel the class of the
// id pass's node; bad tables are one-line errors naming the key, exit 2.
#include "app/class_table.h"
#include "image/png_gray.h"
#include "run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

Scene scene_with_nodes(const std::vector<std::string>& names) {
  Scene scene;
  for (std::size_t i = 0; i < names.size(); ++i) {
    DrawInstance d;
    d.node = int(i);
    d.node_name = names[i];
    scene.draws.push_back(d);
  }
  return scene;
}

TEST(ClassTable, FirstMatchingClassWinsAndUnmatchedNodesAreZero) {
  const auto table = parse_class_table(
      R"({"classes": [{"name": "car", "nodes": ["Car*", "Truck"]}, {"name": "any", "nodes": ["*Wheel?"]}]})", "c.json");
  ASSERT_TRUE(table) << table.error().message();
  // Node 3 has no name: it is matched as "nodes[3]".
  const auto class_of = class_of_ids(*table, scene_with_nodes({"CarBody", "Truck", "FrontWheel2", "", "CarWheel1"}));
  ASSERT_EQ(class_of.size(), 6u);  // id 0 (background) .. id 5 (node 4)
  EXPECT_EQ(class_of[0], 0);
  EXPECT_EQ(class_of[1], 1);  // CarBody: car
  EXPECT_EQ(class_of[2], 1);  // Truck: car
  EXPECT_EQ(class_of[3], 2);  // FrontWheel2: any
  EXPECT_EQ(class_of[4], 0);  // nodes[3]: no class
  EXPECT_EQ(class_of[5], 1);  // CarWheel1: car, listed first
}

TEST(ClassTable, BadTablesNameTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {R"([])", "c.json: (root): expected an object, got array"},
      {R"({})", "c.json: /classes: missing required key"},
      {R"({"classes": [{"name": "a"}]})", "c.json: /classes/0/nodes: missing required key"},
      {R"({"classes": [{"name": "", "nodes": []}]})", "c.json: /classes/0/name: a class needs a name"},
      {R"({"classes": [{"name": "a", "nodes": [3]}]})", "c.json: /classes/0/nodes/0: expected a string, got number"},
      {R"({"classes": [{"name": "a", "nodes": []}, {"name": "a", "nodes": []}]})",
       "c.json: /classes/1/name: \"a\" is listed twice"},
      {R"({"classes": [{"name": "a", "nodes": [], "color": 1}]})",
       "c.json: /classes/0/color: unknown key (a class has name and nodes)"},
  };
  for (const auto& [text, message] : cases) {
    const auto table = parse_class_table(text, "c.json");
    ASSERT_FALSE(table) << text;
    EXPECT_EQ(table.error().message(), message) << text;
  }
  EXPECT_EQ(parse_class_table("{\"classes\": [", "c.json").error().where, "JSON");
}

// Each semantic pixel is the class of the node the id pass shows there (the default scene: its
// Ground node is class 1, every other node class 2 through "*").
TEST(SemanticPass, EachPixelIsTheClassOfItsNode) {
  const fs::path dir = test::fresh_dir("ft_dataset", "semantic");
  fs::create_directories(dir);
  std::ofstream(dir / "classes.json")
      << R"({"classes": [{"name": "ground", "nodes": ["Ground"]}, {"name": "thing", "nodes": ["*"]}]})";
  const auto run = run_flythrough("render -o " + (dir / "out").string() +
                                  " --size 48x27 --fps 1 --samples 2 --quiet --frames 3 --passes color,id,semantic"
                                  " --classes " +
                                  (dir / "classes.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json cameras = Json::parse(slurp(dir / "out/cameras.json"));
  EXPECT_EQ(cameras.at("semantic_classes"), Json::parse(R"({"1": "ground", "2": "thing"})"));
  EXPECT_EQ(cameras.at("frames").at(0).at("semantic_file_path"), "frame_00003.semantic.png");
  const auto ids = read_png_gray16((dir / "out/frame_00003.id.png").string());
  const auto classes = read_png_gray16((dir / "out/frame_00003.semantic.png").string());
  ASSERT_TRUE(ids && classes);
  const std::string ground = cameras.at("object_ids").at("1");
  ASSERT_EQ(ground, "Ground");
  int seen[3] = {0, 0, 0};
  for (std::size_t i = 0; i < ids->pixels.size(); ++i) {
    const int expected = ids->pixels[i] == 0 ? 0 : ids->pixels[i] == 1 ? 1 : 2;
    ASSERT_EQ(classes->pixels[i], expected) << "pixel " << i << " id " << ids->pixels[i];
    ++seen[expected];
  }
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[2], 0);
  fs::remove_all(dir);
}

TEST(SemanticPass, NeedsAClassTableAndATableNeedsThePass) {
  const auto a = run_flythrough("render -o /tmp/ft_never --frames 0 --passes color,semantic");
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_EQ(a.err, "flythrough: --passes: the semantic pass needs --classes FILE.json (docs/dataset.md)\n");
  const auto b = run_flythrough("render -o /tmp/ft_never --frames 0 --classes x.json");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_EQ(b.err, "flythrough: --classes: a class table is for --passes ...,semantic or --annotations coco\n");
  const auto c =
      run_flythrough("render -o /tmp/ft_never --frames 0 --passes color,semantic --classes /nonexistent.json");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("/nonexistent.json: file: cannot open"), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists("/tmp/ft_never/frame_00000.png"));
}

}  // namespace
}  // namespace flythrough::test

// Telling inputs apart by content (app/input_kind.h), on the project's own files and on the kinds
// of wrong file a new user passes by mistake.
#include "app/input_kind.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace flythrough {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = FLYTHROUGH_SOURCE_DIR;

TEST(InputKind, ProjectFilesAreRecognized) {
  EXPECT_EQ(probe_input((kSource / "scenes/default.glb").string()).kind, InputKind::Glb);
  EXPECT_EQ(probe_input((kSource / "tests/data/gltf/quad.gltf").string()).kind, InputKind::GltfJson);
  EXPECT_EQ(probe_input((kSource / "scenes/default.path.json").string()).kind, InputKind::Path);
  for (const auto& entry : fs::directory_iterator(kSource / "tests/data/paths/good"))
    EXPECT_EQ(probe_input(entry.path().string()).kind, InputKind::Path) << entry.path();
  EXPECT_EQ(probe_input((kSource / "README.md").string()).found, "a text file that is not JSON");
}

TEST(InputKind, WrongKindsAreDescribed) {
  EXPECT_EQ(probe_bytes("").found, "an empty file");
  EXPECT_EQ(probe_bytes(std::string("\x00\x01\x02\x03", 4)).found, "a binary file that is not GLB");
  EXPECT_EQ(probe_bytes("\x89PNG\r\n\x1a\n....").found, "a PNG image");
  EXPECT_EQ(probe_bytes("[1, 2]").kind, InputKind::OtherJson);
  EXPECT_EQ(probe_bytes(R"({"a": {"asset": 1}})").kind, InputKind::OtherJson) << "only top-level keys count";
  EXPECT_EQ(probe_bytes(R"({"scene": 0, "asset": {"version": "2.0"}})").kind, InputKind::GltfJson);
  // A truncated or broken glTF still counts as one when "asset" came before the damage: the
  // loader then reports the real syntax error with its position.
  EXPECT_EQ(probe_bytes(R"({"asset": {"version": "2.0"}, "nodes": [)").kind, InputKind::GltfJson);
  EXPECT_EQ(probe_bytes("\xef\xbb\xbf {\"version\": 1, \"duration\": 3}").kind, InputKind::Path);
  EXPECT_EQ(probe_input(testing::TempDir()).kind, InputKind::NotRegular);
  EXPECT_EQ(probe_input((kSource / "no-such-file.glb").string()).kind, InputKind::Missing);
  EXPECT_EQ(probe_input("/dev/null").kind, InputKind::NotRegular);
}

}  // namespace
}  // namespace flythrough

// sequence.json (app/sequence.h): what every chunk of a job writes must be the same bytes and read
// back to the same record; damaged records are refused with the key at fault.
#include "app/sequence.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace flythrough {
namespace {

namespace fs = std::filesystem;

SequenceRecord example() {
  SequenceRecord r;
  r.frames = "0-900:30";
  r.frame_count = 31;
  r.grid_frames = 901;
  r.fps = 29.97;
  r.width = 320;
  r.height = 180;
  r.channels = 4;
  r.scene = {"scene.glb", content_hash(std::vector<std::uint8_t>{1, 2, 3})};
  r.path = {"path.json", content_hash(std::vector<std::uint8_t>{})};
  return r;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path file = fs::path(testing::TempDir()) / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

TEST(Sequence, HashIsXxh3Of128BitsAsHex) {
  // Expected values from an independent implementation: Python's xxhash 3.x, xxh3_128_hexdigest.
  EXPECT_EQ(content_hash({}), "xxh3-128:99aa06d3014798d86001c324468d497f");
  EXPECT_EQ(content_hash(std::vector<std::uint8_t>{1, 2, 3}), "xxh3-128:ac77eb88cbc4b8d4ebce9b7632ae733b");
  EXPECT_NE(content_hash(std::vector<std::uint8_t>{0}), content_hash(std::vector<std::uint8_t>{1}));
}

TEST(Sequence, WritesDeterministicTextThatReadsBack) {
  const std::string text = sequence_json(example());
  EXPECT_EQ(text, sequence_json(example()));
  const auto back = read_sequence_json(write_temp("seq_ok.json", text).string());
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->frames, "0-900:30");
  EXPECT_EQ(back->frame_count, 31);
  EXPECT_EQ(back->grid_frames, 901);
  EXPECT_EQ(back->fps, 29.97);
  EXPECT_EQ(back->channels, 4);
  EXPECT_EQ(back->scene.hash, example().scene.hash);
  EXPECT_EQ(sequence_json(*back), text);
}

TEST(Sequence, DamagedRecordsNameTheKey) {
  std::string text = sequence_json(example());
  const auto replace = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const auto missing =
      read_sequence_json(write_temp("seq_missing.json", replace(text, "\"grid_frames\"", "\"grid\"")).string());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().where, "/grid_frames");
  const auto typed =
      read_sequence_json(write_temp("seq_type.json", replace(text, "\"w\": 320", "\"w\": \"320\"")).string());
  ASSERT_FALSE(typed);
  EXPECT_EQ(typed.error().where, "/w");
  EXPECT_FALSE(read_sequence_json(write_temp("seq_syntax.json", "{").string()));
  EXPECT_FALSE(read_sequence_json((fs::path(testing::TempDir()) / "no-such-sequence.json").string()));
  const auto version = read_sequence_json(
      write_temp("seq_v2.json", replace(text, "\"flythrough_sequence\": 1", "\"flythrough_sequence\": 2")).string());
  ASSERT_FALSE(version);
  EXPECT_EQ(version.error().where, "/flythrough_sequence");
  // Below a key's minimum: nlohmann reads 2 as unsigned, whose range check once tested the maximum only.
  const auto channels = parse_sequence_json(replace(text, "\"channels\": 4", "\"channels\": 2"), "seq.json");
  ASSERT_FALSE(channels);
  EXPECT_EQ(channels.error().message(), "seq.json: /channels: must be an integer in 3..4, got 2");
  std::string no_passes = text;
  const std::size_t open = no_passes.find("\"passes\": [");
  ASSERT_NE(open, std::string::npos);
  no_passes.erase(open + 11, no_passes.find(']', open) - open - 11);  // "passes": []
  const auto passes = parse_sequence_json(no_passes, "seq.json");
  ASSERT_FALSE(passes) << no_passes;
  EXPECT_EQ(passes.error().message(), "seq.json: /passes: must list color first, as render writes it");
}

// --annotations and --classes are recorded only when given, so older records read as before.
TEST(Sequence, AnnotationsAndClassTableRoundTrip) {
  EXPECT_EQ(sequence_json(example()).find("annotations"), std::string::npos);
  SequenceRecord r = example();
  r.annotations = {"coco"};
  r.classes = {{"car", {"Car*", "Truck"}}, {"tree", {}}};
  const std::string text = sequence_json(r);
  const auto back = parse_sequence_json(text, "seq.json");
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->annotations, r.annotations);
  ASSERT_EQ(back->classes.size(), 2u);
  EXPECT_EQ(back->classes[0].node_patterns, r.classes[0].node_patterns);
  EXPECT_EQ(sequence_json(*back), text);
}

TEST(Sequence, DamagedAnnotationKeysNameTheKey) {
  const std::string base = sequence_json(example());
  const auto with = [&](const std::string& keys) { return "{" + keys + "," + base.substr(1); };
  const std::pair<std::string, std::string> cases[] = {
      {R"("annotations": ["yolo"])", "seq.json: /annotations/0: expected [\"coco\"], the one annotation format"},
      {R"("annotations": ["coco", "coco"])",
       "seq.json: /annotations/1: expected [\"coco\"], the one annotation format"},
      {R"("annotations": "coco")", "seq.json: /annotations: has the wrong type"},
      {R"("classes": [])", "seq.json: /classes: must be a list of 1..65535 classes"},
      {R"("classes": {"a": 1})", "seq.json: /classes: must be a list of 1..65535 classes"},
      {R"("classes": [{"name": "a"}])", "seq.json: /classes/0/nodes: missing"},
      {R"("classes": [{"name": "", "nodes": []}])", "seq.json: /classes/0/name: a class needs a name"},
      {R"("classes": [{"name": "a", "nodes": [1]}])", "seq.json: /classes/0/nodes/0: has the wrong type"},
      {R"("classes": [{"name": "a", "nodes": []}, {"name": "a", "nodes": []}])",
       "seq.json: /classes/1/name: \"a\" is listed twice"},
  };
  for (const auto& [keys, message] : cases) {
    const auto read = parse_sequence_json(with(keys), "seq.json");
    ASSERT_FALSE(read) << keys;
    EXPECT_EQ(read.error().message(), message) << keys;
  }
}

}  // namespace
}  // namespace flythrough

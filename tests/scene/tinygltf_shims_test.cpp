// One test per tinygltf 2.7.0 behaviour that src/scene/detail/tinygltf_shims mirrors. Each runs
// tinygltf itself (compiled into flythrough_scene) next to the shim, so an upgrade of libtinygltf-dev
// that changes the behaviour fails the test named after it, not a scene load somewhere else.
#include "scene/detail/tinygltf_shims.h"

#include "scene/detail/glb.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace flythrough::detail {
namespace {

std::string base64(const std::string& bytes) {
  static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

std::string one_buffer_gltf(const std::string& uri, std::size_t byte_length) {
  return R"({"asset": {"version": "2.0"}, "buffers": [{"uri": ")" + uri + R"(", "byteLength": )" +
         std::to_string(byte_length) + "}]}";
}

bool no_image_decoding(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                       void*) {
  return true;
}

struct TinygltfRun {
  bool ok = false;
  tinygltf::Model model;
  std::string err, warn;
};

// tinygltf as the loader drives it: files only from `served`, images not decoded.
void drive_like_the_loader(tinygltf::TinyGLTF& loader, ServedFiles& served) {
  loader.SetImageLoader(&no_image_decoding, nullptr);
  loader.SetFsCallbacks(served_file_callbacks(served));
}

TinygltfRun run_text(const std::string& json, ServedFiles& served) {
  TinygltfRun run;
  tinygltf::TinyGLTF loader;
  drive_like_the_loader(loader, served);
  run.ok = loader.LoadASCIIFromString(&run.model, &run.err, &run.warn, json.data(),
                                      static_cast<unsigned int>(json.size()), "");
  return run;
}

TinygltfRun run_binary(std::span<const std::uint8_t> glb) {
  ServedFiles served;
  TinygltfRun run;
  tinygltf::TinyGLTF loader;
  drive_like_the_loader(loader, served);
  run.ok = loader.LoadBinaryFromMemory(&run.model, &run.err, &run.warn, glb.data(),
                                       static_cast<unsigned int>(glb.size()), "");
  return run;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

// A GLB exactly as given: no padding added, the header length the sum of the parts.
std::vector<std::uint8_t> unpadded_glb(const std::string& json, const std::string& bin) {
  std::vector<std::uint8_t> out;
  put32(out, 0x46546C67);  // "glTF"
  put32(out, 2);
  put32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put32(out, static_cast<std::uint32_t>(json.size()));
  put32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  put32(out, static_cast<std::uint32_t>(bin.size()));
  put32(out, 0x004E4942);  // "BIN\0"
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(TinygltfShims, TinygltfAsksForExternalFilesByItsOwnUrlDecoding) {
  // '+' is a space and "%41" is 'A' in tinygltf's decoding; the served key must be the same name.
  const std::string uri = "my+data%41.bin";
  EXPECT_EQ(tinygltf_uri_decode(uri), "my dataA.bin");
  ServedFiles served;
  serve(served, uri, {'w', 'x', 'y', 'z'});
  const TinygltfRun run = run_text(one_buffer_gltf(uri, 4), served);
  ASSERT_TRUE(run.ok) << run.err;
  ASSERT_EQ(run.model.buffers.size(), 1u);
  EXPECT_EQ(std::string(run.model.buffers[0].data.begin(), run.model.buffers[0].data.end()), "wxyz");
}

TEST(TinygltfShims, TinygltfUrlDecodingTurnsAnInvalidEscapeIntoZeroNibbles) {
  EXPECT_EQ(tinygltf_uri_decode("a%4g.bin"), "a@.bin");  // 'g' counts as 0: 0x40
  ServedFiles served;
  serve(served, "a%4g.bin", {'1', '2', '3', '4'});
  const TinygltfRun run = run_text(one_buffer_gltf("a%4g.bin", 4), served);
  EXPECT_TRUE(run.ok) << run.err;
}

TEST(TinygltfShims, TinygltfDecodesExactlyTheseDataUriPrefixes) {
  const char* const decoded[] = {
      "data:application/octet-stream;base64,",
      "data:image/jpeg;base64,",
      "data:image/png;base64,",
      "data:image/bmp;base64,",
      "data:image/gif;base64,",
      "data:text/plain;base64,",
      "data:application/gltf-buffer;base64,",
  };
  for (const char* prefix : decoded) {
    const std::string uri = prefix + base64("abcd");
    EXPECT_TRUE(is_tinygltf_data_uri(uri)) << prefix;
    ServedFiles served;
    const TinygltfRun run = run_text(one_buffer_gltf(uri, 4), served);
    ASSERT_TRUE(run.ok) << prefix << ": " << run.err;
    EXPECT_EQ(std::string(run.model.buffers[0].data.begin(), run.model.buffers[0].data.end()), "abcd") << prefix;
  }
  // Any other data: URI is taken for a file name, which our callbacks never serve.
  const std::string other = "data:application/json;base64," + base64("abcd");
  EXPECT_FALSE(is_tinygltf_data_uri(other));
  ServedFiles served;
  EXPECT_FALSE(run_text(one_buffer_gltf(other, 4), served).ok);
}

TEST(TinygltfShims, TinygltfDecodesBase64DataUrisToThisManyBytes) {
  for (std::size_t n = 1; n <= 9; ++n) {
    const std::string uri = "data:application/octet-stream;base64," + base64(std::string(n, 'q'));
    EXPECT_EQ(data_uri_decoded_size(uri), n) << uri;
    ServedFiles served;
    const TinygltfRun run = run_text(one_buffer_gltf(uri, n), served);
    ASSERT_TRUE(run.ok) << uri << ": " << run.err;
    EXPECT_EQ(run.model.buffers[0].data.size(), data_uri_decoded_size(uri)) << uri;
  }
}

TEST(TinygltfShims, TinygltfWarnsAboutMissingImageFilesInTheseWords) {
  const std::string json = R"({"asset": {"version": "2.0"}, "images": [{"uri": "gone.png"}]})";
  ServedFiles served;
  const TinygltfRun run = run_text(json, served);
  ASSERT_TRUE(run.ok) << run.err;
  EXPECT_NE(run.warn.find("File not found"), std::string::npos) << run.warn;
  EXPECT_NE(run.warn.find("for image[0]"), std::string::npos) << run.warn;
  EXPECT_TRUE(tinygltf_warnings_to_keep(run.warn).empty()) << run.warn;
  const std::vector<std::string> kept = tinygltf_warnings_to_keep("File not found : x\nother\n\nlast");
  EXPECT_EQ(kept, (std::vector<std::string>{"other", "last"}));
}

TEST(TinygltfShims, TinygltfRejectsIndicesAccessorsWithoutBufferView) {
  // A Draco primitive's indices accessor has no buffer view (the data is in the Draco stream).
  const std::string json = R"({"asset": {"version": "2.0"},
    "buffers": [{"uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAA", "byteLength": 12}],
    "bufferViews": [{"buffer": 0, "byteLength": 12}],
    "accessors": [{"componentType": 5126, "count": 1, "type": "VEC3"},
                  {"componentType": 5125, "count": 3, "type": "SCALAR"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1,
      "extensions": {"KHR_draco_mesh_compression": {"bufferView": 0, "attributes": {"POSITION": 0}}}}]}]})";
  ServedFiles served;
  const TinygltfRun original = run_text(json, served);
  EXPECT_FALSE(original.ok);
  EXPECT_NE(original.err.find("invalid bufferView"), std::string::npos) << original.err;
  const TinygltfRun rewritten = run_text(without_draco_indices(bytes_of(json)), served);
  ASSERT_TRUE(rewritten.ok) << rewritten.err;
  EXPECT_EQ(rewritten.model.meshes[0].primitives[0].indices, -1);
}

TEST(TinygltfShims, TinygltfRejectsAGlbWhoseBinChunkIsNotFourByteAligned) {
  const std::string json = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 5}]})";
  const std::string padded_json = json + std::string((4 - json.size() % 4) % 4, ' ');
  const std::vector<std::uint8_t> unaligned = unpadded_glb(padded_json, "12345");
  const TinygltfRun as_is = run_binary(unaligned);
  EXPECT_FALSE(as_is.ok);
  EXPECT_NE(as_is.err.find("BIN Chunk end does not aligned"), std::string::npos) << as_is.err;

  const Result<GlbLayout> layout = parse_glb(unaligned);
  ASSERT_TRUE(layout) << layout.error().what;
  const std::vector<std::uint8_t> rebuilt = glb_for_tinygltf(*layout, layout->json, false);
  ASSERT_FALSE(rebuilt.empty());
  const TinygltfRun fixed = run_binary(rebuilt);
  ASSERT_TRUE(fixed.ok) << fixed.err;
  EXPECT_EQ(std::string(fixed.model.buffers[0].data.begin(), fixed.model.buffers[0].data.begin() + 5), "12345");

  // A GLB already in tinygltf's shape is passed as it is.
  const std::string json4 = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4}]})";
  const std::vector<std::uint8_t> exact = write_glb(json4, bytes_of("1234"));
  EXPECT_TRUE(glb_for_tinygltf(*parse_glb(exact), parse_glb(exact)->json, false).empty());
  const TinygltfRun exact_run = run_binary(exact);
  EXPECT_TRUE(exact_run.ok) << exact_run.err;
}

TEST(TinygltfShims, TinygltfErrorTextMayHoldSeveralLines) {
  EXPECT_EQ(tinygltf_first_error_line("\n  first problem\nsecond\n"), "first problem");
  EXPECT_EQ(tinygltf_first_error_line(" \n"), "tinygltf could not parse the file");
  ServedFiles served;
  const TinygltfRun run = run_text(
      R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "a.bin", "byteLength": 4}, {"uri": "b.bin", "byteLength": 4}]})",
      served);
  ASSERT_FALSE(run.ok);
  const std::string line = tinygltf_first_error_line(run.err);
  EXPECT_FALSE(line.empty());
  EXPECT_EQ(line.find('\n'), std::string::npos) << run.err;
}

}  // namespace
}  // namespace flythrough::detail

namespace flythrough::detail {
namespace {

// glTF ignores an animation channel without target.node (KHR_animation_pointer's channels have
// none); tinygltf drops such a channel while parsing and still succeeds, so convert_animations.cpp
// never sees it (docs/animation.md, "Bad input").
TEST(TinygltfShims, TinygltfDropsAnAnimationChannelWithoutNode) {
  ServedFiles served;
  const TinygltfRun run = run_text(R"({"asset": {"version": "2.0"}, "nodes": [{}],
    "animations": [{"samplers": [{"input": 0, "output": 1}],
                    "channels": [{"sampler": 0, "target": {"path": "pointer"}},
                                 {"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]})",
                                   served);
  ASSERT_TRUE(run.ok) << run.err;
  ASSERT_EQ(run.model.animations.size(), 1u);
  ASSERT_EQ(run.model.animations[0].channels.size(), 1u);
  EXPECT_EQ(run.model.animations[0].channels[0].target_path, "translation");
}

}  // namespace
}  // namespace flythrough::detail

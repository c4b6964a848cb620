// The interop layer against closed forms: COLMAP's world-to-camera convention, the glTF camera
// animation written and read back, nerfstudio and transforms.json read back, and the importer's
// refusals. GL-free; no files but temporary ones.
#include "interop/camera_track.h"
#include "interop/gltf_camera.h"
#include "interop/gltf_camera_reader.h"
#include "interop/gltf_file.h"
#include "interop/pose_formats.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace flythrough {
namespace {

using std::numbers::pi;

CameraKey key_looking(dvec3 position, dvec3 forward, dvec3 up, double t = 0, double fov = 60) {
  return CameraKey{t, position, rotation_of(CameraFrame{glm::normalize(forward), glm::normalize(up)}), fov};
}

// COLMAP's qvec2rotmat (Hamilton, w first), written out independently of glm.
glm::dmat3 colmap_rotation(const dquat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  glm::dmat3 r;  // r[col][row]
  r[0][0] = 1 - 2 * y * y - 2 * z * z;
  r[1][0] = 2 * x * y - 2 * w * z;
  r[2][0] = 2 * z * x + 2 * w * y;
  r[0][1] = 2 * x * y + 2 * w * z;
  r[1][1] = 1 - 2 * x * x - 2 * z * z;
  r[2][1] = 2 * y * z - 2 * w * x;
  r[0][2] = 2 * z * x - 2 * w * y;
  r[1][2] = 2 * y * z + 2 * w * x;
  r[2][2] = 1 - 2 * x * x - 2 * y * y;
  return r;
}

// Rounding only: quaternions from exact axis-aligned frames are exact to a few ulps.
constexpr double kExact = 1e-15;

TEST(Colmap, CameraLookingDownMinusZAtTheOrigin) {
  dquat q;
  dvec3 t;
  colmap_pose(key_looking({0, 0, 5}, {0, 0, -1}, {0, 1, 0}), q, t);
  // R = diag(1, -1, -1): half a turn about X, q = (w 0, x 1, y 0, z 0); t = -R C = (0, 0, 5).
  EXPECT_NEAR(std::abs(q.x), 1, kExact);
  EXPECT_NEAR(q.w, 0, kExact);
  EXPECT_NEAR(glm::length(t - dvec3(0, 0, 5)), 0, kExact);
  // The origin is 5 in front of the camera (COLMAP's +Z forward), on the optical axis.
  const dvec3 origin = colmap_rotation(q) * dvec3(0) + t;
  EXPECT_NEAR(glm::length(origin - dvec3(0, 0, 5)), 0, kExact);
  // A point above the origin is above the image centre: COLMAP's Y points down.
  EXPECT_LT((colmap_rotation(q) * dvec3(0, 1, 0) + t).y, 0);
}

TEST(Colmap, CameraOnPlusXLookingAtTheOrigin) {
  dquat q;
  dvec3 t;
  colmap_pose(key_looking({3, 0, 0}, {-1, 0, 0}, {0, 1, 0}), q, t);
  // Rows of R: right (0, 0, -1), down (0, -1, 0), forward (-1, 0, 0).
  const glm::dmat3 r = colmap_rotation(q);
  const glm::dmat3 expected = glm::transpose(glm::dmat3(dvec3(0, 0, -1), dvec3(0, -1, 0), dvec3(-1, 0, 0)));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(r[c] - expected[c]), 0, kExact) << c;
  EXPECT_GE(q.w, 0);
  EXPECT_NEAR(glm::length(t - dvec3(0, 0, 3)), 0, kExact);
  // A point toward -Z in the world is to the camera's right (+X in COLMAP's image).
  EXPECT_GT((r * dvec3(0, 0, -1) + t).x, 0);
}

TEST(Colmap, ModelFilesNameTheFramesAndIntrinsics) {
  CameraTrack track;
  track.keys = {key_looking({0, 0, 5}, {0, 0, -1}, {0, 1, 0}, 0, 90),
                key_looking({1, 0, 5}, {0, 0, -1}, {0, 1, 0}, 1, 90)};
  const ColmapModel model = colmap_model(track, 640, 480);
  // fov 90: f = (h / 2) / tan(45 deg) = 240 (to rounding of tan).
  EXPECT_NE(model.cameras.find("\n1 PINHOLE 640 480 240"), std::string::npos) << model.cameras;
  EXPECT_NE(model.images.find(" 1 frame_00000.png\n\n2 "), std::string::npos) << model.images;
  EXPECT_NE(model.points3D.find("Number of points: 0"), std::string::npos);
}

CameraTrack moving_track(bool varying_fov) {
  CameraTrack track;
  track.fps = 24;
  for (int k = 0; k < 30; ++k) {
    const double a = 0.1 * k;
    track.keys.push_back(key_looking({4 * std::cos(a), 1 + 0.1 * k, 4 * std::sin(a)},
                                     {-std::cos(a), -0.2, -std::sin(a)}, {0, 1, 0}, k / 24.0,
                                     varying_fov ? 50 + k : 60));
  }
  track.duration = track.keys.back().t;
  return track;
}

TEST(Gltf, WrittenAnimationReadsBackAtEveryKey) {
  const CameraTrack track = moving_track(true);
  GltfFile file;
  file.name = "memory.glb";
  file.glb = file.has_bin = true;
  file.doc = new_gltf_document();
  append_camera_animation(file.doc, file.bin, 0, track, {1.5, 0.01, "cam"});
  finish_buffer(file.doc, 0, file.bin, false);
  const auto back = read_gltf_camera(file, "");
  ASSERT_TRUE(back) << back.error().message();
  ASSERT_EQ(back->keys.size(), track.keys.size());
  EXPECT_EQ(back->fps, 24);  // float times snapped back onto k / 24
  for (size_t k = 0; k < track.keys.size(); ++k) {
    EXPECT_EQ(back->keys[k].t, track.keys[k].t);
    // float32 storage: 2^-24 relative, a few times over for the rotation's reconstruction.
    EXPECT_NEAR(glm::length(back->keys[k].position - track.keys[k].position), 0, 1e-6);
    EXPECT_NEAR(std::abs(glm::dot(back->keys[k].rotation, track.keys[k].rotation)), 1, 1e-6);
    EXPECT_NEAR(back->keys[k].fov_deg, track.keys[k].fov_deg, 1e-5);
  }
  EXPECT_EQ(file.doc["extensionsUsed"][0], "KHR_animation_pointer");
  EXPECT_EQ(file.doc["cameras"][0]["perspective"]["aspectRatio"], 1.5);
  // Selected by camera index and by name too; a missing one is refused.
  EXPECT_TRUE(read_gltf_camera(file, "0"));
  EXPECT_TRUE(read_gltf_camera(file, "cam"));
  const auto missing = read_gltf_camera(file, "7");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message(), "memory.glb: --camera 7: no node holds camera 7");
}

TEST(Gltf, DataUriBufferRoundTrips) {
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 256; ++i) bytes.push_back(uint8_t(i * 7));
  for (size_t n : {size_t(0), size_t(1), size_t(2), size_t(3), bytes.size()}) {
    GltfFile file;
    file.doc = new_gltf_document();
    const std::vector<uint8_t> part(bytes.begin(), bytes.begin() + long(n));
    finish_buffer(file.doc, 0, part, true);
    const auto back = buffer_bytes(file, 0);
    ASSERT_TRUE(back) << back.error().message();
    EXPECT_EQ(*back, part) << n;
  }
}

TEST(Nerfstudio, BakedPosesReadBackExactly) {
  PathSpec spec;
  spec.duration = 2;
  spec.fps = 10;
  spec.curve.points = {KnotSpec{{0, 1, 0}, {}, {}}, KnotSpec{{4, 1, -2}, {}, {}}, KnotSpec{{8, 2, 0}, {}, {}}};
  const CameraPath path = CameraPath::build(spec).value();
  const CameraTrack track = bake_track(path, 10);
  const std::string text = nerfstudio_camera_path(path, track, 640, 480);
  const auto back = read_nerfstudio(text, "camera_path.json", false);
  ASSERT_TRUE(back) << back.error().message();
  ASSERT_EQ(back->keys.size(), 21u);
  for (size_t k = 0; k < track.keys.size(); ++k) {
    EXPECT_EQ(back->keys[k].t, track.keys[k].t);
    EXPECT_NEAR(glm::length(back->keys[k].position - track.keys[k].position), 0, 1e-15);  // decimal round trip
    EXPECT_NEAR(std::abs(glm::dot(back->keys[k].rotation, track.keys[k].rotation)), 1, 1e-15);
  }
  // Keyframes: one per knot, transitions the times between knots, summing to the duration.
  const auto keys = read_nerfstudio(text, "camera_path.json", true);
  ASSERT_TRUE(keys) << keys.error().message();
  ASSERT_EQ(keys->keys.size(), 3u);
  EXPECT_NEAR(keys->duration, 2, 1e-11);
  EXPECT_NEAR(glm::length(keys->keys[1].position - dvec3(4, 1, -2)), 0, 1e-12);
}

TEST(Import, RefusesWhatIsNoPath) {
  CameraTrack one;
  one.keys = {key_looking({0, 0, 0}, {0, 0, -1}, {0, 1, 0})};
  EXPECT_EQ(path_from_track(one, "a.gltf").error().message(),
            "a.gltf: the camera has 1 key(s); a path needs at least 2 (an animated camera)");
  CameraTrack still = moving_track(false);
  still.keys[3].position = still.keys[2].position;
  EXPECT_EQ(path_from_track(still, "b.gltf").error().where, "key 3");
  const auto ok = path_from_track(moving_track(false), "c.gltf");
  ASSERT_TRUE(ok) << ok.error().message();
  EXPECT_EQ(ok->orientation.mode, OrientationMode::Keyed);
  EXPECT_TRUE(ok->fov_keys.empty());  // a constant fov stays one number
}

TEST(Transforms, ReadsMatricesTimesAndFov) {
  const std::string text = R"({"fl_x": 100, "fl_y": 100, "w": 200, "h": 200, "frames": [
    {"file_path": "a.png", "time": 0, "transform_matrix": [[1,0,0,0],[0,1,0,1],[0,0,1,5],[0,0,0,1]]},
    {"file_path": "b.png", "time": 0.5, "transform_matrix": [[1,0,0,1],[0,1,0,1],[0,0,1,5],[0,0,0,1]]}]})";
  const auto track = read_transforms(text, "t.json");
  ASSERT_TRUE(track) << track.error().message();
  ASSERT_EQ(track->keys.size(), 2u);
  EXPECT_EQ(track->fps, 2);
  EXPECT_NEAR(track->keys[0].fov_deg, 90, 1e-12);  // fl_y = h / 2
  const CameraFrame f = frame_of(track->keys[1].rotation);
  EXPECT_NEAR(glm::length(f.forward - dvec3(0, 0, -1)), 0, kExact);
  EXPECT_EQ(track->keys[1].position, dvec3(1, 1, 5));
  const auto bad = read_transforms(R"({"frames": [{"transform_matrix": [[1,0,0]]}]})", "t.json");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message(), "t.json: /frames/0/transform_matrix: expected a 4x4 matrix (16 numbers, row-major)");
}

}  // namespace
}  // namespace flythrough

namespace flythrough {
namespace {

// The animated camera of tests/data/interop/good, held in memory, with `edit` applied to its JSON.
template <class Edit>
Result<CameraTrack> read_edited_camera(Edit edit) {
  GltfFile file;
  file.name = "memory.gltf";
  file.doc = new_gltf_document();
  CameraTrack track;
  track.keys = {key_looking({0, 1, 5}, {0, 0, -1}, {0, 1, 0}, 0), key_looking({1, 1, 5}, {0, 0, -1}, {0, 1, 0}, 1)};
  track.duration = 1;
  std::vector<uint8_t> bin;
  append_camera_animation(file.doc, bin, 0, track, {});
  finish_buffer(file.doc, 0, bin, true);
  edit(file.doc);
  return read_gltf_camera(file, "");
}

// Counts, offsets and strides whose products wrap in 64 bits are refused before any copy (issue 27:
// count 2^62 of VEC4 floats is 2^64 bytes, 0 after wrapping, which overran the copy).
TEST(GltfHostile, WrappingCountsAndOffsetsAreErrors) {
  EXPECT_TRUE(read_edited_camera([](GltfJson&) {}));
  const struct {
    const char* pointer;
    GltfJson value;
    const char* message;
  } cases[] = {
      {"/accessors/2/count", std::uint64_t{1} << 62,
       "memory.gltf: /accessors/2/count: expected an integer from 0 to 9007199254740992, got 4611686018427387904"},
      {"/accessors/2/count", std::uint64_t{1} << 52, "memory.gltf: /accessors/2: its data runs past"},
      {"/accessors/2/count", 0, "memory.gltf: /accessors/2/count: must be at least 1"},
      {"/accessors/2/byteOffset", (std::uint64_t{1} << 53) - 4, "memory.gltf: /accessors/2: its data runs past"},
      {"/bufferViews/2/byteOffset", (std::uint64_t{1} << 53), "memory.gltf: /bufferViews/2: runs past the end"},
      {"/bufferViews/2/byteLength", (std::uint64_t{1} << 53), "memory.gltf: /bufferViews/2: runs past the end"},
      {"/bufferViews/2/byteStride", 4, "memory.gltf: /bufferViews/2/byteStride: is smaller than one element"},
      {"/bufferViews/2/byteStride", -16, "memory.gltf: /bufferViews/2/byteStride: expected an integer"},
      {"/accessors/2/count", 1.5,
       "memory.gltf: /accessors/2/count: expected an integer from 0 to 9007199254740992, got 1.5"},
      {"/nodes/0/camera", "0", "memory.gltf: /nodes/0/camera: expected an integer"},
      {"/nodes/0/rotation", "turn", "memory.gltf: /nodes/0/rotation: expected an array of 4 numbers, got string"},
      {"/cameras/0/perspective", 1, "memory.gltf: /cameras/0/perspective: expected an object, got number"},
      {"/animations/0/samplers/0/input", -1, "memory.gltf: /animations/0/samplers/0/input: expected an integer"},
  };
  for (const auto& c : cases) {
    const auto r = read_edited_camera([&](GltfJson& doc) { doc[GltfJson::json_pointer(c.pointer)] = c.value; });
    ASSERT_FALSE(r) << c.pointer;
    EXPECT_EQ(r.error().message().rfind(c.message, 0), 0u) << r.error().message();
  }
}

// A glTF held in memory has no folder: its external buffers are errors, as for the scene loader.
TEST(GltfHostile, NoFolderNoExternalFiles) {
  const std::string text = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4, "uri": "x.bin"}]})";
  const auto file = parse_gltf_file({reinterpret_cast<const uint8_t*>(text.data()), text.size()}, "m.gltf", {});
  ASSERT_TRUE(file);
  const auto bytes = buffer_bytes(*file, 0);
  ASSERT_FALSE(bytes);
  EXPECT_EQ(bytes.error().message(),
            "m.gltf: /buffers/0/uri: external file 'x.bin' cannot be resolved: no base folder was given");
}

// The scene loader's JSON limits (base/json_limits.h) hold for every JSON the importers parse.
TEST(GltfHostile, NestingPastTheSceneLimitIsRefused) {
  const std::string deep = std::string(300, '[') + std::string(300, ']');
  const std::string gltf = R"({"asset": {"version": "2.0"}, "extras": )" + deep + "}";
  const auto file = parse_gltf_file({reinterpret_cast<const uint8_t*>(gltf.data()), gltf.size()}, "m.gltf", {});
  ASSERT_FALSE(file);
  EXPECT_EQ(file.error().message(), "m.gltf: JSON: JSON nesting is deeper than 256 levels");
  const std::string ok = std::string(200, '[') + std::string(200, ']');
  const std::string fine = R"({"asset": {"version": "2.0"}, "extras": )" + ok + "}";
  EXPECT_TRUE(parse_gltf_file({reinterpret_cast<const uint8_t*>(fine.data()), fine.size()}, "m.gltf", {}));
  const auto ns = read_nerfstudio(R"({"camera_path": )" + deep + "}", "n.json", false);
  ASSERT_FALSE(ns);
  EXPECT_EQ(ns.error().message(), "n.json: JSON: JSON nesting is deeper than 256 levels");
}

// Wrong JSON types name the key's pointer and the expected type, never nlohmann's own text.
TEST(ImportHostile, WrongTypesNameTheKey) {
  const std::string pose = R"({"camera_to_world": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "fov": 50})";
  const struct {
    std::string text;
    bool keyframes;
    const char* message;
  } cases[] = {
      {R"({"fps": 30, "is_cycle": "no", "camera_path": [)" + pose + "]}", false,
       "c.json: /is_cycle: expected true or false, got string"},
      {R"({"fps": 30, "camera_path": [)" + pose + R"(, {"camera_to_world": "x", "fov": 50}]})", false,
       "c.json: /camera_path/1/camera_to_world: expected a 4x4 matrix (16 numbers, row-major), got string"},
      {R"({"fps": "30", "camera_path": []})", false, "c.json: /fps: expected a number, got string"},
      {R"({"keyframes": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "fov": 50,
           "override_transition_enabled": 1}]})",
       true, "c.json: /keyframes/0/override_transition_enabled: expected true or false, got number"},
      {R"({"keyframes": "k"})", true, "c.json: /keyframes: expected an array, got string"},
  };
  for (const auto& c : cases) {
    const auto r = read_nerfstudio(c.text, "c.json", c.keyframes);
    ASSERT_FALSE(r) << c.text;
    EXPECT_EQ(r.error().message(), c.message);
  }
  // nlohmann's DOM parser throws out_of_range (not a parse error) for 1e400: a fuzz finding.
  const auto overflow = read_nerfstudio(R"({"fps": 1e400, "camera_path": []})", "c.json", false);
  ASSERT_FALSE(overflow);
  EXPECT_EQ(overflow.error().message(), "c.json: JSON: number overflow parsing '1e400'");
  const auto t = read_transforms(R"({"frames": [7]})", "t.json");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().message(), "t.json: /frames/0: expected an object, got number");
}

}  // namespace
}  // namespace flythrough

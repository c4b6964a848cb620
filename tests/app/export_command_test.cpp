// `flythrough export` and `flythrough path from-gltf | from-nerfstudio | from-transforms`, end to
// end: export -> import -> `sample` reproduces the original path's frames at the exported frame
// times, and bad inputs are one-line errors with exit 2.
#include "run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSource = FLYTHROUGH_SOURCE_DIR;

json sample(const std::string& path_file) {
  const CommandResult r = run_flythrough("sample '" + path_file + "' --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json::array();
}

// Positions to 1e-6 of the path's extent (the issue's bar; glTF's float32 keys are ~1e-8 of it),
// frame vectors to 1e-6 (unit vectors from float32 quaternions: ~1e-7), fov to 1e-6 relative,
// times exactly (the importers recover the k / fps grid).
void expect_same_frames(const json& a, const json& b, const std::string& context) {
  ASSERT_EQ(a.size(), b.size()) << context;
  ASSERT_FALSE(a.empty()) << context;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const json& row : a) {
    int i = 0;
    for (const char* k : {"px", "py", "pz"}) {
      lo[i] = std::min(lo[i], row[k].get<double>());
      hi[i] = std::max(hi[i], row[k].get<double>());
      ++i;
    }
  }
  const double size = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  for (size_t r = 0; r < a.size(); ++r) {
    EXPECT_EQ(a[r]["time"].get<double>(), b[r]["time"].get<double>()) << context << " row " << r;
    for (const char* k : {"px", "py", "pz"})
      ASSERT_NEAR(a[r][k].get<double>(), b[r][k].get<double>(), 1e-6 * size) << context << " row " << r << " " << k;
    for (const char* k : {"fx", "fy", "fz", "ux", "uy", "uz"})
      ASSERT_NEAR(a[r][k].get<double>(), b[r][k].get<double>(), 1e-6) << context << " row " << r << " " << k;
    ASSERT_NEAR(a[r]["fov"].get<double>(), b[r]["fov"].get<double>(), 1e-6 * a[r]["fov"].get<double>()) << context;
  }
}

struct Format {
  const char* to;
  const char* file;
  const char* import;
};

const Format kFormats[] = {{"gltf", "camera.glb", "from-gltf"},
                           {"gltf", "camera.gltf", "from-gltf"},
                           {"nerfstudio", "camera_path.json", "from-nerfstudio"},
                           {"transforms", "transforms.json", "from-transforms"}};

// The default fly-through (open, constant fov), a path with fov keys and roll, and a closed keyed loop.
const char* const kPaths[] = {"scenes/default.path.json", "tests/data/paths/good/full.json",
                              "tests/data/paths/good/keyed-knot-times-closed.json"};

TEST(ExportRoundTrip, ImportedPathReproducesTheFramesInEveryFormat) {
  const fs::path dir = fresh_dir("ft_export", "round_trip");
  fs::create_directories(dir);
  for (const char* path : kPaths) {
    const std::string original = kSource + "/" + path;
    const json expected = sample(original);
    for (const Format& f : kFormats) {
      const std::string context = std::string(path) + " via " + f.file;
      const std::string out = (dir / f.file).string(), back = (dir / "back.path.json").string();
      CommandResult r = run_flythrough("export '" + original + "' --to " + f.to + " -o '" + out + "'");
      ASSERT_EQ(r.exit_code, 0) << context << ": " << r.err;
      r = run_flythrough("path " + std::string(f.import) + " '" + out + "' -o '" + back + "'");
      ASSERT_EQ(r.exit_code, 0) << context << ": " << r.err;
      expect_same_frames(expected, sample(back), context);
    }
  }
  fs::remove_all(dir);
}

TEST(ExportRoundTrip, FpsAndSizeOptionsSetTheGridAndIntrinsics) {
  const fs::path dir = fresh_dir("ft_export", "fps");
  fs::create_directories(dir);
  const std::string original = kSource + "/tests/data/paths/good/full.json", out = (dir / "cp.json").string();
  const CommandResult r =
      run_flythrough("export '" + original + "' --to nerfstudio --fps 10 --size 640x480 -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(slurp(out));
  EXPECT_EQ(doc["camera_path"].size(), 121u);  // 12 s at 10 fps, both ends
  EXPECT_EQ(doc["render_width"], 640);
  EXPECT_EQ(doc["render_height"], 480);
  EXPECT_EQ(doc["fps"], 10);
  EXPECT_EQ(doc["keyframes"].size(), 5u);  // one per knot
  EXPECT_EQ(doc["is_cycle"], false);
  EXPECT_DOUBLE_EQ(doc["camera_path"][0]["aspect"].get<double>(), 640.0 / 480.0);
  // --keyframes: the knots come back as knots, at the times the camera passes them.
  const std::string back = (dir / "k.path.json").string();
  ASSERT_EQ(run_flythrough("path from-nerfstudio '" + out + "' --keyframes -o '" + back + "'").exit_code, 0);
  const json path = json::parse(slurp(back)), knots = json::parse(slurp(original))["curve"]["points"];
  ASSERT_EQ(path["curve"]["points"].size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    const json& p = knots[i].is_array() ? knots[i] : knots[i]["p"];
    for (size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(path["curve"]["points"][i][c].get<double>(), p[c].get<double>(), 1e-9) << i;
  }
  fs::remove_all(dir);
}

TEST(ExportColmap, OneImageAFrameNamedLikeRender) {
  const fs::path dir = fresh_dir("ft_export", "colmap");
  const std::string original = kSource + "/tests/data/paths/good/keyed-knot-times-closed.json";
  const CommandResult r = run_flythrough("export '" + original + "' --to colmap -o '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"cameras.txt", "images.txt", "points3D.txt"}));
  const std::string images = slurp(dir / "images.txt");
  // 6 s at 24 fps, closed: 144 frames, frame_00000 .. frame_00143 (no duplicate end frame).
  EXPECT_NE(images.find(" frame_00143.png\n"), std::string::npos);
  EXPECT_EQ(images.find("frame_00144.png"), std::string::npos);
  EXPECT_NE(slurp(dir / "cameras.txt").find("\n1 PINHOLE 1280 720 "), std::string::npos);
  fs::remove_all(dir);
}

// --to transforms is render's cameras.json without rendering: the same bytes (144 frames at 16x9).
TEST(ExportTransforms, IsRendersCamerasJsonByteForByte) {
  const fs::path dir = fresh_dir("ft_export", "transforms");
  const std::string path = kSource + "/tests/data/paths/good/keyed-knot-times-closed.json";
  CommandResult r = run_flythrough("render '" + kSource + "/scenes/test/course.gltf' '" + path +
                                   "' --size 16x9 --quiet -o '" + (dir / "render").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_flythrough("export '" + path + "' --to transforms --size 16x9 -o '" + (dir / "t.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "t.json"), slurp(dir / "render/cameras.json"));
  fs::remove_all(dir);
}

// --to opencv writes each frame's K, R, t alone: the same numbers as cameras.json's "opencv" (exactly:
// one writer prints both), under the same frame names.
TEST(ExportOpenCv, IsCamerasJsonsOpenCvPartPerFrame) {
  const fs::path dir = fresh_dir("ft_export", "opencv");
  fs::create_directories(dir);
  const std::string path = kSource + "/tests/data/paths/good/keyed-knot-times-closed.json";
  CommandResult r =
      run_flythrough("export '" + path + "' --to transforms --size 64x48 -o '" + (dir / "t.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_flythrough("export '" + path + "' --to opencv --size 64x48 -o '" + (dir / "cv.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("144 poses at 24 fps as opencv"), std::string::npos) << r.err;
  const auto transforms = nlohmann::json::parse(slurp(dir / "t.json"));
  const auto opencv = nlohmann::json::parse(slurp(dir / "cv.json"));
  EXPECT_EQ(opencv["w"], 64);
  EXPECT_EQ(opencv["h"], 48);
  ASSERT_EQ(opencv["frames"].size(), transforms["frames"].size());
  for (std::size_t k = 0; k < opencv["frames"].size(); ++k) {
    const auto& a = opencv["frames"][k];
    const auto& b = transforms["frames"][k];
    EXPECT_EQ(a["file_path"], b["file_path"]);
    for (const char* key : {"K", "R", "t"}) EXPECT_EQ(a[key], b["opencv"][key]) << "frame " << k << " " << key;
  }
  fs::remove_all(dir);
}

TEST(ExportWithScene, SceneInAnotherFolderKeepsItsFilesAndGainsTheCamera) {
  const fs::path samples = fs::path(kSource) / "../shared/gltf-samples/Cameras/glTF/Cameras.gltf";
  if (!fs::exists(samples)) GTEST_SKIP() << "../shared/gltf-samples absent";
  const fs::path dir = fresh_dir("ft_export", "with_scene");
  fs::create_directories(dir);
  const std::string out = (dir / "cameras-flythrough.gltf").string();
  const std::string original = kSource + "/scenes/default.path.json";
  CommandResult r =
      run_flythrough("export '" + original + "' --to gltf --with-scene '" + samples.string() + "' -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(slurp(out)), source = json::parse(slurp(samples));
  // Appended, nothing rewritten: the scene's own nodes, cameras and meshes come first, as they were.
  EXPECT_EQ(doc["nodes"].size(), source["nodes"].size() + 1);
  EXPECT_EQ(doc["cameras"][0], source["cameras"][0]);
  EXPECT_EQ(doc["meshes"], source["meshes"]);
  // The scene's .bin is referred to from the new folder; the camera's keys ride in a data: URI.
  EXPECT_TRUE(fs::exists(dir / doc["buffers"][0]["uri"].get<std::string>()));
  // Its own static cameras stay; the first animated camera is ours and imports back.
  r = run_flythrough("path from-gltf '" + out + "' -o '" + (dir / "back.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_frames(sample(original), sample((dir / "back.json").string()), "Cameras.gltf + camera");
  fs::remove_all(dir);
}

// render --camera gltf:N: the exported camera, rendered through the scene that holds it, has the
// poses of the original path (cameras.json to 1e-6 of the path's extent: float32 keys), and a
// still camera renders one frame at its node's pose.
TEST(RenderGltfCamera, FliesTheScenesOwnCamera) {
  const fs::path dir = fresh_dir("ft_export", "render_camera");
  fs::create_directories(dir);
  const std::string scene = (dir / "course.gltf").string(), path = kSource + "/scenes/default.path.json";
  CommandResult r = run_flythrough("export '" + path + "' --to gltf --with-scene '" + kSource +
                                   "/scenes/test/course.gltf' -o '" + scene + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string common = " --size 64x36 --frames 0,450,900 --quiet -o ";
  r = run_flythrough("render '" + scene + "' --camera gltf:0" + common + "'" + (dir / "own").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_flythrough("render '" + kSource + "/scenes/test/course.gltf' '" + path + "'" + common + "'" +
                     (dir / "path").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json own = json::parse(slurp(dir / "own/cameras.json")),
             original = json::parse(slurp(dir / "path/cameras.json"));
  ASSERT_EQ(own["frames"].size(), 3u);
  for (size_t f = 0; f < 3; ++f) {
    EXPECT_EQ(own["frames"][f]["file_path"], original["frames"][f]["file_path"]);
    for (size_t i = 0; i < 3; ++i)
      for (size_t j = 0; j < 4; ++j)
        EXPECT_NEAR(own["frames"][f]["transform_matrix"][i][j].get<double>(),
                    original["frames"][f]["transform_matrix"][i][j].get<double>(), j == 3 ? 1e-6 * 50 : 1e-6)
            << f;
  }
  const fs::path cameras = fs::path(kSource) / "../shared/gltf-samples/Cameras/glTF/Cameras.gltf";
  if (fs::exists(cameras)) {
    r = run_flythrough("render '" + cameras.string() + "' --camera gltf:0 --size 64x36 --quiet -o '" +
                       (dir / "still").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json still = json::parse(slurp(dir / "still/cameras.json"));
    ASSERT_EQ(still["frames"].size(), 1u);
    // The sample's camera 0: node translation (0.5, 0.5, 3), no rotation.
    EXPECT_EQ(still["frames"][0]["transform_matrix"], json::parse("[[1,0,0,0.5],[0,1,0,0.5],[0,0,1,3],[0,0,0,1]]"));
  }
  fs::remove_all(dir);
}

struct BadCase {
  const char* args;     // after "flythrough "; {SRC} is the source folder, {OUT} a temporary folder
  const char* message;  // the whole stderr line after "flythrough: ", {SRC} and {OUT} substituted
};

const BadCase kBad[] = {
    {"export {SRC}/scenes/default.path.json --to gltf -o {OUT}/x.txt",
     "{OUT}/x.txt: -o: a glTF export is named .gltf or .glb"},
    {"export {SRC}/scenes/default.path.json --to gltf -o {OUT}/x.glb --size 0x5",
     "--size: expected WIDTHxHEIGHT with 1..16384 each, got \"0x5\""},
    {"export {SRC}/scenes/default.path.json --to gltf -o {OUT}/x.glb --fps nan",
     "--fps: must be a finite number > 0, got \"nan\" (see flythrough export --help)"},
    {"export {SRC}/scenes/default.path.json --to nerfstudio -o {OUT}/x.json --with-scene {SRC}/scenes/default.glb",
     "--with-scene: only with --to gltf"},
    {"export {SRC}/scenes/default.path.json --to gltf -o {OUT}/x.gltf --with-scene {SRC}/scenes/default.glb",
     "{OUT}/x.gltf: -o: a .glb scene is written as .glb"},
    {"export {SRC}/scenes/default.path.json --to gltf -o {OUT}/x.glb --with-scene {OUT}/missing.glb",
     "{OUT}/missing.glb: file: cannot open: not a regular file"},
    {"export {SRC}/scenes/default.glb --to gltf -o {OUT}/x.glb",
     "{SRC}/scenes/default.glb: file: expected a camera path file, found a GLB scene"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-static-camera.gltf",
     "{SRC}/tests/data/interop/bad/gltf-static-camera.gltf: the camera has 1 key(s); a path needs at least 2 (an animated camera)"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-no-camera.gltf",
     "{SRC}/tests/data/interop/bad/gltf-no-camera.gltf: /nodes: no node holds a camera"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-orthographic.gltf",
     "{SRC}/tests/data/interop/bad/gltf-orthographic.gltf: /cameras/0: only perspective cameras become paths (this one is orthographic)"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-accessor-past-buffer.gltf",
     "{SRC}/tests/data/interop/bad/gltf-accessor-past-buffer.gltf: /accessors/0: its data runs past its bufferView or buffer"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-not-json.gltf",
     "{SRC}/tests/data/interop/bad/gltf-not-json.gltf: JSON: not a glTF file"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-static-camera.gltf --camera Nope",
     "{SRC}/tests/data/interop/bad/gltf-static-camera.gltf: --camera Nope: no camera node or camera is named \"Nope\""},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-syntax.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-syntax.json: JSON: syntax error"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-fov-out-of-range.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-fov-out-of-range.json: /camera_path/1/fov: must be in (0, 180) degrees"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-matrix-short.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-matrix-short.json: /camera_path/0/camera_to_world: expected a 4x4 matrix (16 numbers, row-major)"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-fisheye.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-fisheye.json: /camera_type: only perspective camera paths are read, got \"fisheye\""},
    // The value is not echoed (it was, whole: nerfstudio_fuzzer's 30-minute run, tests/data/fuzz-regressions).
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-camera-type-array.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-camera-type-array.json: /camera_type: expected a string, got array"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-degenerate-rotation.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-degenerate-rotation.json: /camera_path/0: not a camera rotation (degenerate columns)"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-no-frames.json",
     "{SRC}/tests/data/interop/bad/transforms-no-frames.json: /frames: missing required key"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-one-frame.json",
     "{SRC}/tests/data/interop/bad/transforms-one-frame.json: the camera has 1 key(s); a path needs at least 2 (an animated camera)"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-same-place.json",
     "{SRC}/tests/data/interop/bad/transforms-same-place.json: key 1: the camera stays where key 0 put it"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-time-string.json",
     "{SRC}/tests/data/interop/bad/transforms-time-string.json: /frames/0/time: expected a number, got string"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-accessor-count-wraps.gltf",
     "{SRC}/tests/data/interop/bad/gltf-accessor-count-wraps.gltf: /accessors/2/count: expected an integer from 0 to 9007199254740992, got 4611686018427387904"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-accessor-count-negative.gltf",
     "{SRC}/tests/data/interop/bad/gltf-accessor-count-negative.gltf: /accessors/2/count: expected an integer from 0 to 9007199254740992, got -1"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-accessor-stride-past-view.gltf",
     "{SRC}/tests/data/interop/bad/gltf-accessor-stride-past-view.gltf: /accessors/2: its data runs past its bufferView or buffer"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-accessor-offset-huge.gltf",
     "{SRC}/tests/data/interop/bad/gltf-accessor-offset-huge.gltf: /accessors/1: its data runs past its bufferView or buffer"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-view-offset-huge.gltf",
     "{SRC}/tests/data/interop/bad/gltf-view-offset-huge.gltf: /bufferViews/1/byteOffset: expected an integer from 0 to 9007199254740992, got 9223372036854775808"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-accessor-count-string.gltf",
     "{SRC}/tests/data/interop/bad/gltf-accessor-count-string.gltf: /accessors/0/count: expected an integer from 0 to 9007199254740992, got string"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-camera-type-number.gltf",
     "{SRC}/tests/data/interop/bad/gltf-camera-type-number.gltf: /cameras/0/type: expected a string, got number"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-translation-string.gltf",
     "{SRC}/tests/data/interop/bad/gltf-translation-string.gltf: /nodes/0/translation: expected an array of 3 numbers, got string"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-interpolation-number.gltf",
     "{SRC}/tests/data/interop/bad/gltf-interpolation-number.gltf: /animations/0/samplers/0/interpolation: expected a string, got number"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-buffer-dotdot.gltf",
     "{SRC}/tests/data/interop/bad/gltf-buffer-dotdot.gltf: /buffers/0/uri: URI '../good/gltf-animated-camera.bin' escapes the scene folder"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-buffer-percent-dots.gltf",
     "{SRC}/tests/data/interop/bad/gltf-buffer-percent-dots.gltf: /buffers/0/uri: URI '%2e%2e/good/gltf-animated-camera.bin' escapes the scene folder"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-buffer-absolute.gltf",
     "{SRC}/tests/data/interop/bad/gltf-buffer-absolute.gltf: /buffers/0/uri: absolute path '/etc/passwd' is not allowed (files must be inside the scene folder)"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-buffer-file-scheme.gltf",
     "{SRC}/tests/data/interop/bad/gltf-buffer-file-scheme.gltf: /buffers/0/uri: file: URI 'file:///etc/passwd' is not allowed (files must be inside the scene folder)"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-buffer-missing.gltf",
     "{SRC}/tests/data/interop/bad/gltf-buffer-missing.gltf: /buffers/0/uri: cannot open '{SRC}/tests/data/interop/bad/gltf-missing.bin': No such file or directory"},
    {"path from-gltf {SRC}/tests/data/interop/bad/gltf-nested-extras.gltf",
     "{SRC}/tests/data/interop/bad/gltf-nested-extras.gltf: JSON: JSON nesting is deeper than 256 levels"},
    {"export {SRC}/scenes/default.path.json --to gltf -o {OUT}/x.gltf --with-scene {SRC}/tests/data/interop/bad/gltf-nested-extras.gltf",
     "{SRC}/tests/data/interop/bad/gltf-nested-extras.gltf: JSON: JSON nesting is deeper than 256 levels"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-camera-to-world-string.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-camera-to-world-string.json: /camera_path/3/camera_to_world: expected a 4x4 matrix (16 numbers, row-major), got string"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-is-cycle-string.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-is-cycle-string.json: /is_cycle: expected true or false, got string"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-pose-not-object.json",
     "{SRC}/tests/data/interop/bad/nerfstudio-pose-not-object.json: /camera_path/1: expected an object, got array"},
    {"path from-nerfstudio {SRC}/tests/data/interop/bad/nerfstudio-override-enabled-string.json --keyframes",
     "{SRC}/tests/data/interop/bad/nerfstudio-override-enabled-string.json: /keyframes/0/override_transition_enabled: expected true or false, got string"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-frame-not-object.json",
     "{SRC}/tests/data/interop/bad/transforms-frame-not-object.json: /frames/2: expected an object, got string"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-row-string.json",
     "{SRC}/tests/data/interop/bad/transforms-row-string.json: /frames/0/transform_matrix/1: expected a row of 4 numbers, got string"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-angle-string.json",
     "{SRC}/tests/data/interop/bad/transforms-angle-string.json: /camera_angle_x: expected a number, got string"},
    {"path from-transforms {SRC}/tests/data/interop/bad/transforms-nested.json",
     "{SRC}/tests/data/interop/bad/transforms-nested.json: JSON: JSON nesting is deeper than 256 levels"},
    {"path from-transforms {OUT}/missing.json", "{OUT}/missing.json: file: cannot open: not a regular file"},
    {"render {SRC}/scenes/test/course.gltf --camera foo -o {OUT}/r",
     "--camera: expected gltf:N or gltf:NAME (a camera of the scene), got \"foo\""},
    {"render {SRC}/scenes/test/course.gltf --camera gltf:3 -o {OUT}/r",
     "{SRC}/scenes/test/course.gltf: /nodes: no node holds a camera"},
    {"render {SRC}/scenes/test/course.gltf {SRC}/scenes/default.path.json --camera gltf:0 -o {OUT}/r",
     "{SRC}/scenes/default.path.json: --camera gltf:... is the path; give no path file with it"},
};

std::string substitute(std::string text, const std::string& out) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{SRC}", kSource}, {"{OUT}", out}}) {
    for (size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, key.size(), value);
  }
  return text;
}

TEST(ExportBadInput, OneLineErrorsAndExit2) {
  const fs::path dir = fresh_dir("ft_export", "bad");
  fs::create_directories(dir);
  for (const BadCase& c : kBad) {
    const std::string args = substitute(c.args, dir.string());
    const CommandResult r = run_flythrough(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << "\n" << r.err;
    // The expected text is the message's start (library messages such as JSON parse details follow).
    EXPECT_EQ(r.err.rfind("flythrough: " + substitute(c.message, dir.string()), 0), 0u) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
  EXPECT_TRUE(files_in(dir).empty());  // nothing written on failure
  fs::remove_all(dir);
}

// A copy of the animated-camera glTF whose buffer is `uri` (the test data's good file otherwise).
void write_camera_gltf(const fs::path& file, const std::string& uri) {
  std::ifstream in(kSource + "/tests/data/interop/good/gltf-external-buffer.gltf");
  json doc = json::parse(in);
  doc["buffers"][0]["uri"] = uri;
  std::ofstream(file) << doc.dump();
}

// Buffer files under the scene loader's rule (base/file_uri.h): a FIFO, a folder or a device is
// refused before it is opened (a FIFO would hang), a link out of the folder is refused, and a plain
// file beside the scene is read.
TEST(ImportBufferFiles, KindsAndLinksUnderTheSceneRule) {
  const fs::path dir = fresh_dir("ft_import", "buffers");
  fs::create_directories(dir / "scene" / "folder.bin");
  fs::copy_file(kSource + "/tests/data/interop/good/gltf-animated-camera.bin", dir / "outside.bin");
  fs::copy_file(kSource + "/tests/data/interop/good/gltf-animated-camera.bin", dir / "scene" / "inside.bin");
  ASSERT_EQ(::mkfifo((dir / "scene" / "pipe.bin").c_str(), 0600), 0);
  fs::create_symlink(dir / "outside.bin", dir / "scene" / "link.bin");
  fs::create_symlink("/dev/zero", dir / "scene" / "zero.bin");
  const std::string scene = (dir / "scene").string();
  const struct {
    const char* uri;
    std::string message;  // after "flythrough: SCENE.gltf: /buffers/0/uri: "
  } cases[] = {
      {"pipe.bin", "'" + scene + "/pipe.bin' is a FIFO"},
      {"folder.bin", "'" + scene + "/folder.bin' is a directory"},
      {"zero.bin",
       "'" + scene + "/zero.bin' resolves (through a symbolic link) to '/dev/zero', outside the scene folder"},
      {"link.bin", "'" + scene + "/link.bin' resolves (through a symbolic link) to '" + (dir / "outside.bin").string() +
                       "', outside the scene folder; --allow-outside-links follows such links"},
  };
  for (const auto& c : cases) {
    const fs::path gltf = dir / "scene" / (std::string(c.uri) + ".gltf");
    write_camera_gltf(gltf, c.uri);
    const CommandResult r = run_flythrough("path from-gltf '" + gltf.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.uri << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("flythrough: " + gltf.string() + ": /buffers/0/uri: " + c.message, 0), 0u) << r.err;
  }
  write_camera_gltf(dir / "scene" / "inside.gltf", "inside.bin");
  const CommandResult ok = run_flythrough("path from-gltf '" + (dir / "scene" / "inside.gltf").string() + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  // --allow-outside-links follows the link out (as render's does), and reads what render would.
  const CommandResult followed =
      run_flythrough("path from-gltf --allow-outside-links '" + (dir / "scene" / "link.bin.gltf").string() + "'");
  EXPECT_EQ(followed.exit_code, 0) << followed.err;
  EXPECT_EQ(followed.out, ok.out);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

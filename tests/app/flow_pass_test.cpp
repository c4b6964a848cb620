// The optical-flow passes end to end (docs/dataset.md): `flow` and `backward_flow` against closed forms
// built only from the other passes and cameras.json. A static scene's flow is the reprojection of its
// depth pass through both frames' cameras (< 0.01 px away from edges); a node moving at a known speed
// under a (nearly) still camera moves by that speed in pixels; forward then backward returns to the
// start; KITTI's 16-bit PNG decodes to the EXR's values; chunks write the same files as one run; and
// a sensitivity case (the next frame's camera swapped for this one's) fails the reprojection.
#include "run_command.h"

#include "app/flow_pass.h"

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <png.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct Channels {
  int width = 0, height = 0;
  std::vector<float> values;  // interleaved, in the order asked for
  std::size_t n = 0;
  float at(int x, int y, std::size_t c) const { return values[(std::size_t(y) * std::size_t(width) + x) * n + c]; }
};

Channels read_exr(const fs::path& file, const std::vector<std::string>& names) {
  Imf::InputFile in(file.string().c_str());
  const auto box = in.header().dataWindow();
  Channels out{box.max.x - box.min.x + 1, box.max.y - box.min.y + 1, {}, names.size()};
  out.values.resize(std::size_t(out.width) * out.height * out.n);
  Imf::FrameBuffer buffer;
  for (std::size_t c = 0; c < out.n; ++c)
    buffer.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(out.values.data() + c),
                                       sizeof(float) * out.n, sizeof(float) * out.n * out.width));
  in.setFrameBuffer(buffer);
  in.readPixels(box.min.y, box.max.y);
  return out;
}

// The raw samples of a PNG as KITTI's devkit reads them (libpng, no gamma or color transform): 16-bit
// big-endian samples, `channels` a pixel.
std::vector<std::uint16_t> read_png_raw(const fs::path& file, int& width, int& height, int& channels) {
  std::FILE* fp = std::fopen(file.string().c_str(), "rb");
  EXPECT_NE(fp, nullptr) << file;
  if (!fp) return {};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, fp);
  png_read_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  width = int(png_get_image_width(png, info));
  height = int(png_get_image_height(png, info));
  channels = int(png_get_channels(png, info));
  const int depth = png_get_bit_depth(png, info);
  png_bytepp rows = png_get_rows(png, info);
  std::vector<std::uint16_t> out(std::size_t(width) * height * channels);
  for (int y = 0; y < height; ++y)
    for (int i = 0; i < width * channels; ++i)
      out[std::size_t(y) * width * channels + i] =
          depth == 16 ? std::uint16_t(rows[y][2 * i] << 8 | rows[y][2 * i + 1]) : rows[y][i];
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(fp);
  return out;
}

// A frame's camera from cameras.json: camera-to-world (OpenGL axes) and the intrinsics.
struct Camera {
  std::array<std::array<double, 4>, 4> m{};
  double fl = 0, cx = 0, cy = 0;
};

Camera camera_of(const Json& cameras, int index) {
  Camera c;
  c.fl = cameras.at("fl_x");
  c.cx = cameras.at("cx");
  c.cy = cameras.at("cy");
  const Json& m = cameras.at("frames").at(index).at("transform_matrix");
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) c.m[r][k] = m[r][k];
  return c;
}

using Vec3 = std::array<double, 3>;

// The world point at depth d (eye-space -z) under pixel centre (x + 0.5, y + 0.5).
Vec3 unproject(const Camera& c, int x, int y, double d) {
  const Vec3 eye{(x + 0.5 - c.cx) / c.fl * d, -(y + 0.5 - c.cy) / c.fl * d, -d};
  Vec3 w{};
  for (int r = 0; r < 3; ++r) w[r] = c.m[r][0] * eye[0] + c.m[r][1] * eye[1] + c.m[r][2] * eye[2] + c.m[r][3];
  return w;
}

// Where camera c draws world point p, in pixels (x right, y down).
std::array<double, 2> project(const Camera& c, const Vec3& p) {
  Vec3 e{};
  for (int k = 0; k < 3; ++k)  // R^T (p - t): the rotation's columns are the camera's axes
    e[k] = c.m[0][k] * (p[0] - c.m[0][3]) + c.m[1][k] * (p[1] - c.m[1][3]) + c.m[2][k] * (p[2] - c.m[2][3]);
  return {c.cx + c.fl * e[0] / -e[2], c.cy - c.fl * e[1] / -e[2]};
}

// Away from edges: the pixel and its 8 neighbours are covered and lie on one smooth surface. Inverse
// depth is affine in the pixel coordinates on a plane, so its second differences across the pixel
// (rows, columns, diagonals) stay under `curvature` (1%) of 1 / depth there and jump at an edge
// between surfaces; curved surfaces (a character, a sphere) need more.
bool interior(const Channels& depth, int x, int y, double curvature = 0.01) {
  if (x < 1 || y < 1 || x + 1 >= depth.width || y + 1 >= depth.height) return false;
  const auto inverse = [&](int dx, int dy) {
    const double d = depth.at(x + dx, y + dy, 0);
    return d > 0 ? 1 / d : -1.0;
  };
  const double centre = inverse(0, 0);
  static constexpr int kSteps[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  for (const auto& step : kSteps) {
    const double a = inverse(step[0], step[1]), b = inverse(-step[0], -step[1]);
    if (centre < 0 || a < 0 || b < 0 || std::abs(a + b - 2 * centre) > curvature * centre) return false;
  }
  return true;
}

struct Agreement {
  double max_error = 0, mean_flow = 0;
  int pixels = 0;
};

// The flow file against depth reprojected from camera a to camera b, with `motion` added to the
// world point of pixels `moving` says move (a node's displacement over the frame interval).
Agreement compare_reprojection(const Channels& flow, const Channels& depth, const Camera& a, const Camera& b,
                               const std::function<Vec3(int, int)>& motion = {}) {
  Agreement out;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      if (!interior(depth, x, y) || flow.at(x, y, 3) != 1 || flow.at(x, y, 2) != 0) continue;
      Vec3 p = unproject(a, x, y, depth.at(x, y, 0));
      if (motion) {
        const Vec3 v = motion(x, y);
        for (int k = 0; k < 3; ++k) p[k] += v[k];
      }
      const auto q = project(b, p);
      const double ex = q[0] - (x + 0.5) - flow.at(x, y, 0), ey = q[1] - (y + 0.5) - flow.at(x, y, 1);
      out.max_error = std::max(out.max_error, std::hypot(ex, ey));
      out.mean_flow += std::hypot(flow.at(x, y, 0), flow.at(x, y, 1));
      ++out.pixels;
    }
  if (out.pixels > 0) out.mean_flow /= out.pixels;
  return out;
}

const std::vector<std::string> kFlowChannels{"X", "Y", "occluded", "valid"};

// Depth comes from the GPU pass in float32 (about 1e-7 of the depth) and the flow from double
// reprojection of the CPU hit: 0.01 px, the issue's bound, is far above both.
constexpr double kReprojectionTolerance = 0.01;

TEST(FlowPass, StaticSceneFlowIsTheDepthReprojectedThroughBothCameras) {
  const fs::path dir = fresh_dir("ft_flow", "static");
  const auto run = run_flythrough("render -o " + dir.string() +
                                  " --size 64x36 --fps 5 --samples 1 --quiet --frames 40-42 --animation none"
                                  " --format exr --passes color,depth,flow,backward_flow");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json cameras = Json::parse(slurp(dir / "cameras.json"));
  const Json& frame = cameras.at("frames").at(1);
  EXPECT_EQ(frame.at("flow_file_path"), "frame_00041.flow.exr");
  EXPECT_EQ(frame.at("backward_flow_file_path"), "frame_00041.backward_flow.exr");
  const Camera c40 = camera_of(cameras, 0), c41 = camera_of(cameras, 1), c42 = camera_of(cameras, 2);
  const Channels depth = read_exr(dir / "frame_00041.depth.exr", {"Z"});
  const Channels forward = read_exr(dir / "frame_00041.flow.exr", kFlowChannels);
  const Channels backward = read_exr(dir / "frame_00041.backward_flow.exr", kFlowChannels);
  const Agreement f = compare_reprojection(forward, depth, c41, c42);
  const Agreement b = compare_reprojection(backward, depth, c41, c40);
  EXPECT_GT(f.pixels, 64 * 36 / 6);  // the sky and the edges are left out
  EXPECT_LT(f.max_error, kReprojectionTolerance) << "over " << f.pixels << " pixels, mean flow " << f.mean_flow;
  EXPECT_LT(b.max_error, kReprojectionTolerance) << "over " << b.pixels << " pixels";
  RecordProperty("forward_max_error_px", std::to_string(f.max_error));  // --gtest_output=xml shows them
  RecordProperty("backward_max_error_px", std::to_string(b.max_error));
  RecordProperty("mean_flow_px", std::to_string(f.mean_flow));
  EXPECT_GT(f.mean_flow, 0.2) << "the camera moves enough for the comparison to mean something";
  // Sensitivity: the next frame's camera swapped for this one's must fail.
  EXPECT_GT(compare_reprojection(forward, depth, c41, c41).max_error, 10 * kReprojectionTolerance);
  // The job's ends: the last frame's forward and the first frame's backward flow are zero and invalid.
  for (const char* name : {"frame_00042.flow.exr", "frame_00040.backward_flow.exr"}) {
    const Channels end = read_exr(dir / name, kFlowChannels);
    for (std::size_t i = 0; i < end.values.size(); ++i) ASSERT_EQ(end.values[i], 0) << name;
  }
  fs::remove_all(dir);
}

struct RoundTrip {
  double worst = 0;
  int checked = 0;
};

// Frame a's forward flow, then frame b's backward flow sampled bilinearly where it lands, at every
// interior pixel whose point is visible in both (all four samples valid and not occluded).
RoundTrip round_trip(const fs::path& dir, const std::string& a, const std::string& b, double curvature = 0.01) {
  const Channels depth = read_exr(dir / (a + ".depth.exr"), {"Z"});
  const Channels depth1 = read_exr(dir / (b + ".depth.exr"), {"Z"});
  const Channels forward = read_exr(dir / (a + ".flow.exr"), kFlowChannels);
  const Channels backward = read_exr(dir / (b + ".backward_flow.exr"), kFlowChannels);
  RoundTrip out;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      if (!interior(depth, x, y, curvature) || forward.at(x, y, 3) != 1 || forward.at(x, y, 2) != 0) continue;
      // Pixel centres sit at +0.5: the landing point in the next frame's sample grid.
      const double qx = x + forward.at(x, y, 0), qy = y + forward.at(x, y, 1);
      const int x0 = int(std::floor(qx)), y0 = int(std::floor(qy));
      if (!interior(depth1, x0, y0, curvature) || !interior(depth1, x0 + 1, y0 + 1, curvature)) continue;
      const double fx = qx - x0, fy = qy - y0;
      double back[2] = {0, 0};
      bool usable = true;
      for (int j = 0; j < 4; ++j) {
        const int sx = x0 + (j & 1), sy = y0 + (j >> 1);
        const double w = ((j & 1) ? fx : 1 - fx) * ((j >> 1) ? fy : 1 - fy);
        usable = usable && backward.at(sx, sy, 3) == 1 && backward.at(sx, sy, 2) == 0;
        for (int c = 0; c < 2; ++c) back[c] += w * backward.at(sx, sy, std::size_t(c));
      }
      if (!usable) continue;
      out.worst = std::max(out.worst, std::hypot(forward.at(x, y, 0) + back[0], forward.at(x, y, 1) + back[1]));
      ++out.checked;
    }
  return out;
}

// Bilinear interpolation of a smooth field between pixel centres, at one frame of motion: 0.02 px.
constexpr double kRoundTripTolerance = 0.02;

TEST(FlowPass, ForwardThenBackwardReturnsToTheStart) {
  const fs::path dir = fresh_dir("ft_flow", "roundtrip");
  const auto run = run_flythrough("render -o " + dir.string() +
                                  " --size 64x36 --fps 30 --samples 1 --quiet --frames 240-241 --animation none"
                                  " --format exr --passes color,depth,flow,backward_flow");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const RoundTrip r = round_trip(dir, "frame_00240", "frame_00241");
  EXPECT_GT(r.checked, 64 * 36 / 6);
  EXPECT_LT(r.worst, kRoundTripTolerance) << "over " << r.checked << " pixels";
  RecordProperty("round_trip_worst_px", std::to_string(r.worst));
  fs::remove_all(dir);
}

// Skins, morphs, node animation and instances (the project's deform and animated scenes; the Khronos samples when
// ../shared/gltf-samples is there, skipped without it) on their orbits: forward then backward returns.
class FlowRoundTrip : public ::testing::TestWithParam<std::string> {};

// Small objects need more pixels for an interior to compare.
std::string size_for(const std::string& scene) {
  return scene.find("SimpleInstancing") != std::string::npos ? "320x240" : "160x120";
}

TEST_P(FlowRoundTrip, OnAnimatedScenes) {
  const fs::path scene = fs::path(FLYTHROUGH_SOURCE_DIR) / GetParam();
  if (!fs::exists(scene)) GTEST_SKIP() << scene << " is not here";
  const fs::path dir = fresh_dir("ft_flow", "scene_roundtrip");
  const auto run =
      run_flythrough("render \"" + scene.string() + "\" -o " + dir.string() + " --size " + size_for(GetParam()) +
                     " --samples 1 --quiet --no-check --frames 20-21 --format exr"
                     " --passes color,depth,flow,backward_flow");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const RoundTrip r = round_trip(dir, "frame_00020", "frame_00021");
  EXPECT_GT(r.checked, 20) << "the scene covers some of the frame";
  // A morph bends the surface within the frame step, and the field with it, between pixel centres:
  // 0.05 px here (AnimatedMorphCube measures 0.028; the rigid and skinned scenes below 0.004).
  EXPECT_LT(r.worst, 0.05) << "over " << r.checked << " pixels";
  RecordProperty("round_trip_worst_px", std::to_string(r.worst));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenes, FlowRoundTrip,
                         ::testing::Values("scenes/test/animated.gltf", "scenes/test/deform/deform.gltf",
                                           "scenes/test/double_sided.gltf",
                                           "../shared/gltf-samples/CesiumMan/glTF/CesiumMan.gltf",
                                           "../shared/gltf-samples/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf",
                                           "../shared/gltf-samples/RiggedSimple/glTF/RiggedSimple.gltf",
                                           "../shared/gltf-samples/SimpleInstancing/glTF/SimpleInstancing.gltf"));

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t v = std::uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

// A backdrop quad at z = -2 (node 0, still) and a unit quad at z = 0 (node 1) whose translation runs
// linearly from x = -2 at t = 0 to x = +2 at t = 4: 1 unit/s. Looked at from (0, 0, 6).
fs::path write_moving_scene(const fs::path& dir) {
  std::vector<float> f = {-20,   -20,   -2, 20,   -20,   -2, 20,   20,   -2, -20,   20,   -2,  // backdrop
                          -0.5f, -0.5f, 0,  0.5f, -0.5f, 0,  0.5f, 0.5f, 0,  -0.5f, 0.5f, 0};  // moving quad
  for (int i = 0; i < 4; ++i) f.insert(f.end(), {0, 0, 1});                                    // normals
  const std::vector<std::uint16_t> indices{0, 1, 2, 0, 2, 3};
  const std::vector<float> anim{0, 4, -2, 0, 0, 2, 0, 0};  // times, then translations
  std::vector<std::uint8_t> bytes(f.size() * 4 + 12 + anim.size() * 4);
  std::memcpy(bytes.data(), f.data(), f.size() * 4);
  std::memcpy(bytes.data() + 144, indices.data(), 12);
  std::memcpy(bytes.data() + 156, anim.data(), anim.size() * 4);
  Json doc = Json::parse(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"name": "backdrop", "mesh": 0}, {"name": "mover", "mesh": 1, "translation": [-2, 0, 0]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 2}, "indices": 3}]},
               {"primitives": [{"attributes": {"POSITION": 1, "NORMAL": 2}, "indices": 3}]}],
    "accessors": [
      {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3",
       "min": [-20, -20, -2], "max": [20, 20, -2]},
      {"bufferView": 0, "byteOffset": 48, "componentType": 5126, "count": 4, "type": "VEC3",
       "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
      {"bufferView": 0, "byteOffset": 96, "componentType": 5126, "count": 4, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
      {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [4]},
      {"bufferView": 2, "byteOffset": 8, "componentType": 5126, "count": 2, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 144},
                    {"buffer": 0, "byteOffset": 144, "byteLength": 12},
                    {"buffer": 0, "byteOffset": 156, "byteLength": 32}],
    "animations": [{"name": "slide", "samplers": [{"input": 4, "output": 5, "interpolation": "LINEAR"}],
                    "channels": [{"sampler": 0, "target": {"node": 1, "path": "translation"}}]}]
  })");
  doc["buffers"] =
      Json::array({{{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}});
  fs::create_directories(dir);
  std::ofstream(dir / "moving.gltf") << doc.dump();
  // A camera 1e-4 units from still over the 4 s: its own motion is far below the tolerance.
  std::ofstream(dir / "still.json") << R"({"version": 1, "duration": 4, "fps": 5, "fov": 50,
    "curve": {"type": "catmull-rom", "closed": false, "points": [[0, 0, 6], [0.0001, 0, 6]]},
    "timing": {"mode": "arc-length", "ease": "linear"},
    "orientation": {"mode": "center-of-interest", "center": [0, 0, 0]}})";
  return dir;
}

std::string moving_render(const fs::path& scene_dir, const fs::path& out, const std::string& extra) {
  return "render " + (scene_dir / "moving.gltf").string() + " " + (scene_dir / "still.json").string() + " -o " +
         out.string() + " --size 96x64 --samples 1 --quiet --no-check " + extra;
}

TEST(FlowPass, ANodeMovingAtKnownSpeedMovesByThatSpeedInPixels) {
  const fs::path dir = fresh_dir("ft_flow", "moving");
  write_moving_scene(dir);
  const auto run =
      run_flythrough(moving_render(dir, dir / "out", "--frames 9-10 --format exr --passes color,depth,id,flow"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json cameras = Json::parse(slurp(dir / "out/cameras.json"));
  const Camera c9 = camera_of(cameras, 0), c10 = camera_of(cameras, 1);
  const Channels depth = read_exr(dir / "out/frame_00009.depth.exr", {"Z"});
  const Channels flow = read_exr(dir / "out/frame_00009.flow.exr", kFlowChannels);
  // The id pass names the node under each pixel: the mover (id 2) goes 1 unit/s * 0.2 s along +x.
  int w = 0, h = 0, channels = 0;
  const std::vector<std::uint16_t> ids = read_png_raw(dir / "out/frame_00009.id.png", w, h, channels);
  ASSERT_EQ(ids.size(), std::size_t(96 * 64));
  const auto motion = [&](int x, int y) { return ids[std::size_t(y) * 96 + x] == 2 ? Vec3{0.2, 0, 0} : Vec3{0, 0, 0}; };
  const Agreement a = compare_reprojection(flow, depth, c9, c10, motion);
  EXPECT_GT(a.pixels, 96 * 64 / 2);
  EXPECT_LT(a.max_error, kReprojectionTolerance) << "over " << a.pixels << " pixels";
  RecordProperty("moving_max_error_px", std::to_string(a.max_error));
  // In pixels at the mover's centre: 0.2 units at depth 6 is 0.2 * fl / 6 (the camera is still).
  const int cx = int(std::lround(project(c9, {0, 0, 0})[0])), cy = 32;
  ASSERT_EQ(ids[std::size_t(cy) * 96 + cx], 2);
  EXPECT_NEAR(flow.at(cx, cy, 0), 0.2 * c9.fl / 6, 2e-3);
  EXPECT_NEAR(flow.at(cx, cy, 1), 0, 2e-3);
  EXPECT_NEAR(flow.at(2, 2, 0), 0, 2e-3) << "the backdrop stays";
  // Sensitivity: without the node's motion the reprojection fails on the mover.
  EXPECT_GT(compare_reprojection(flow, depth, c9, c10).max_error, 1.0);
  fs::remove_all(dir);
}

// KITTI's PNG, as its devkit decodes it: X = (R - 2^15) / 64, Y = (G - 2^15) / 64, B = valid; the
// occluded mask beside it. The same frames as EXR agree to the PNG's 1/128 px rounding.
TEST(FlowPass, KittiPngDecodesToTheExrValues) {
  const fs::path dir = fresh_dir("ft_flow", "kitti");
  write_moving_scene(dir);
  const std::string passes = " --passes color,flow,backward_flow";
  ASSERT_EQ(run_flythrough(moving_render(dir, dir / "png", "--frames 9-11" + passes)).exit_code, 0);
  ASSERT_EQ(run_flythrough(moving_render(dir, dir / "exr", "--frames 9-11 --format exr" + passes)).exit_code, 0);
  const Json frame = Json::parse(slurp(dir / "png/cameras.json")).at("frames").at(0);
  EXPECT_EQ(frame.at("flow_file_path"), "frame_00009.flow.png");
  EXPECT_EQ(frame.at("flow_occluded_file_path"), "frame_00009.flow_occluded.png");
  EXPECT_EQ(frame.at("backward_flow_occluded_file_path"), "frame_00009.backward_flow_occluded.png");
  for (const std::string name : {"flow", "backward_flow"}) {
    const Channels exr = read_exr(dir / ("exr/frame_00010." + name + ".exr"), kFlowChannels);
    int w = 0, h = 0, channels = 0;
    const auto rgb = read_png_raw(dir / ("png/frame_00010." + name + ".png"), w, h, channels);
    const auto mask = read_png_raw(dir / ("png/frame_00010." + name + "_occluded.png"), w, h, channels);
    ASSERT_EQ(rgb.size(), std::size_t(96 * 64 * 3));
    ASSERT_EQ(mask.size(), std::size_t(96 * 64));
    int valid = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 96; ++x) {
        const std::size_t i = std::size_t(y) * 96 + x;
        ASSERT_EQ(rgb[i * 3 + 2], exr.at(x, y, 3)) << name << " " << x << "," << y;
        ASSERT_EQ(mask[i], exr.at(x, y, 2) * 255) << name << " " << x << "," << y;
        if (rgb[i * 3 + 2] == 0) continue;
        ++valid;
        EXPECT_NEAR((rgb[i * 3] - 32768.0) / 64, exr.at(x, y, 0), 1.0 / 128 + 1e-6);
        EXPECT_NEAR((rgb[i * 3 + 1] - 32768.0) / 64, exr.at(x, y, 1), 1.0 / 128 + 1e-6);
      }
    EXPECT_GT(valid, 96 * 64 / 2) << name;
  }
  EXPECT_EQ(kitti_flow_value(0), 32768);
  EXPECT_EQ(kitti_flow_value(-1.5f), 32768 - 96);
  EXPECT_EQ(kitti_flow_value(1e6f), 65535);
  EXPECT_EQ(kitti_flow_value(std::nanf("")), 32768);
  fs::remove_all(dir);
}

// The next frame is the next of the job's frames, whoever renders it: two chunks write the bytes one
// run does; verify knows the files, and a missing occlusion mask is a bad frame.
TEST(FlowPass, ChunksWriteTheFilesOneRunDoesAndVerifyKnowsThem) {
  const fs::path dir = fresh_dir("ft_flow", "chunks");
  write_moving_scene(dir);
  const std::string job = "--frames 8-14:2 --passes color,flow,backward_flow";
  for (const auto& [out, extra] :
       {std::pair<std::string, std::string>{"one", ""}, {"two", " --chunk 0/2"}, {"two", " --chunk 1/2"}}) {
    const auto run = run_flythrough(moving_render(dir, dir / out, job + extra));
    ASSERT_EQ(run.exit_code, 0) << extra << ": " << run.err;
  }
  for (int k = 8; k <= 14; k += 2)
    for (const std::string suffix : {".flow.png", ".flow_occluded.png", ".backward_flow.png"}) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%05d%s", k, suffix.c_str());
      const std::string one = slurp(dir / "one" / name);
      ASSERT_FALSE(one.empty()) << name;
      EXPECT_TRUE(one == slurp(dir / "two" / name)) << name;
    }
  int w = 0, h = 0, channels = 0;
  const auto last = read_png_raw(dir / "one/frame_00014.flow.png", w, h, channels);  // the job's last frame
  const auto inner = read_png_raw(dir / "one/frame_00012.flow.png", w, h, channels);
  bool any_valid = false, last_valid = false;
  for (std::size_t i = 2; i < inner.size(); i += 3) any_valid |= inner[i] != 0, last_valid |= last[i] != 0;
  EXPECT_TRUE(any_valid);
  EXPECT_FALSE(last_valid) << "the job's last frame has no next frame: invalid";
  EXPECT_EQ(run_flythrough("verify " + (dir / "one").string()).exit_code, 0);
  fs::remove(dir / "one/frame_00010.flow_occluded.png");
  const auto verify = run_flythrough("verify " + (dir / "one").string());
  EXPECT_NE(verify.exit_code, 0);
  EXPECT_NE(verify.err.find("frame_00010.flow_occluded.png"), std::string::npos) << verify.err;
  // --skip-existing redraws the frame whose mask is missing; a flow file past the grid (21 frames) is
  // stale: warned about, and removed by --clean.
  std::ofstream(dir / "one/frame_00030.backward_flow_occluded.png") << "left over";
  std::string loud = moving_render(dir, dir / "one", job + " --skip-existing");
  loud.replace(loud.find(" --quiet"), 8, "");
  const auto resumed = run_flythrough(loud);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("1 of 21 frames to render"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("frames 30 are left"), std::string::npos) << "the stale frame is named: " << resumed.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "one/frame_00010.flow_occluded.png"));
  EXPECT_EQ(run_flythrough(moving_render(dir, dir / "one", job + " --skip-existing --clean")).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "one/frame_00030.backward_flow_occluded.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

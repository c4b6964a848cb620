// The passes derived from the geometry pass with the frame's camera (docs/dataset.md): `distance`
// (along each pixel centre's ray, Kubric's and Replicator's distance_to_camera) beside `depth`
// (eye-space z, distance_to_image_plane), and `normal_camera` (the normal in the OpenGL camera's
// axes) beside the world-space `normal`. Checked against cameras.json's own intrinsics and pose.
#include "run_command.h"

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kW = 48, kH = 27;

std::vector<float> read_channels(const fs::path& file, const std::vector<std::string>& names) {
  Imf::InputFile in(file.string().c_str());
  std::vector<float> values(std::size_t(kW) * kH * names.size());
  Imf::FrameBuffer buffer;
  const std::size_t n = names.size();
  for (std::size_t c = 0; c < n; ++c)
    buffer.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data() + c), sizeof(float) * n,
                                       sizeof(float) * n * kW));
  in.setFrameBuffer(buffer);
  in.readPixels(0, kH - 1);
  return values;
}

// distance / depth is the length of the pixel centre's ray (x - cx, y - cy in units of fl, 1), from
// cameras.json's fl_x, fl_y, cx, cy; normal_camera is the world normal's components along the
// transform_matrix columns (right, up, back). 1e-5: float32 storage of values of order 1 to 100.
TEST(DatasetDerivedPasses, DistanceAndCameraNormalsFollowFromDepthNormalAndTheCamera) {
  const fs::path dir = test::fresh_dir("ft_dataset", "derived");
  const auto run = run_flythrough("render -o " + dir.string() +
                                  " --size 48x27 --fps 1 --samples 2 --quiet --frames 5 --format exr"
                                  " --passes color,depth,distance,normal,normal_camera");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json cameras = Json::parse(slurp(dir / "cameras.json"));
  const Json& frame = cameras.at("frames").at(0);
  EXPECT_EQ(frame.at("distance_file_path"), "frame_00005.distance.exr");
  EXPECT_EQ(frame.at("normal_camera_file_path"), "frame_00005.normal_camera.exr");
  const std::vector<float> depth = read_channels(dir / "frame_00005.depth.exr", {"Z"});
  const std::vector<float> distance = read_channels(dir / "frame_00005.distance.exr", {"Z"});
  const std::vector<float> normal = read_channels(dir / "frame_00005.normal.exr", {"R", "G", "B"});
  const std::vector<float> camera_normal = read_channels(dir / "frame_00005.normal_camera.exr", {"R", "G", "B"});
  const double fl_x = cameras.at("fl_x"), fl_y = cameras.at("fl_y"), cx = cameras.at("cx"), cy = cameras.at("cy");
  const Json& m = frame.at("transform_matrix");
  int covered = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t i = std::size_t(y) * kW + std::size_t(x);
      const double rx = (x + 0.5 - cx) / fl_x, ry = (y + 0.5 - cy) / fl_y;
      const double expected = depth[i] * std::sqrt(rx * rx + ry * ry + 1);
      EXPECT_NEAR(distance[i], expected, 1e-5 * (1 + expected)) << "pixel " << x << "," << y;
      if (depth[i] <= 0) continue;
      ++covered;
      EXPECT_GE(distance[i], depth[i]) << "pixel " << x << "," << y;  // every ray is at least as long as its z
      for (int axis = 0; axis < 3; ++axis) {
        double along = 0;
        for (int j = 0; j < 3; ++j) along += m[j][axis].get<double>() * normal[i * 3 + std::size_t(j)];
        EXPECT_NEAR(camera_normal[i * 3 + std::size_t(axis)], along, 1e-5)
            << "pixel " << x << "," << y << " axis " << axis;
      }
    }
  }
  EXPECT_GT(covered, kW * kH / 2);  // the default scene fills most of the frame
  fs::remove_all(dir);
}

// The PNG forms: distance in depth's fixed point (the same depth_unit_scale_factor, an upper bound on
// any ray's length to the scene), camera normals as the normal PNG's 8-bit encoding.
TEST(DatasetDerivedPasses, PngFormsAreNamedScaledAndVerified) {
  const fs::path dir = test::fresh_dir("ft_dataset", "derived_png");
  const auto run = run_flythrough("render -o " + dir.string() +
                                  " --size 48x27 --fps 1 --samples 2 --quiet --frames 2"
                                  " --passes color,distance,normal_camera");  // distance alone sets the scale too
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json frame = Json::parse(slurp(dir / "cameras.json")).at("frames").at(0);  // frame 2
  EXPECT_EQ(frame.at("distance_file_path"), "frame_00002.distance.png");
  EXPECT_EQ(frame.at("normal_camera_file_path"), "frame_00002.normal_camera.png");
  EXPECT_TRUE(fs::is_regular_file(dir / "frame_00002.distance.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "frame_00002.normal_camera.png"));
  const Json cameras = Json::parse(slurp(dir / "cameras.json"));
  EXPECT_GT(cameras.at("depth_unit_scale_factor").get<double>(), 0) << "the distance PNG's fixed point";
  const auto verify = run_flythrough("verify " + dir.string());
  EXPECT_EQ(verify.exit_code, 0) << verify.err << verify.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

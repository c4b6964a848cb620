#include "app/cameras_json.h"
#include "app/frame_spec.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

namespace flythrough {
namespace {

std::vector<int> frames(std::string_view spec, int count) {
  auto result = parse_frame_spec(spec, count);
  if (!result) ADD_FAILURE() << spec << ": " << result.error().what;
  return result ? result->to_vector() : std::vector<int>{};
}

bool rejected(std::string_view spec) { return !parse_frame_spec(spec, 100).has_value(); }

TEST(FrameSpec, FormsOrderAndDuplicates) {
  EXPECT_EQ(frames("7", 100), (std::vector<int>{7}));
  EXPECT_EQ(frames("3-6", 100), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(frames("0-10:5", 100), (std::vector<int>{0, 5, 10}));
  EXPECT_EQ(frames("9,1-3,2,0-10:5", 100), (std::vector<int>{0, 1, 2, 3, 5, 9, 10}));
}

TEST(FrameSpec, PastTheEndIsClampedAway) {
  EXPECT_EQ(frames("95-200", 100), (std::vector<int>{95, 96, 97, 98, 99}));
  EXPECT_TRUE(frames("100-199", 100).empty());  // a farm's overshooting last chunk
  EXPECT_TRUE(frames("0-999999999999", 3).size() == 3);
}

TEST(FrameSpec, MalformedIsAnError) {
  for (const char* bad : {"", "a", "-3", "3-", "5-2", "1-4:0", "1-4:x", "1,,2", "1.5", "2-3-4", " 1", "1:2"})
    EXPECT_TRUE(rejected(bad)) << "\"" << bad << "\"";
}

// One second down -Z from the origin to (0, 0, -10), fov 90 degrees, 4 fps.
PathSpec straight_down_minus_z() {
  PathSpec spec;
  spec.duration = 1;
  spec.fps = 4;
  spec.fov = 90;
  spec.curve.points = {KnotSpec{{0, 0, 0}, {}, {}}, KnotSpec{{0, 0, -10}, {}, {}}};
  return spec;
}

TEST(CamerasJson, NerfLayoutWithClosedFormIntrinsicsAndPoses) {
  const PathSpec spec = straight_down_minus_z();
  const CameraPath path = CameraPath::build(spec).value();
  const auto json = nlohmann::json::parse(cameras_json(path, 4, 200, 100, std::vector<int>{0, 1, 2, 3, 4}, 5));
  // fov_y = 90 deg: fl_y = h/2 / tan(45 deg) = 50; fl_x = fl_y; angle_x = 2 atan(100 / 50).
  EXPECT_NEAR(json["fl_y"].get<double>(), 50, 1e-12);
  EXPECT_NEAR(json["fl_x"].get<double>(), 50, 1e-12);
  EXPECT_NEAR(json["camera_angle_x"].get<double>(), 2 * std::atan(2.0), 1e-12);
  EXPECT_EQ(json["cx"].get<double>(), 100);
  EXPECT_EQ(json["cy"].get<double>(), 50);
  ASSERT_EQ(json["frames"].size(), 5u);
  EXPECT_EQ(json["frames"][2]["file_path"], "frame_00002.png");
  // Looking down -Z (forward) with +Y up: the OpenGL camera-to-world matrix is the identity
  // rotation, translated to the camera position (0, 0, -5 at the middle frame).
  const auto& m = json["frames"][2]["transform_matrix"];
  const double expected[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, -5}, {0, 0, 0, 1}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(m[r][c].get<double>(), expected[r][c], 1e-12) << r << "," << c;
}

TEST(CamerasJson, AnimatedFovGoesIntoEachFrame) {
  PathSpec spec;
  spec.duration = 1;
  spec.fov_keys = {{0, 40}, {1, 80}};
  spec.curve.points = {KnotSpec{{0, 0, 0}, {}, {}}, KnotSpec{{5, 0, 0}, {}, {}}};
  const CameraPath path = CameraPath::build(spec).value();
  const auto json = nlohmann::json::parse(cameras_json(path, 2, 64, 64, std::vector<int>{0, 1, 2}, 3));
  EXPECT_FALSE(json.contains("fl_x"));
  ASSERT_EQ(json["frames"].size(), 3u);
  EXPECT_NEAR(json["frames"][0]["fl_y"].get<double>(), 32 / std::tan(20 * M_PI / 180), 1e-9);
  EXPECT_NEAR(json["frames"][2]["fl_y"].get<double>(), 32 / std::tan(40 * M_PI / 180), 1e-9);
}

// The exact bytes (layout and number format) cameras.json has always had; the old string-built
// writer produced this text, and users and scripts diff it.
TEST(CamerasJson, ExactBytes) {
  const PathSpec spec = straight_down_minus_z();
  const std::string frame = R"(
    {
      "file_path": "frame_0000F.png",
      "time": T,
      "transform_matrix": [
        [1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 1, Z],
        [0, 0, 0, 1]
      ],
      "opencv": {
        "K": [
          [50.00000000000001, 0, 100],
          [0, 50.00000000000001, 50],
          [0, 0, 1]
        ],
        "R": [
          [1, 0, 0],
          [0, -1, 0],
          [0, 0, -1]
        ],
        "t": [0, 0, Z]
      }
    })";
  auto frame_text = [&](char f, const char* t, const char* z) {
    std::string text = frame;
    text.replace(text.find('F'), 1, 1, f);
    text.replace(text.find('T'), 1, t);
    text.replace(text.find('Z'), 1, z);
    text.replace(text.find('Z'), 1, z);  // t = -R p = (0, 0, z) for R = diag(1, -1, -1), p = (0, 0, z)
    return text;
  };
  const std::string expected =
      "{\n"
      "  \"camera_angle_x\": 2.214297435588181,\n"
      "  \"fl_x\": 50.00000000000001,\n"
      "  \"fl_y\": 50.00000000000001,\n"
      "  \"cx\": 100,\n"
      "  \"cy\": 50,\n"
      "  \"w\": 200,\n"
      "  \"h\": 100,\n"
      "  \"frames\": [" +
      frame_text('0', "0", "0") + "," + frame_text('1', "1", "-10") + "\n  ]\n}\n";
  EXPECT_EQ(cameras_json(CameraPath::build(spec).value(), 1, 200, 100, std::vector<int>{0, 1}, 2), expected);
}

// Every frame's OpenCV camera projects a world point to the pixel the OpenGL camera (transform_matrix
// and the vertical fov) puts it on: x ~ K (R X + t), against the OpenGL perspective divide mapped to
// pixels with y down. 1e-9 px: both are a few double operations on values of order 100.
TEST(CamerasJson, OpenCvCamerasProjectAsTheOpenGlOnes) {
  PathSpec spec;
  spec.duration = 2;
  spec.fov = 50;
  spec.curve.points = {KnotSpec{{0, 0, 0}, {}, {}}, KnotSpec{{5, 2, -3}, {}, {}}, KnotSpec{{9, -1, -8}, {}, {}}};
  const CameraPath path = CameraPath::build(spec).value();
  const int w = 320, h = 200;
  const auto json = nlohmann::json::parse(cameras_json(path, 2, w, h, std::vector<int>{0, 1, 2, 3, 4}, 5));
  // Points in front of each camera, off its axis: position + a right + b up - c back.
  const double offsets[3][3] = {{2, 1, 10}, {-3, 0.5, 4}, {0.2, -2, 25}};
  const double f = 1 / std::tan(0.5 * 50 * M_PI / 180);
  for (const auto& frame : json["frames"]) {
    const auto& m = frame["transform_matrix"];
    const auto& K = frame["opencv"]["K"];
    const auto& R = frame["opencv"]["R"];
    const auto& t = frame["opencv"]["t"];
    for (const auto& o : offsets) {
      double X[3];
      for (int j = 0; j < 3; ++j)
        X[j] = m[j][3].get<double>() + o[0] * m[j][0].get<double>() + o[1] * m[j][1].get<double>() -
               o[2] * m[j][2].get<double>();
      double eye[3], cam[3];  // OpenGL eye coordinates: the columns of the camera-to-world rotation
      for (int i = 0; i < 3; ++i) {
        eye[i] = 0;
        cam[i] = t[i].get<double>();
        for (int j = 0; j < 3; ++j) {
          eye[i] += m[j][i].get<double>() * (X[j] - m[j][3].get<double>());
          cam[i] += R[i][j].get<double>() * X[j];
        }
      }
      const double gl_x = (f * h / w * eye[0] / -eye[2] + 1) / 2 * w, gl_y = (1 - f * eye[1] / -eye[2]) / 2 * h;
      const double cv_x = (K[0][0].get<double>() * cam[0] + K[0][2].get<double>() * cam[2]) / cam[2];
      const double cv_y = (K[1][1].get<double>() * cam[1] + K[1][2].get<double>() * cam[2]) / cam[2];
      EXPECT_NEAR(cv_x, gl_x, 1e-9) << "frame " << frame["file_path"] << " point " << X[0] << "," << X[1] << ","
                                    << X[2];
      EXPECT_NEAR(cv_y, gl_y, 1e-9) << "frame " << frame["file_path"] << " point " << X[0] << "," << X[1] << ","
                                    << X[2];
    }
  }
}

// cameras.json lists the job's frames only, each at its own time, named with the grid's digits.
TEST(CamerasJson, ListsOnlyTheGivenFrames) {
  const CameraPath path = CameraPath::build(straight_down_minus_z()).value();
  const auto json = nlohmann::json::parse(cameras_json(path, 4, 200, 100, std::vector<int>{1, 3}, 5));
  ASSERT_EQ(json["frames"].size(), 2u);
  EXPECT_EQ(json["frames"][0]["file_path"], "frame_00001.png");
  EXPECT_EQ(json["frames"][1]["file_path"], "frame_00003.png");
  EXPECT_EQ(json["frames"][1]["time"].get<double>(), 0.75);  // frame 3 at 4 fps, exactly representable
}

TEST(FrameFileName, AtLeastFiveDigits) {
  EXPECT_EQ(frame_file_name(3, 10), "frame_00003.png");
  EXPECT_EQ(frame_file_name(123456, 200000), "frame_123456.png");
  EXPECT_EQ(frame_file_name(42, 200000), "frame_000042.png");
}

}  // namespace
}  // namespace flythrough

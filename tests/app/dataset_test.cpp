// `render` as a dataset maker (docs/dataset.md): --format jpeg|exr, --passes, --split, and the file
// shapes --skip-existing, verify and --clean know. The embedded default scene at 48x27, 1 fps.
#include "run_command.h"

#include "app/dataset_split.h"
#include "image/exr_io.h"
#include "image/jpeg_io.h"
#include "image/png_gray.h"
#include "image/png_io.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kSmall = " --size 48x27 --fps 1 --samples 2 --quiet";

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("ft_dataset", name); }

TEST(DatasetRender, CamerasJsonNamesEveryPassFileAndTheyAgree) {
  const fs::path dir = fresh_dir("passes");
  const auto run =
      run_flythrough("render -o " + dir.string() + kSmall + " --frames 3-4 --passes color,depth,normal,mask,id");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json cameras = Json::parse(slurp(dir / "cameras.json"));
  const double scale = cameras.at("depth_unit_scale_factor").get<double>();
  EXPECT_GT(scale, 0.0);
  const Json& ids = cameras.at("object_ids");
  EXPECT_FALSE(ids.empty());
  ASSERT_EQ(cameras.at("frames").size(), 2u);
  for (const Json& frame : cameras.at("frames")) {
    for (const char* key : {"file_path", "depth_file_path", "normal_file_path", "mask_path", "id_file_path"})
      ASSERT_TRUE(fs::is_regular_file(dir / frame.at(key).get<std::string>())) << key;
    EXPECT_NE(frame.at("depth_file_path").get<std::string>().find(".depth.png"), std::string::npos);
    auto depth = read_png_gray16((dir / frame.at("depth_file_path").get<std::string>()).string());
    auto id = read_png_gray16((dir / frame.at("id_file_path").get<std::string>()).string());
    auto mask = read_png_gray16((dir / frame.at("mask_path").get<std::string>()).string());
    auto normal = read_png((dir / frame.at("normal_file_path").get<std::string>()).string());
    ASSERT_TRUE(depth && id && mask && normal);
    ASSERT_EQ(id->pixels.size(), std::size_t(48 * 27));
    EXPECT_EQ(normal->width, 48);
    std::set<int> seen;
    for (std::size_t i = 0; i < id->pixels.size(); ++i) {
      const int k = id->pixels[i];
      // Mask is coverage: exactly where the single-sample pass hit an object; depth 0 elsewhere.
      EXPECT_EQ(mask->pixels[i] == 65535, k > 0) << i;
      if (k == 0) {
        EXPECT_EQ(depth->pixels[i], 0) << i;
      }
      if (k > 0) seen.insert(k);
    }
    for (const int k : seen) EXPECT_TRUE(ids.contains(std::to_string(k))) << "id " << k << " not in object_ids";
    EXPECT_GT(seen.size(), 1u);  // the default scene's ground and at least one more object
  }
  fs::remove_all(dir);
}

// The same frame's depth as a 16-bit PNG times depth_unit_scale_factor and as a float EXR (read
// through OpenEXR): equal to half a fixed-point step, the PNG's rounding.
TEST(DatasetRender, DepthPngTimesItsScaleIsTheExrDepth) {
  const fs::path png = fresh_dir("depth_png"), exr = fresh_dir("depth_exr");
  ASSERT_EQ(run_flythrough("render -o " + png.string() + kSmall + " --frames 5 --passes color,depth").exit_code, 0);
  ASSERT_EQ(
      run_flythrough("render -o " + exr.string() + kSmall + " --frames 5 --format exr --passes color,depth").exit_code,
      0);
  const double scale = Json::parse(slurp(png / "cameras.json")).at("depth_unit_scale_factor").get<double>();
  auto fixed = read_png_gray16((png / "frame_00005.depth.png").string());
  ASSERT_TRUE(fixed);
  Imf::InputFile file((exr / "frame_00005.depth.exr").string().c_str());
  ASSERT_EQ(file.header().channels().findChannel("Z")->type, Imf::FLOAT);
  std::vector<float> z(48 * 27);
  Imf::FrameBuffer buffer;
  buffer.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float), sizeof(float) * 48));
  file.setFrameBuffer(buffer);
  file.readPixels(0, 26);
  int covered = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    EXPECT_NEAR(fixed->pixels[i] * scale, z[i], 0.5 * scale + 1e-6 * z[i]) << i;
    covered += z[i] > 0;
  }
  EXPECT_GT(covered, 48 * 27 / 2);  // the ground and the objects fill most of the frame
  fs::remove_all(png);
  fs::remove_all(exr);
}

TEST(DatasetRender, ExrFramesAreLinearAndVerifyAndSkipExistingKnowThem) {
  const fs::path dir = fresh_dir("exr");
  const std::string args =
      "render -o " + dir.string() + kSmall + " --frames 0-2 --format exr --passes color,depth,normal";
  ASSERT_EQ(run_flythrough(args).exit_code, 0);
  const Json cameras = Json::parse(slurp(dir / "cameras.json"));
  EXPECT_EQ(cameras.at("frames")[0].at("file_path"), "frame_00000.exr");
  EXPECT_EQ(cameras.at("frames")[0].at("depth_file_path"), "frame_00000.depth.exr");
  EXPECT_EQ(cameras.at("frames")[0].at("normal_file_path"), "frame_00000.normal.exr");
  EXPECT_FALSE(cameras.contains("depth_unit_scale_factor"));  // EXR depth is in scene units
  auto size = read_exr_size((dir / "frame_00001.exr").string());
  ASSERT_TRUE(size) << size.error().message();
  EXPECT_EQ(*size, (std::pair<int, int>{48, 27}));
  EXPECT_EQ(run_flythrough("verify " + dir.string()).exit_code, 0);
  fs::remove(dir / "frame_00001.depth.exr");
  const auto broken = run_flythrough("verify " + dir.string());
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find("frame_00001.depth.exr: missing"), std::string::npos) << broken.err;
  EXPECT_EQ(broken.out, "--frames 1\n");
  const auto resumed = run_flythrough(args + " --skip-existing");
  ASSERT_EQ(resumed.exit_code, 0);
  EXPECT_EQ(run_flythrough("verify " + dir.string()).exit_code, 0);
  fs::remove_all(dir);
}

TEST(DatasetRender, JpegFramesAtTheQualityAsked) {
  const fs::path dir = fresh_dir("jpeg");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() + kSmall + " --frames 0 --format jpeg --quality 95").exit_code,
            0);
  ASSERT_EQ(run_flythrough("render -o " + (dir / "low").string() + kSmall + " --frames 0 --format jpeg --quality 5")
                .exit_code,
            0);
  auto high = read_jpeg((dir / "frame_00000.jpg").string());
  ASSERT_TRUE(high) << high.error().message();
  EXPECT_EQ(high->width, 48);
  EXPECT_EQ(high->height, 27);
  EXPECT_GT(fs::file_size(dir / "frame_00000.jpg"), fs::file_size(dir / "low" / "frame_00000.jpg"));
  EXPECT_EQ(Json::parse(slurp(dir / "cameras.json")).at("frames")[0].at("file_path"), "frame_00000.jpg");
  EXPECT_EQ(run_flythrough("verify " + dir.string()).exit_code, 0);
  fs::remove_all(dir);
}

TEST(DatasetRender, SplitFilesAreTheSameFromChunksAndPartitionTheJob) {
  const fs::path whole = fresh_dir("split_whole"), parts = fresh_dir("split_parts");
  const std::string split = " --frames 0-30 --split train=0.6,val=0.2,test=0.2 --split-seed 7";
  ASSERT_EQ(run_flythrough("render -o " + whole.string() + kSmall + split).exit_code, 0);
  ASSERT_EQ(run_flythrough("render -o " + parts.string() + kSmall + split + " --chunk 1/2").exit_code, 0);
  ASSERT_EQ(run_flythrough("render -o " + parts.string() + kSmall + split + " --chunk 0/2").exit_code, 0);
  std::set<std::string> all;
  std::size_t total = 0;
  const SplitSpec spec{{0.6, 0.2, 0.2}};
  for (int s = 0; s < 3; ++s) {
    const std::string name = std::string("transforms_") + kSplitNames[s] + ".json";
    ASSERT_EQ(slurp(whole / name), slurp(parts / name)) << name;
    const Json t = Json::parse(slurp(whole / name));
    EXPECT_TRUE(t.contains("camera_angle_x"));
    for (const Json& frame : t.at("frames")) {
      const std::string path = frame.at("file_path");
      ASSERT_EQ(path.substr(0, 8), "./frame_");
      EXPECT_TRUE(fs::is_regular_file(whole / (path.substr(2) + ".png"))) << path;  // the loaders append .png
      EXPECT_EQ(split_of(std::stoi(path.substr(8)), spec, 7), SplitName(s)) << path;
      EXPECT_EQ(frame.at("transform_matrix").size(), 4u);
      all.insert(path);
      ++total;
    }
  }
  EXPECT_EQ(total, 31u);  // every job frame once
  EXPECT_EQ(all.size(), 31u);
  fs::remove_all(whole);
  fs::remove_all(parts);
}

TEST(DatasetSplit, FractionsAndDeterminism) {
  const SplitSpec spec{{0.8, 0.1, 0.1}};
  int counts[3] = {0, 0, 0};
  const int n = 100000;
  for (int k = 0; k < n; ++k) ++counts[int(split_of(k, spec, 0))];
  // Binomial standard deviation at p = 0.1, n = 1e5 is 0.00095: 0.005 is over 5 of them.
  EXPECT_NEAR(counts[0] / double(n), 0.8, 0.005);
  EXPECT_NEAR(counts[1] / double(n), 0.1, 0.005);
  EXPECT_NEAR(counts[2] / double(n), 0.1, 0.005);
  int same = 0, moved = 0;
  for (int k = 0; k < 1000; ++k) {
    same += split_of(k, spec, 3) == split_of(k, spec, 3);
    moved += split_of(k, spec, 3) != split_of(k, spec, 4);
  }
  EXPECT_EQ(same, 1000);  // a pure function of (frame, seed)
  EXPECT_GT(moved, 100);  // another seed, another assignment (~32% of frames change at 0.8/0.1/0.1)
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafull);  // the published first output of splitmix64 seeded 0
  EXPECT_TRUE(parse_split("test=0.1,train=0.9"));
  for (const char* bad : {"train=0.8", "train=0.5,train=0.5", "dev=1", "train=nan,val=1", "train=1.5,val=-0.5",
                          "train=1,", "train", "train=0.9x,val=0.1"})
    EXPECT_FALSE(parse_split(bad)) << bad;
}

TEST(DatasetRender, CleanAndTheStaleWarningKnowThePassFiles) {
  const fs::path dir = fresh_dir("stale");
  fs::create_directories(dir);
  for (const char* name : {"frame_00040.depth.png", "frame_00041.exr", "frame_00041.id.png", "frame_00040.txt"})
    std::ofstream(dir / name) << "x";
  const auto warned = run_flythrough("render -o " + dir.string() + " --size 48x27 --fps 1 --samples 2 --frames 0");
  ASSERT_EQ(warned.exit_code, 0);
  EXPECT_NE(warned.err.find("frames 40-41 are left from an earlier render"), std::string::npos) << warned.err;
  const auto cleaned =
      run_flythrough("render -o " + dir.string() + " --size 48x27 --fps 1 --samples 2 --frames 0 --clean");
  ASSERT_EQ(cleaned.exit_code, 0);
  EXPECT_NE(cleaned.err.find("removed 2 frames"), std::string::npos) << cleaned.err;
  EXPECT_FALSE(fs::exists(dir / "frame_00041.id.png"));
  EXPECT_TRUE(fs::exists(dir / "frame_00040.txt"));  // not one of our shapes
  fs::remove_all(dir);
}

TEST(DatasetRender, BadDatasetOptionsExit2WithOneLine) {
  const fs::path dir = fresh_dir("bad");
  for (const char* args : {" --format tiff", " --passes depth", " --passes color,color", " --passes color,dpeth",
                           " --format jpeg --background transparent", " --format exr --split train=1",
                           " --split train=nan,val=1", " --quality 101", " --split-seed -1", " --passes ''"}) {
    const auto r = run_flythrough("render -o " + dir.string() + kSmall + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("flythrough: ", 0), 0u) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "cameras.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flythrough::test

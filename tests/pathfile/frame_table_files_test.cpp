// Every path file in the repository (scenes/ and tests/, the good ones: those that parse) in
// frenet and rotation-minimizing: Orientation's tableless frames against the frame table's
// (tests/motion/frame_table_reference.h) bit for bit at CameraPath times. Tolerance: none (==).
#include "pathfile/path_file.h"

#include "../motion/frame_table_reference.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace flythrough {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> path_files() {
  std::vector<fs::path> files;
  for (const char* dir : {"scenes", "tests"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(FLYTHROUGH_SOURCE_DIR) / dir))
      if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Differing frame components over 601 times; 0 also when frenet has no table (straight: follow).
int differences(const PathSpec& spec) {
  const CameraPath path = CameraPath::build(spec).value();
  const FrameTableReference table(path.curve(), path.arc_length(), spec.orientation);
  if (!table.usable()) return 0;
  int differ = 0;
  for (int i = 0; i <= 600; ++i) {
    const CameraSample sample = path.at(spec.duration * i / 600);
    differ += frame_bits_differ(sample.frame, table.frame_at(sample.s, sample.param, sample.t));
  }
  return differ;
}

TEST(FrameTableFiles, EveryPathFileHasTheTablesFrames) {
  int checked = 0;
  for (const fs::path& file : path_files()) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    auto parsed = parse_path(text.str(), file.string());
    if (!parsed) continue;  // bad-input corpus, manifests and other JSON
    for (OrientationMode mode : {OrientationMode::Frenet, OrientationMode::RotationMinimizing}) {
      PathSpec spec = parsed->spec;
      spec.orientation.mode = mode;
      EXPECT_EQ(differences(spec), 0) << file << (mode == OrientationMode::Frenet ? " frenet" : " rmf");
      ++checked;
    }
  }
  EXPECT_GE(checked, 2 * 40) << "fewer good path files than the repository holds";
}

}  // namespace
}  // namespace flythrough

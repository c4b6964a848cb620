// Every seed and every saved fuzz finding, through the same entry points the fuzzers call
// (fuzz/fuzz_entry.h): no exception, no crash (this also runs in the sanitizer build), and the
// invariants the entry points check. New finding files are picked up without a rebuild.
#include "fuzz/fuzz_entry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace flythrough::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = FLYTHROUGH_SOURCE_DIR;

// Regular files in `dir` whose name ends in `suffix` (all files for ""), sorted for stable output.
std::vector<fs::path> files_in(const fs::path& dir, const std::string& suffix = "") {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 && name != "README.md") {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

enum class Expect { Accepted, Rejected, Either };

template <typename Check>
void replay(const std::vector<fs::path>& files, Expect expect, Check check) {
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<std::uint8_t> bytes = read_bytes(file);
    const Verdict v = check(bytes);
    EXPECT_TRUE(v.ok()) << v.problem;
    if (expect == Expect::Accepted) {
      EXPECT_TRUE(v.accepted) << "a seed meant to load was rejected";
    } else if (expect == Expect::Rejected) {
      EXPECT_FALSE(v.accepted) << "a bad-input file was accepted";
    }
  }
}

Verdict path_check(const std::vector<std::uint8_t>& b) { return check_path_input(b); }
Verdict scene_check(const std::vector<std::uint8_t>& b) { return check_scene_input(b); }

TEST(FuzzSeeds, GoodPathFilesParseAndSampleCleanly) {
  std::vector<fs::path> files = files_in(kSource / "tests/data/paths/good", ".json");
  for (const fs::path& f : files_in(kSource / "scenes", ".path.json")) files.push_back(f);
  ASSERT_GE(files.size(), 2u) << "path seed corpus missing";
  replay(files, Expect::Accepted, path_check);
}

TEST(FuzzSeeds, BadPathFilesAreCleanOneLineErrors) {
  const std::vector<fs::path> files = files_in(kSource / "tests/data/paths/bad", ".json");
  ASSERT_FALSE(files.empty()) << "path bad-input corpus missing";
  replay(files, Expect::Rejected, path_check);
}

TEST(FuzzSeeds, ProjectSceneSeedsLoadCleanly) {
  std::vector<fs::path> files = files_in(kSource / "fuzz/seeds/scene");
  files.push_back(kSource / "scenes/default.glb");
  ASSERT_GE(files.size(), 2u) << "scene seed corpus missing (python3 fuzz/seeds.py project fuzz/seeds/scene)";
  replay(files, Expect::Accepted, scene_check);
}

TEST(FuzzSeeds, HostileSceneSeedsAreCleanOneLineErrors) {
  const std::vector<fs::path> files = files_in(kSource / "fuzz/seeds/scene-hostile");
  ASSERT_GE(files.size(), 2u) << "python3 fuzz/seeds.py hostile fuzz/seeds/scene-hostile";
  replay(files, Expect::Rejected, scene_check);
}

TEST(FuzzRegressions, PathFindingsReplayCleanly) {
  replay(files_in(kSource / "tests/data/fuzz-regressions/path_fuzzer"), Expect::Either, path_check);
}

TEST(FuzzRegressions, SceneFindingsReplayCleanly) {
  replay(files_in(kSource / "tests/data/fuzz-regressions/scene_fuzzer"), Expect::Either, scene_check);
}

Verdict gltf_camera_check(const std::vector<std::uint8_t>& b) { return check_gltf_camera_input(b); }
Verdict nerfstudio_check(const std::vector<std::uint8_t>& b) { return check_nerfstudio_input(b); }
Verdict transforms_check(const std::vector<std::uint8_t>& b) { return check_transforms_input(b); }

// The importers' seeds (tests/data/interop): good files import, bad ones are clean errors (a bad
// file may still read as a track that makes no path, so "either" for them).
TEST(FuzzSeeds, InteropFilesImportCleanly) {
  const fs::path data = kSource / "tests/data/interop";
  replay(files_in(data / "good", ".gltf"), Expect::Either, gltf_camera_check);
  std::vector<fs::path> gltf, nerfstudio, transforms;
  for (const fs::path& f : files_in(data / "bad")) {
    const std::string name = f.filename().string();
    (name.starts_with("gltf-") ? gltf : name.starts_with("nerfstudio-") ? nerfstudio : transforms).push_back(f);
  }
  ASSERT_FALSE(gltf.empty() || nerfstudio.empty() || transforms.empty()) << "interop bad-input corpus missing";
  replay(gltf, Expect::Either, gltf_camera_check);
  replay(nerfstudio, Expect::Either, nerfstudio_check);
  replay(transforms, Expect::Either, transforms_check);
  replay(files_in(kSource / "fuzz/seeds/interop"), Expect::Accepted, [](const std::vector<std::uint8_t>& b) {
    const Verdict g = check_gltf_camera_input(b), n = check_nerfstudio_input(b), t = check_transforms_input(b);
    return Verdict{g.accepted || n.accepted || t.accepted, g.problem + n.problem + t.problem};
  });
}

TEST(FuzzRegressions, InteropFindingsReplayCleanly) {
  const fs::path regressions = kSource / "tests/data/fuzz-regressions";
  replay(files_in(regressions / "gltf_camera_fuzzer"), Expect::Either, gltf_camera_check);
  replay(files_in(regressions / "nerfstudio_fuzzer"), Expect::Either, nerfstudio_check);
  replay(files_in(regressions / "transforms_fuzzer"), Expect::Either, transforms_check);
}

Verdict sequence_check(const std::vector<std::uint8_t>& b) { return check_sequence_input(b); }
Verdict frame_header_check(const std::vector<std::uint8_t>& b) { return check_frame_header_input(b); }

// fuzz/seeds/sequence and fuzz/seeds/frame-header: good-* read, the rest are clean one-line errors or
// (a hostile size in a well-formed header) read as what they declare.
TEST(FuzzSeeds, SequenceRecordsAndFrameHeadersReadCleanly) {
  std::vector<fs::path> good, other;
  for (const fs::path& f : files_in(kSource / "fuzz/seeds/sequence"))
    (f.filename().string().starts_with("good-") ? good : other).push_back(f);
  ASSERT_FALSE(good.empty() || other.empty()) << "sequence seeds missing";
  replay(good, Expect::Accepted, sequence_check);
  replay(other, Expect::Rejected, sequence_check);
  good.clear(), other.clear();
  for (const fs::path& f : files_in(kSource / "fuzz/seeds/frame-header"))
    (f.filename().string().starts_with("good-") ? good : other).push_back(f);
  ASSERT_FALSE(good.empty() || other.empty()) << "frame header seeds missing";
  replay(good, Expect::Accepted, frame_header_check);
  replay(other, Expect::Either, frame_header_check);
}

TEST(FuzzRegressions, SequenceAndFrameHeaderFindingsReplayCleanly) {
  const fs::path regressions = kSource / "tests/data/fuzz-regressions";
  replay(files_in(regressions / "sequence_fuzzer"), Expect::Either, sequence_check);
  replay(files_in(regressions / "frame_header_fuzzer"), Expect::Either, frame_header_check);
}

}  // namespace
}  // namespace flythrough::fuzz

namespace flythrough::fuzz {
namespace {

// fuzz/seeds/environment (python3 fuzz/environment_seeds.py): good-* and clamp-* decode within the
// cap with finite texels, bad-* are refused with one line; saved findings replay too.
void replay_environment(const std::string& prefix, Expect expect) {
  for (const char* ext : {".hdr", ".exr"}) {
    std::vector<fs::path> files;
    for (const fs::path& f : files_in(kSource / "fuzz/seeds/environment", ext))
      if (f.filename().string().rfind(prefix, 0) == 0) files.push_back(f);
    ASSERT_FALSE(files.empty()) << "environment seeds missing: " << prefix << "*" << ext;
    const bool exr = std::string(ext) == ".exr";
    replay(files, expect, [exr](const std::vector<std::uint8_t>& b) { return check_environment_input(b, exr); });
  }
}

TEST(FuzzSeeds, GoodEnvironmentImagesDecodeWithinTheCap) {
  replay_environment("good-", Expect::Accepted);
  replay_environment("clamp-", Expect::Accepted);
}

TEST(FuzzSeeds, HostileEnvironmentImagesAreCleanOneLineErrors) { replay_environment("bad-", Expect::Rejected); }

TEST(FuzzRegressions, EnvironmentFindingsReplayCleanly) {
  for (const char* target : {"hdr_fuzzer", "exr_fuzzer"}) {
    const bool exr = std::string(target) == "exr_fuzzer";
    replay(files_in(kSource / "tests/data/fuzz-regressions" / target), Expect::Either,
           [exr](const std::vector<std::uint8_t>& b) { return check_environment_input(b, exr); });
  }
}

}  // namespace
}  // namespace flythrough::fuzz

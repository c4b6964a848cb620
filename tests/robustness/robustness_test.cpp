#include "run_command.h"

#include "image/png_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(FLYTHROUGH_SOURCE_DIR) / "tests" / "data";

TEST(MalformedGltf, EachCorpusFileIsExit2WithAMessageNamingTheProblem) {
  std::ifstream in(kData / "gltf" / "bad" / "expected.json");
  const auto expected = nlohmann::json::parse(in);
  ASSERT_GT(expected.size(), 10u);
  const fs::path out = fs::temp_directory_path() / ("ft_bad_" + std::to_string(::getpid()));
  for (const auto& [name, phrase] : expected.items()) {
    const fs::path file = kData / "gltf" / "bad" / name;
    ASSERT_TRUE(fs::exists(file)) << file;
    const auto r = run_flythrough("render '" + file.string() + "' -o " + out.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << name << "\n" << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << name << " message must name the file:\n" << r.err;
    EXPECT_NE(r.err.find(phrase.get<std::string>()), std::string::npos) << name << " expected \"" << phrase << "\" in\n"
                                                                        << r.err;
    EXPECT_FALSE(fs::exists(out / "frame_00000.png")) << name;
  }
  fs::remove_all(out);
}

TEST(MalformedPath, CorpusFilesAreExit2ThroughTheRenderCommandToo) {
  const fs::path out = fs::temp_directory_path() / ("ft_badpath_" + std::to_string(::getpid()));
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kData / "paths" / "bad")) {
    const auto r = run_flythrough("render '" + entry.path().string() + "' -o " + out.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << entry.path() << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << entry.path() << "\n" << r.err;
    ++checked;
  }
  EXPECT_GT(checked, 50);
  fs::remove_all(out);
}

// Inputs of the wrong kind (tests/robustness/corpus/kinds): each, given where a scene or a path
// belongs, is one line naming the file, what was expected and what was found, exit 2, no output.
TEST(WrongKinds, EachCorpusFileIsExit2NamingWhatWasExpected) {
  const fs::path corpus = fs::path(FLYTHROUGH_SOURCE_DIR) / "tests" / "robustness" / "corpus" / "kinds";
  const fs::path out = fs::temp_directory_path() / ("ft_kinds_" + std::to_string(::getpid()));
  const std::string path = (corpus / "path.json").string(), scene = (corpus / "scene-named.json").string();
  std::vector<std::string> commands = {"render " + path + " " + path, "render " + scene + " " + scene,
                                       "sample " + scene, "path orbit " + path};
  int files = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    const std::string name = entry.path().filename().string();
    if (name == "path.json" || name == "scene-named.json") continue;
    for (const char* command : {"render ", "sample ", "path orbit "})
      commands.push_back(command + entry.path().string());
    ++files;
  }
  EXPECT_GE(files, 6);
  for (const auto& command : commands) {
    const auto r = run_flythrough(command + (command.rfind("render", 0) == 0 ? " -o " + out.string() : ""));
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(": file: expected "), std::string::npos) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(", found "), std::string::npos) << command << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written for a refused input";
  // Kinds come from content, not names: a glTF scene named .json is a scene.
  EXPECT_EQ(run_flythrough("path orbit " + scene).exit_code, 0);
  EXPECT_EQ(run_flythrough("sample " + path + " --steps 2").exit_code, 0);
}

// Peak resident memory of one `flythrough render` of `frames` frames of a one-quad scene.
long peak_rss_kib(int frames, const fs::path& out) {
  const double fps = 100;  // a 10 s path: 1001 frames at 100 fps, more with a higher fps
  const std::string path_json = R"({"duration": )" + std::to_string((frames - 1) / fps) +
                                R"(, "fps": 100, "curve": {"points": [[0,0,4],[1,0,4],[1,1,4]]},
      "orientation": {"mode": "center-of-interest", "center": [0,0,0]}})";
  const auto path_file = write_temp("mem_path.json", path_json);
  const std::string scene = (kData / "gltf" / "quad.gltf").string();
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 2);
    const std::string o = out.string();
    ::execl(FLYTHROUGH_EXE, FLYTHROUGH_EXE, "render", scene.c_str(), path_file.c_str(), "-o", o.c_str(), "--size",
            "16x16", "--samples", "1", "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "render of " << frames << " frames failed";
  return usage.ru_maxrss;
}

TEST(LongRender, TenThousandFramesUseNoMoreMemoryThanAHundred) {
  const fs::path a = fs::temp_directory_path() / ("ft_mem100_" + std::to_string(::getpid()));
  const fs::path b = fs::temp_directory_path() / ("ft_mem10k_" + std::to_string(::getpid()));
  const long small = peak_rss_kib(100, a);
  const long large = peak_rss_kib(10000, b);
  size_t written = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(b)) ++written;
  EXPECT_EQ(written, 10002u);  // 10,000 frames, cameras.json and sequence.json
  std::cout << "peak RSS: 100 frames " << small << " KiB, 10000 frames " << large << " KiB\n";
  // Steady memory: what grows with the frame count is cameras.json (~0.5 KiB a frame, built in
  // memory once) and the frame list; 10% of the baseline plus 8 MiB covers those and allocator
  // noise, while a leak of one 16x16 frame (1 KiB) per frame alone would add 10 MiB.
  EXPECT_LE(large, small + small / 10 + 8 * 1024) << "100 frames: " << small << " KiB, 10000: " << large << " KiB";
  fs::remove_all(a);
  fs::remove_all(b);
}

// The environment corpus (fuzz/seeds/environment, python3 fuzz/environment_seeds.py): each bad-*
// file is exit 2 with one line naming it, before any GL; each clamp-* file renders with one warning.
TEST(MalformedEnvironment, BadFilesAreExit2AndClampedOnesWarnOnce) {
  const fs::path out = fs::temp_directory_path() / ("ft_robust_env_" + std::to_string(::getpid()));
  int bad = 0, clamped = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(FLYTHROUGH_SOURCE_DIR) / "fuzz" / "seeds" / "environment")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bad-", 0) != 0 && name.rfind("clamp-", 0) != 0) continue;
    SCOPED_TRACE(name);
    const auto r = run_flythrough("render -o " + out.string() + " --frames 0 --size 16x9 --quiet --environment '" +
                                  entry.path().string() + "'");
    if (name.rfind("bad-", 0) == 0) {
      ++bad;
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(r.err.rfind("flythrough: " + entry.path().string() + ": ", 0), 0u) << r.err;
      EXPECT_EQ(count_lines(r.err), 1) << r.err;
    } else {
      ++clamped;
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(r.err.rfind("flythrough: warning: " + entry.path().string() + ": ", 0), 0u) << r.err;
      EXPECT_NE(r.err.find("clamped to 1e+06"), std::string::npos) << r.err;
    }
    fs::remove_all(out);
  }
  EXPECT_GE(bad, 6);
  EXPECT_GE(clamped, 2);
}

}  // namespace
}  // namespace flythrough::test

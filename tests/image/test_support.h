// Helpers for the image tests: a scratch folder removed afterwards, folder listings, deterministic
// test images, and running a check in a forked child (for per-process limits like RLIMIT_FSIZE).
#pragma once

#include "base/error.h"
#include "image/image.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <set>
#include <string>

namespace flythrough::test {

// The one-line message of a failed Status, "" for success.
inline std::string error_text(const Status& status) { return status ? "" : status.error().message(); }

// A fresh folder under the test temp dir, removed with everything in it at scope exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::path(::testing::TempDir()) / "flythrough-image-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp failed for " << pattern;
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ignored);
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// Every entry name in `folder`, hidden ones included (temporary files start with ".").
inline std::set<std::string> list_folder(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// A gradient with seeded noise: every pixel value occurs, so a channel mix-up or an off-by-one row
// stride shows up in an exact comparison.
inline Image noisy_gradient(int width, int height, int channels, uint32_t seed) {
  Image image = make_image(width, height, channels);
  std::mt19937 random(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        const int base = (c == 0 ? x * 255 / width : c == 1 ? y * 255 / height : (x + y) & 255);
        const int value = base + static_cast<int>(random() % 17) - 8;
        image.pixels[(static_cast<size_t>(y) * width + x) * channels + c] =
            static_cast<uint8_t>(std::clamp(value, 0, 255));
      }
  return image;
}

inline bool starts_with_text(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
inline bool ends_with_text(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Runs `child` in a forked process and returns what it wrote to the pipe given to it, or a line
// starting with "child " if it crashed or exited non-zero. Only for tests that run no threads at the
// fork, since a forked child has just the calling thread.
inline std::string run_in_child(const std::function<std::string()>& child) {
  int fds[2];
  if (::pipe(fds) != 0) return "child not started: pipe failed";
  const pid_t pid = ::fork();
  if (pid < 0) return "child not started: fork failed";
  if (pid == 0) {
    ::close(fds[0]);
    const std::string report = child();
    size_t done = 0;
    while (done < report.size()) {
      const ssize_t n = ::write(fds[1], report.data() + done, report.size() - done);
      if (n <= 0) ::_exit(3);
      done += static_cast<size_t>(n);
    }
    ::_exit(0);  // no atexit handlers or gtest teardown in the child
  }
  ::close(fds[1]);
  std::string report;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) report.append(buffer, n);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return "child died with signal " + std::to_string(WTERMSIG(status));
  if (WEXITSTATUS(status) != 0) return "child exited with " + std::to_string(WEXITSTATUS(status));
  return report;
}

}  // namespace flythrough::test

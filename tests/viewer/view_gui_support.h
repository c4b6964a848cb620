// Helpers of the viewer's end-to-end tests (view_gui_test.cpp, view_variant_gui_test.cpp): the
// fixture with a folder per test, running `flythrough`, a viewer in the background, screenshots,
// keys through the X server and the same-frame image limits.
#pragma once

#include "image/compare.h"
#include "image/png_io.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

namespace flythrough::gui_test {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const fs::path& file, const std::string& text) {
  // Atomic, as editors save: the viewer never reads half a file.
  const fs::path tmp = file.string() + ".tmp";
  std::ofstream(tmp, std::ios::binary) << text;
  fs::rename(tmp, file);
}

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

// %.17g, as the viewer's `print` writes numbers.
inline std::string shortest(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// A folder per test, removed afterwards unless the test failed (then its images help).
class ViewGui : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ft_view_" + std::to_string(::getpid()) + "_" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cwd_ = fs::current_path();
  }
  void TearDown() override {
    fs::current_path(cwd_);  // tests that run the viewer inside dir_ leave it before it goes
    if (!HasFailure()) fs::remove_all(dir_);
    else std::cerr << "kept " << dir_ << "\n";
  }
  fs::path file(const std::string& name) const { return dir_ / name; }

  // Runs `flythrough ARGS` to completion with `env` (shell assignments or `env -u ...`) in front.
  RunResult run(const std::string& args, const std::string& env = "") const {
    const fs::path out = file("stdout.txt"), err = file("stderr.txt");
    const std::string command =
        env + " " + FLYTHROUGH_EXE + " " + args + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), slurp(out), slurp(err)};
  }

  fs::path dir_, cwd_;
};

// The viewer running in the background while the test talks to it.
class BackgroundViewer {
 public:
  BackgroundViewer(const fs::path& dir, const std::string& args) : out_(dir / "bg_out.txt"), err_(dir / "bg_err.txt") {
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string command =
          std::string("exec ") + FLYTHROUGH_EXE + " " + args + " >" + quote(out_) + " 2>" + quote(err_) + " </dev/null";
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~BackgroundViewer() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  // Exit code, or -1 if still running after `seconds` (then it is killed).
  int wait(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  bool running() {
    int status = 0;
    if (reaped_) return false;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped_ = true;
      return false;
    }
    return true;
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }

 private:
  fs::path out_, err_;
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// Waits until the viewer has written `file` (screenshots are written atomically: present = complete).
inline bool wait_for_file(const fs::path& file, BackgroundViewer& viewer, double seconds = 60) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(file)) return true;
    if (!viewer.running()) return fs::exists(file);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// The viewer's window id on the X server, found by its title.
inline std::string viewer_window() {
  FILE* pipe = ::popen("timeout 20 xdotool search --sync --name '^flythrough view' 2>/dev/null | head -n 1", "r");
  if (pipe == nullptr) return "";
  char line[64] = {0};
  const bool got = std::fgets(line, sizeof line, pipe) != nullptr;
  ::pclose(pipe);
  std::string id = got ? line : "";
  while (!id.empty() && (id.back() == '\n' || id.back() == '\r')) id.pop_back();
  return id;
}

// A key press sent through the X server to the window, as a user's keyboard would.
inline void send_key(const std::string& window, const std::string& key) {
  const std::string command = "xdotool key --window " + window + " " + key;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

struct ScreenshotLine {
  int width = 0, height = 0, frame = -1;
  double t = -1;
};

// "flythrough: screenshot FILE (WxH, frame K, t T s)" for `name`.
inline ScreenshotLine screenshot_line(const std::string& log, const std::string& name) {
  const std::regex pattern("screenshot [^\\n]*" + name + " \\((\\d+)x(\\d+), frame (\\d+), t ([^ ]+) s\\)");
  std::smatch m;
  ScreenshotLine line;
  if (std::regex_search(log, m, pattern)) line = {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stod(m[4])};
  return line;
}

inline Image load(const fs::path& file) {
  Result<Image> r = read_png(file.string());
  EXPECT_TRUE(r.has_value()) << r.error().message();
  return *r;
}

// Viewer against render: both are llvmpipe running the same shaders into the same RenderTarget setup
// (size, samples, formats), and on the dev machine the images were bit-identical. The limits allow
// rounding noise of a differently built llvmpipe (GLX and OSMesa could come from other Mesa builds):
// no pixel more than 2 levels off in more than 0.01 % of pixels, mean at most 0.05. Frame k + 1
// (the camera ~0.1 m further) fails them by far: mean 16, 69 % of pixels at 320x180 (FrameMatchesRender).
inline CompareThresholds same_frame() {
  CompareThresholds t;
  t.pixel_threshold = 2;
  t.max_mean = 0.05;
  t.max_percent_over = 0.01;
  return t;
}

// Shown overlay or HUD: visibly different, at least 0.5 % of the pixels changed by more than 16 levels.
inline bool clearly_differs(const Image& a, const Image& b) {
  CompareThresholds t;
  t.max_mean = 255;
  t.max_percent_over = 0.5;
  return !compare_images(a, b, t).passed;
}

}  // namespace flythrough::gui_test

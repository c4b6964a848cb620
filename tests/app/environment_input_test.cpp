// Hostile environment inputs end to end (issue 27): a FIFO named by --environment or by the path
// file's "environment" is refused at once (it used to hang for good, deaf to SIGTERM); a hostile
// .hdr exits 2 with one line; SIGTERM ends the process while an input read blocks.
#include "app/exit_codes.h"
#include "app/signals.h"
#include "run_command.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

// `timeout 60`: without the fix the command never returns; with it, it must not take seconds.
CommandResult render_with(const std::string& args, double* seconds) {
  const fs::path out = fresh_dir("ft_envin", "out");
  const auto start = std::chrono::steady_clock::now();
  const CommandResult r = run_program("timeout -s KILL 60 " + std::string(FLYTHROUGH_EXE),
                                      "render -o " + out.string() + " --frames 0 --size 16x9 " + args);
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::remove_all(out);
  return r;
}

TEST(EnvironmentInput, AFifoAsEnvironmentIsRefusedAtOnce) {
  const fs::path dir = fresh_dir("ft_envin", "fifo");
  fs::create_directories(dir);
  ASSERT_EQ(::mkfifo((dir / "sky.hdr").c_str(), 0600), 0);
  double seconds = 0;
  const CommandResult r = render_with("--environment " + (dir / "sky.hdr").string(), &seconds);
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.err;
  EXPECT_EQ(r.err, "flythrough: " + (dir / "sky.hdr").string() + ": file: is a FIFO\n");
  EXPECT_LT(seconds, 30.0);
  // The same FIFO named by the path file's "environment" (relative to the path file).
  std::ifstream in(fs::path(FLYTHROUGH_SOURCE_DIR) / "scenes/default.path.json");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  text.insert(text.find('{') + 1, "\n  \"environment\": \"sky.hdr\",");
  std::ofstream(dir / "walk.path.json") << text;
  const CommandResult p = render_with((dir / "walk.path.json").string(), &seconds);
  EXPECT_EQ(p.exit_code, kExitBadInput) << p.err;
  EXPECT_NE(p.err.find("sky.hdr: file: is a FIFO"), std::string::npos) << p.err;
  EXPECT_LT(seconds, 30.0);
  fs::remove_all(dir);
}

// 56 bytes declaring 16384 x 8192 (3.7 GB decoded before): one line, exit 2, nothing allocated.
TEST(EnvironmentInput, AHdrDeclaringMoreThanItsBytesIsRefused) {
  std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8192 +X 16384\n";
  bytes.resize(56, '\0');  // stb_image read past the end as zeros: flat black rows
  const fs::path file = write_temp("tiny.hdr", bytes);
  double seconds = 0;
  const CommandResult r = render_with("--environment " + file.string(), &seconds);
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.err;
  EXPECT_EQ(r.err, "flythrough: " + file.string() +
                       ": declares 16384x8192, which needs at least 8552500 bytes; the file has 56 (truncated)\n");
  fs::remove(file);
}

// A child blocked in read() on a pipe no one writes, inside SignalCapture + InputReading, ends with
// 143 on SIGTERM (the handlers' SA_RESTART used to resume the read, for good).
TEST(EnvironmentInput, SigtermEndsAReadThatBlocks) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    SignalCapture capture;
    InputReading reading;
    char byte = 0;
    while (true) (void)::read(fds[0], &byte, 1);  // EINTR retried, as libraries do
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kExitTerminated);
  ::close(fds[0]);
  ::close(fds[1]);
}

}  // namespace
}  // namespace flythrough::test

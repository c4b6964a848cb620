#include "run_command.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <vector>

namespace flythrough::test {
namespace {

const std::string kPath = R"({"duration": 2, "fps": 10,
  "curve": {"points": [[0,0,0],[10,0,0],[10,0,10]]}, "timing": {"ease": "sine"}})";
const std::string kClosed = R"({"duration": 2, "fps": 10, "curve": {"closed": true,
  "points": [[0,0,0],[10,0,0],[10,0,10]]}})";

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : line) {
    if (c == sep) {
      parts.push_back(part);
      part.clear();
    } else part += c;
  }
  parts.push_back(part);
  return parts;
}

TEST(SampleCommand, CsvHeaderAndFrameGrid) {
  const auto file = write_temp("path.json", kPath);
  const auto r = run_flythrough("sample " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "frame,time,s,param,px,py,pz,fx,fy,fz,ux,uy,uz,fov");
  // The path's own fps: 2 s at 10 fps is frames 0..20.
  EXPECT_EQ(count_lines(r.out), 1 + 21);
}

TEST(SampleCommand, StepsAndFpsAndClosedLoops) {
  const auto open = write_temp("open.json", kPath), closed = write_temp("closed.json", kClosed);
  EXPECT_EQ(count_lines(run_flythrough("sample " + open.string() + " --steps 7").out), 1 + 8);
  EXPECT_EQ(count_lines(run_flythrough("sample " + open.string() + " --fps 3").out), 1 + 7);
  // A loop leaves out the frame at t = duration; --steps always includes both ends.
  EXPECT_EQ(count_lines(run_flythrough("sample " + closed.string()).out), 1 + 20);
  EXPECT_EQ(count_lines(run_flythrough("sample " + closed.string() + " --steps 4").out), 1 + 5);
}

TEST(SampleCommand, NumbersReadBackExactly) {
  const auto file = write_temp("exact.json", kPath);
  const auto r = run_flythrough("sample " + file.string() + " --steps 3");
  ASSERT_EQ(r.exit_code, 0);
  const auto lines = split(r.out, '\n');
  const auto last = split(lines[4], ',');
  ASSERT_EQ(last.size(), 14u) << lines[4];
  EXPECT_EQ(last[1], "2");   // time = duration
  EXPECT_EQ(last[3], "2");   // param at the end of two segments
  EXPECT_EQ(last[4], "10");  // the end knot, exactly
  EXPECT_EQ(last[6], "10");
  double s = 0;
  std::from_chars(last[2].data(), last[2].data() + last[2].size(), s);
  EXPECT_GT(s, 20.0);  // longer than the two chords of length 10
}

TEST(SampleCommand, JsonHasTheSameKeys) {
  const auto file = write_temp("json.json", kPath);
  const auto r = run_flythrough("sample " + file.string() + " --steps 1 --format json");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* key : {"\"frame\"", "\"time\"", "\"s\"", "\"param\"", "\"px\"", "\"fz\"", "\"uy\"", "\"fov\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  EXPECT_EQ(r.out.front(), '[');
}

TEST(SampleCommand, BadPathIsOneLineOnStderrAndExit2) {
  const auto bad = write_temp("bad.json", R"({"duration": -1, "curve": {"points": [[0,0,0],[1,0,0]]}})");
  const auto r = run_flythrough("sample " + bad.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ": /duration: "), std::string::npos) << r.err;
}

TEST(SampleCommand, MissingFileAndArgumentErrorsExit2) {
  auto r = run_flythrough("sample /nonexistent/path.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/path.json"), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  for (const char* args : {"sample", "sample a.json --steps 0", "sample a.json --steps 3 --fps 2",
                           "sample a.json --format xml", "no-such-command", "sample a.json --bogus"}) {
    r = run_flythrough(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
}

TEST(Cli, HelpAndVersion) {
  auto r = run_flythrough("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("sample"), std::string::npos);
  r = run_flythrough("sample --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--steps"), std::string::npos);
  r = run_flythrough("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("flythrough ", 0), 0u);
}

TEST(SampleCommand, DefaultPathSamples) {
  const std::string file = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/default.path.json";
  const auto r = run_flythrough("sample " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(count_lines(r.out), 100);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_EQ(r.out.find("inf"), std::string::npos);
}

}  // namespace
}  // namespace flythrough::test

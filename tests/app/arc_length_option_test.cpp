// `--arc-length SPEC` on sample, render and view, and `sample --compare-methods`, as a user runs them.
#include "run_command.h"

#include "app/render_inputs.h"
#include "input_arguments.h"
#include "motion/arc_length_spec.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace flythrough::test {
namespace {

const std::string kDefaultPath = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/default.path.json";
const std::string kChordExample =
    std::string(FLYTHROUGH_SOURCE_DIR) + "/tests/data/paths/good/arc-length-chord-table-three-js.json";

TEST(ArcLengthOption, BadSpecIsExit2WithOneLineNamingTheOption) {
  const std::vector<std::string> commands{"sample " + kDefaultPath, "render --frames 0 -o /tmp/ft_arc_length_unused",
                                          "view --screenshot /tmp/ft_arc_length_unused.png"};
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    const auto r = run_flythrough(command + " --arc-length chord-table:0");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "flythrough: --arc-length: samples: must be a whole number from 1 to 1000000, got 0\n");
  }
  const auto r = run_flythrough("sample " + kDefaultPath + " --arc-length simpson");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("flythrough: --arc-length: method: unknown value \"simpson\"", 0), 0u) << r.err;
  EXPECT_EQ(count_lines(r.err), 1);
}

// The override changes the motion (a 200-chord table is not exact), and naming the default
// explicitly gives byte-identical output to leaving it out.
TEST(ArcLengthOption, OverridesTheFileAndTheDefaultIsByteIdentical) {
  const auto plain = run_flythrough("sample " + kDefaultPath);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto same = run_flythrough("sample " + kDefaultPath + " --arc-length adaptive-gauss:1e-13:8");
  EXPECT_EQ(same.out, plain.out);
  const auto chords = run_flythrough("sample " + kDefaultPath + " --arc-length chord-table:200:linear");
  ASSERT_EQ(chords.exit_code, 0) << chords.err;
  EXPECT_EQ(count_lines(chords.out), count_lines(plain.out));
  EXPECT_NE(chords.out, plain.out);
  // The file's own chord table, overridden back to the default.
  const auto file = run_flythrough("sample " + kChordExample);
  const auto back = run_flythrough("sample " + kChordExample + " --arc-length adaptive-gauss");
  ASSERT_EQ(back.exit_code, 0) << back.err;
  EXPECT_NE(file.out, back.out);
}

TEST(ArcLengthOption, LoadInputsAppliesTheOverride) {
  auto checked = check_arguments({.inputs = {kDefaultPath},
                                  .size = "8x8",
                                  .background = "grey",
                                  .window = false,
                                  .arc_length = "gauss:8:4,inverse=newton"});
  ASSERT_TRUE(checked) << checked.error().message();
  ASSERT_TRUE(checked->arc_length);
  auto inputs = load_inputs(checked->files, quietly(std::nullopt, checked->arc_length));
  ASSERT_TRUE(inputs) << inputs.error().message();
  EXPECT_EQ(describe(inputs->path.spec().arc_length), "gauss:8:4,inverse=newton");
  // Entries: 4 pieces per segment plus the start.
  const int segments = inputs->path.curve().segment_count();
  EXPECT_EQ(inputs->path.arc_length().table_size(), size_t(4 * segments + 1));
}

void expect_comparison(const std::string& path_file, const std::string& own_spec) {
  const auto text = run_flythrough("sample " + path_file + " --compare-methods");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  const auto r = run_flythrough("sample " + path_file + " --compare-methods --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json table = nlohmann::json::parse(r.out);
  bool found_own = false, found_default = false;
  for (const auto& row : table.at("methods")) {
    const std::string spec = row.at("spec");
    EXPECT_NE(text.out.find(spec), std::string::npos) << "text table lacks " << spec;
    found_own = found_own || spec == own_spec;
    if (row.at("default").get<bool>()) {
      found_default = true;
      // The contract of the default (docs/arc-length.md): below 1e-9 L against the reference.
      EXPECT_LT(row.at("max_inverse_error").get<double>(), 1e-9) << path_file;
      EXPECT_LT(std::abs(row.at("length_error").get<double>()), 1e-9) << path_file;
    }
  }
  EXPECT_TRUE(found_own) << own_spec;
  EXPECT_TRUE(found_default);
  EXPECT_EQ(table.at("methods").size(), 12u);  // default_comparison_methods(); both paths use one of them
  EXPECT_GT(table.at("frames").at("count").get<int>(), 1);
}

TEST(CompareMethods, DefaultPathAndAChordTableExample) {
  expect_comparison(kDefaultPath, "adaptive-gauss:1e-13:8");
  expect_comparison(kChordExample, "chord-table:200:linear");
}

TEST(CompareMethods, AnOwnMethodOutsideTheListGetsARow) {
  const auto r = run_flythrough("sample " + kDefaultPath + " --compare-methods --format json --arc-length gauss:16:2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json table = nlohmann::json::parse(r.out);
  ASSERT_EQ(table.at("methods").size(), 13u);
  EXPECT_EQ(table.at("methods").back().at("spec"), "gauss:16:2");
}

TEST(CompareMethods, ExcludesStepsAndFps) {
  EXPECT_EQ(run_flythrough("sample " + kDefaultPath + " --compare-methods --steps 3").exit_code, 2);
  EXPECT_EQ(run_flythrough("sample " + kDefaultPath + " --compare-methods --fps 3").exit_code, 2);
}

}  // namespace
}  // namespace flythrough::test

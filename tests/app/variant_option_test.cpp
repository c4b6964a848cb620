// `--variant NAME` on render and view (KHR_materials_variants): a known name renders, an unknown one
// is exit 2 with one line listing the file's variants, an empty one is refused like other options.
#include "run_command.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

// tests/data/gltf/quad.gltf with two variants, "matte" and "shiny" (no mappings: both draw the same).
fs::path quad_with_variants() {
  std::string text = slurp(fs::path(FLYTHROUGH_SOURCE_DIR) / "tests/data/gltf/quad.gltf");
  text.insert(text.find('{') + 1,
              "\"extensionsUsed\": [\"KHR_materials_variants\"], \"extensions\": {\"KHR_materials_variants\": "
              "{\"variants\": [{\"name\": \"matte\"}, {\"name\": \"shiny\"}]}},");
  return write_temp("ft_variants.gltf", text);
}

TEST(VariantOption, AKnownVariantRenders) {
  const fs::path scene = quad_with_variants(), out = fresh_dir("ft_variant", "known");
  const CommandResult r = run_flythrough("render " + scene.string() + " -o " + out.string() +
                                         " --size 32x18 --frames 0 --variant shiny --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frame_00000.png"));
  fs::remove_all(out);
}

TEST(VariantOption, AnUnknownVariantIsExit2ListingTheVariants) {
  const fs::path scene = quad_with_variants(), out = fresh_dir("ft_variant", "unknown");
  const CommandResult r = run_flythrough("render " + scene.string() + " -o " + out.string() +
                                         " --size 32x18 --frames 0 --variant glossy --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(scene.string() + ": extensions.KHR_materials_variants: no variant \"glossy\"; "
                                        "the file's variants: \"matte\", \"shiny\""),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "frame_00000.png"));
  fs::remove_all(out);
}

TEST(VariantOption, ViewRefusesAnUnknownVariantBeforeOpeningAWindow) {
  const fs::path scene = quad_with_variants();
  const CommandResult r = run_flythrough("view " + scene.string() + " --variant glossy");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no variant \"glossy\""), std::string::npos) << r.err;
}

TEST(VariantOption, AnEmptyVariantIsRefused) {
  const CommandResult r = run_flythrough("render -o /tmp/ft_variant_empty --variant ''");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--variant"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flythrough::test

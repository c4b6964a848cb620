// URI resolution policy and the GLB container parser.
#include "scene/detail/glb.h"
#include "base/file_uri.h"

#include <gtest/gtest.h>

namespace flythrough {
namespace {

const std::filesystem::path kBase = "/scenes/house";

TEST(PercentDecode, DecodesAndRejectsMalformedEscapes) {
  EXPECT_EQ(percent_decode("a%20b%2Fc"), "a b/c");
  EXPECT_EQ(percent_decode("a+b"), "a+b");  // '+' is not a space in a URI path
  EXPECT_EQ(percent_decode("%E2%9D%A4"), "\xE2\x9D\xA4");
  EXPECT_FALSE(percent_decode("100%"));
  EXPECT_FALSE(percent_decode("%2"));
  EXPECT_FALSE(percent_decode("%zz"));
}

TEST(ResolveUri, RelativePathsStayInTheFolder) {
  EXPECT_EQ(resolve_file_uri("tex/wood%20oak.png", kBase, false), kBase / "tex/wood oak.png");
  EXPECT_EQ(resolve_file_uri("./a/../b.bin", kBase, false), kBase / "b.bin");
  EXPECT_EQ(resolve_file_uri("a\\b.bin", kBase, false), kBase / "a/b.bin");
}

TEST(ResolveUri, EscapesAreRefused) {
  for (const char* uri :
       {"../x.bin", "%2E%2E/x.bin", "%2e%2e%2fx.bin", "a/../../x.bin", "..\\x.bin", "a/%2E%2E/%2E%2E/x"}) {
    const Result<std::filesystem::path> r = resolve_file_uri(uri, kBase, false);
    EXPECT_FALSE(r) << uri;
    EXPECT_NE(r.error().what.find("escapes the scene folder"), std::string::npos) << uri << ": " << r.error().what;
  }
}

TEST(ResolveUri, AbsoluteHomeAndSchemesAreRefused) {
  struct Case {
    const char* uri;
    const char* reason;
  };
  for (const Case& c : {Case{"/etc/passwd", "absolute path"}, Case{"%2Fetc%2Fpasswd", "absolute path"},
                        Case{"~/x.bin", "home-relative"}, Case{"http://example.com/x.bin", "scheme 'http:'"},
                        Case{"HTTPS://example.com/x.bin", "scheme 'https:'"}, Case{"file:///etc/passwd", "file: URI"},
                        Case{"a%00b.bin", "NUL"}, Case{"", "empty"}, Case{"x%4", "percent"}}) {
    const Result<std::filesystem::path> r = resolve_file_uri(c.uri, kBase, false);
    EXPECT_FALSE(r) << c.uri;
    EXPECT_NE(r.error().what.find(c.reason), std::string::npos) << c.uri << ": " << r.error().what;
  }
}

TEST(ResolveUri, AllowOutsideAllowsPathsButNotNetworkSchemes) {
  EXPECT_EQ(resolve_file_uri("../x.bin", kBase, true), std::filesystem::path("/scenes/x.bin"));
  EXPECT_EQ(resolve_file_uri("/etc/x.bin", kBase, true), std::filesystem::path("/etc/x.bin"));
  EXPECT_EQ(resolve_file_uri("file:///etc/x%20y.bin", kBase, true), std::filesystem::path("/etc/x y.bin"));
  EXPECT_FALSE(resolve_file_uri("http://example.com/x.bin", kBase, true));
}

TEST(ResolveUri, NoBaseFolderMeansNoExternalFiles) {
  const Result<std::filesystem::path> r = resolve_file_uri("x.bin", {}, false);
  EXPECT_FALSE(r);
  EXPECT_NE(r.error().what.find("no base folder"), std::string::npos) << r.error().what;
}

TEST(DataUri, RecognizedCaseInsensitively) {
  EXPECT_TRUE(is_data_uri("data:application/octet-stream;base64,AAAA"));
  EXPECT_TRUE(is_data_uri("DATA:image/png;base64,"));
  EXPECT_FALSE(is_data_uri("data.bin"));
  EXPECT_FALSE(is_data_uri("mydata:x"));
}

std::vector<std::uint8_t> sample_glb() {
  const std::vector<std::uint8_t> bin = {1, 2, 3, 4, 5, 6};
  return write_glb(R"({"asset":{"version":"2.0"}})", bin);
}

TEST(Glb, RoundTripsJsonAndBin) {
  const std::vector<std::uint8_t> glb = sample_glb();
  ASSERT_TRUE(is_glb(glb));
  EXPECT_EQ(glb.size() % 4, 0u);
  const Result<GlbLayout> parsed = parse_glb(glb);
  ASSERT_TRUE(parsed) << parsed.error().what;
  const GlbLayout& g = *parsed;
  const std::string json(g.json.begin(), g.json.end());
  EXPECT_EQ(json.substr(0, 27), R"({"asset":{"version":"2.0"}})");
  ASSERT_EQ(g.bin.size(), 8u);  // padded to 4 bytes with zeros
  EXPECT_EQ(g.bin[5], 6);
  EXPECT_EQ(g.bin[7], 0);
  EXPECT_TRUE(g.bin_follows_json);
}

TEST(Glb, TruncationAnywhereIsAnError) {
  const std::vector<std::uint8_t> glb = sample_glb();
  for (std::size_t keep = 0; keep < glb.size(); ++keep) {
    const Result<GlbLayout> g = parse_glb(std::span<const std::uint8_t>(glb.data(), keep));
    ASSERT_FALSE(g) << "kept " << keep << " of " << glb.size();
    EXPECT_NE(g.error().what.find("truncated"), std::string::npos) << g.error().what;
  }
}

TEST(Glb, BadVersionAndChunkTypes) {
  std::vector<std::uint8_t> glb = sample_glb();
  glb[4] = 1;
  EXPECT_NE(parse_glb(glb).error().what.find("version 1"), std::string::npos);
  glb = sample_glb();
  glb[16] = 'X';  // JSON chunk type
  EXPECT_NE(parse_glb(glb).error().what.find("not JSON"), std::string::npos);
}

TEST(Glb, TrailingBytesWarnAndUnknownChunksAreSkipped) {
  std::vector<std::uint8_t> glb = sample_glb();
  glb.push_back(0);
  const Result<GlbLayout> g = parse_glb(glb);
  ASSERT_TRUE(g) << g.error().what;
  EXPECT_NE(g->warning, "");
  // Rename the BIN chunk to an unknown type: skipped, so no BIN.
  std::vector<std::uint8_t> odd = sample_glb();
  const std::size_t bin_header = 20 + ((27 + 3) & ~std::size_t(3));
  odd[bin_header + 4] = 'Z';
  const Result<GlbLayout> h = parse_glb(odd);
  ASSERT_TRUE(h) << h.error().what;
  EXPECT_TRUE(h->bin.empty());
}

}  // namespace
}  // namespace flythrough

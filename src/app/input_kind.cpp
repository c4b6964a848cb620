#include "app/input_kind.h"

#include "base/input_file.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <set>

namespace flythrough {

namespace {

namespace fs = std::filesystem;

// A JSON input is classified from its top-level keys; this much of a large glTF is plenty in
// practice ("asset" is usually first), and a path file is far smaller.
constexpr size_t kProbeBytes = 4 << 20;

// Collects the keys of the top-level object and stops at the first syntax error (a truncated
// prefix still gives the keys read so far).
class TopLevelKeys : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::set<std::string> keys;
  bool object_at_top = false;
  bool started = false;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return start_value(); }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    if (!started) object_at_top = true;
    start_value();
    ++depth_;
    return true;
  }
  bool key(string_t& name) override {
    if (depth_ == 1) keys.insert(name);
    return true;
  }
  bool end_object() override { return --depth_ >= 0; }
  bool start_array(std::size_t) override {
    start_value();
    ++depth_;
    return true;
  }
  bool end_array() override { return --depth_ >= 0; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  bool start_value() {
    started = true;
    return true;
  }
  int depth_ = 0;
};

bool looks_like_text(std::string_view bytes) {
  const size_t n = std::min<size_t>(bytes.size(), 4096);
  return std::none_of(bytes.begin(), bytes.begin() + long(n), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return b == 0 || (b < 0x20 && c != '\n' && c != '\r' && c != '\t');
  });
}

}  // namespace

bool is_scene(InputKind kind) { return kind == InputKind::Glb || kind == InputKind::GltfJson; }

InputProbe probe_bytes(std::string_view bytes) {
  if (bytes.substr(0, 4) == "glTF") return {InputKind::Glb, "a GLB scene"};
  const size_t first = bytes.find_first_not_of(" \t\r\n\xef\xbb\xbf");
  if (first == std::string_view::npos) return {InputKind::Other, bytes.empty() ? "an empty file" : "a blank text file"};
  if (bytes[first] == '{' || bytes[first] == '[') {
    TopLevelKeys sax;
    nlohmann::json::sax_parse(bytes.substr(first), &sax, nlohmann::json::input_format_t::json, false);
    const auto has = [&sax](const char* key) { return sax.keys.count(key) > 0; };
    if (sax.object_at_top && has("asset")) return {InputKind::GltfJson, "a glTF scene"};
    if (sax.object_at_top && (has("curve") || ((has("$schema") || has("version")) &&
                                               (has("duration") || has("orientation") || has("timing")))))
      return {InputKind::Path, "a camera path file"};
    if (sax.object_at_top)
      return {InputKind::OtherJson,
              "a JSON object that is neither a glTF scene (no \"asset\") nor a camera path (no \"curve\")"};
    return {InputKind::OtherJson, "JSON that is not an object"};
  }
  if (bytes.substr(0, 8) == "\x89PNG\r\n\x1a\n") return {InputKind::Other, "a PNG image"};
  if (bytes.substr(0, 3) == "\xff\xd8\xff") return {InputKind::Other, "a JPEG image"};
  return looks_like_text(bytes) ? InputProbe{InputKind::Other, "a text file that is not JSON"}
                                : InputProbe{InputKind::Other, "a binary file that is not GLB"};
}

Status expect_input(const std::string& file, const InputProbe& probe, const Expected& expected) {
  if (probe.kind == InputKind::Missing) {
    return fail(file, "file", "cannot open: " + probe.found);
  }
  if (probe.kind == InputKind::NotRegular) return fail(file, "file", "is " + probe.found);
  const bool fits = (expected.scene && is_scene(probe.kind)) || (expected.path && probe.kind == InputKind::Path);
  if (fits) return {};
  return fail(file, "file", "expected " + expected.text + ", found " + probe.found);
}

InputProbe probe_input(const std::string& file) {
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (ec || !fs::exists(status)) return {InputKind::Missing, "no such file"};
  // The kind is checked on the opened descriptor (input_file.h): a FIFO is never waited on.
  auto opened = open_input_file(file);
  if (!opened) {
    const std::string& what = opened.error().what;
    if (what.rfind("is ", 0) == 0) return {InputKind::NotRegular, what.substr(3)};  // "a FIFO", "a directory"
    return {InputKind::Missing, "not readable"};
  }
  std::string head(std::min<std::uint64_t>(kProbeBytes, opened->size()), '\0');
  head.resize(read_fully(opened->fd(), head.data(), head.size()));
  return probe_bytes(head);
}

}  // namespace flythrough

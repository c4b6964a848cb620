#include "scene/detail/json_scan.h"

#include "base/json_limits.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace flythrough::detail {
namespace {

using json = nlohmann::json;

// Tracks the path of each value and records the few fields JsonScan wants.
class ScanHandler : public nlohmann::json_sax<json> {
 public:
  ScanHandler(JsonScan& out, int max_depth) : out_(out), max_depth_(max_depth) {}
  const std::string& error() const { return error_; }

  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t v) override {
    if (!scalar()) return false;
    if (JsonCount* c = count_field()) {
      c->present = true;
      c->valid = v >= 0;
      c->value = v >= 0 ? static_cast<std::uint64_t>(v) : 0;
    }
    return true;
  }
  bool number_unsigned(number_unsigned_t v) override {
    if (!scalar()) return false;
    if (JsonCount* c = count_field()) {
      c->present = true;
      c->valid = v < (std::uint64_t(1) << 63);
      c->value = v;
    }
    return true;
  }
  bool number_float(number_float_t v, const string_t&) override {
    if (!scalar()) return false;
    if (JsonCount* c = count_field()) {
      c->present = true;
      c->valid = v >= 0 && v < 9.2e18 && std::floor(v) == v;
      c->value = c->valid ? static_cast<std::uint64_t>(v) : 0;
    }
    return true;
  }
  bool string(string_t& v) override {
    if (!scalar()) return false;
    if (std::optional<std::string>* s = string_field()) *s = std::move(v);
    return true;
  }
  bool binary(binary_t&) override { return scalar(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    if (k == "KHR_draco_mesh_compression") out_.mentions_draco = true;
    stack_.back().key = std::move(k);
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex) override {
    error_ = ex.what();
    return false;
  }

 private:
  struct Frame {
    bool is_array = false;
    std::size_t index = 0;  // arrays: index of the current element
    std::string key;        // objects: the current key
  };

  enum class Section { None, Buffers, Views, Images };

  // Bookkeeping before every value: advances the enclosing array's element index and counts it, as a
  // free-form value too inside extras or extensions (tinygltf copies those into its own Value tree).
  // True when this value is the extras or extensions member itself.
  bool before_value() {
    ++out_.values;
    if (!stack_.empty() && stack_.back().is_array) ++stack_.back().index;
    const bool entering = free_from_ < 0 && !stack_.empty() && !stack_.back().is_array &&
                          (stack_.back().key == "extras" || stack_.back().key == "extensions");
    if (free_from_ >= 0 || entering) ++out_.free_values;
    return entering;
  }
  bool close() {
    stack_.pop_back();
    if (static_cast<int>(stack_.size()) == free_from_) free_from_ = -1;
    return true;
  }
  bool scalar() {
    before_value();
    return true;
  }
  bool open(bool is_array) {
    if (before_value()) free_from_ = static_cast<int>(stack_.size());
    if (static_cast<int>(stack_.size()) >= max_depth_) {
      error_ = json_too_deep(max_depth_);
      return false;
    }
    // Elements of the top-level arrays we care about: make room for them.
    if (!is_array && stack_.size() == 2 && stack_[1].is_array) {
      const std::size_t i = stack_[1].index;
      switch (section()) {
        case Section::Buffers: out_.buffers.resize(i + 1); break;
        case Section::Views: out_.views.resize(i + 1); break;
        case Section::Images: out_.images.resize(i + 1); break;
        case Section::None: break;
      }
    }
    stack_.push_back(Frame{is_array, static_cast<std::size_t>(-1), {}});
    out_.max_depth = std::max(out_.max_depth, static_cast<int>(stack_.size()));
    return true;
  }
  // Which top-level array the current element belongs to (depth 3: root.key[i].field).
  Section section() const {
    if (stack_.size() < 2 || stack_[0].is_array || !stack_[1].is_array) return Section::None;
    const std::string& k = stack_[0].key;
    if (k == "buffers") return Section::Buffers;
    if (k == "bufferViews") return Section::Views;
    if (k == "images") return Section::Images;
    return Section::None;
  }
  bool at_field() const { return stack_.size() == 3 && !stack_[2].is_array; }
  JsonCount* count_field() {
    if (!at_field()) return nullptr;
    const std::size_t i = stack_[1].index;
    const std::string& f = stack_[2].key;
    switch (section()) {
      case Section::Buffers:
        if (f == "byteLength") return &out_.buffers[i].byte_length;
        break;
      case Section::Views:
        if (f == "buffer") return &out_.views[i].buffer;
        if (f == "byteOffset") return &out_.views[i].byte_offset;
        if (f == "byteLength") return &out_.views[i].byte_length;
        break;
      case Section::Images:
        if (f == "bufferView") return &out_.images[i].buffer_view;
        break;
      case Section::None: break;
    }
    return nullptr;
  }
  std::optional<std::string>* string_field() {
    if (!at_field()) return nullptr;
    const std::size_t i = stack_[1].index;
    const std::string& f = stack_[2].key;
    switch (section()) {
      case Section::Buffers:
        if (f == "uri") return &out_.buffers[i].uri;
        break;
      case Section::Images:
        if (f == "uri") return &out_.images[i].uri;
        if (f == "name") return &out_.images[i].name;
        break;
      default: break;
    }
    return nullptr;
  }

  JsonScan& out_;
  std::string error_;  // why the scan stopped: parse error (with line and column) or depth violation
  int max_depth_;
  std::vector<Frame> stack_;
  int free_from_ = -1;  // the depth of the extras or extensions container being read; -1: none
};

}  // namespace

Result<JsonScan> scan_gltf_json(std::span<const std::uint8_t> text, int max_depth) {
  JsonScan out;
  ScanHandler handler(out, max_depth);
  const bool ok = json::sax_parse(text.begin(), text.end(), &handler);
  if (!ok) return fail("", "", handler.error().empty() ? "JSON could not be parsed" : handler.error());
  return out;
}

}  // namespace flythrough::detail

#include "pathfile/detail/json_document.h"

#include "base/error.h"

#include <algorithm>
#include <optional>
#include <unordered_set>
#include <utility>
#include <vector>

namespace flythrough::pathfile {
namespace {

// "L:C" of the byte nlohmann stopped at; `position` counts bytes read, so the offending byte is
// position - 1 (or the end of the text for "unexpected end of input").
std::string line_column(std::string_view text, std::size_t position) {
  const std::size_t at = std::min(position == 0 ? 0 : position - 1, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(at - line_start + 1);
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
// without the id and position, which the caller reports as WHERE.
std::string syntax_message(std::string_view what) {
  if (const auto close = what.find("] "); what.starts_with("[json.exception.") && close != what.npos) {
    what.remove_prefix(close + 2);
  }
  if (what.starts_with("parse error")) {
    if (const auto colon = what.find(": "); colon != what.npos) what.remove_prefix(colon + 2);
  }
  return one_line(what);
}

// The comma before the closing bracket at byte `at`, if that is all that is wrong there: JSON allows
// no trailing comma (JavaScript, Python and JSON5 do), the commonest slip when editing by hand, and
// nlohmann names the bracket after it, often on the next line.
std::optional<std::size_t> trailing_comma(std::string_view text, std::size_t at) {
  if (at >= text.size() || (text[at] != '}' && text[at] != ']')) return std::nullopt;
  std::size_t i = at;
  while (i > 0 && (text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n' || text[i - 1] == '\r')) --i;
  if (i == 0 || text[i - 1] != ',') return std::nullopt;
  return i - 1;
}

// nlohmann SAX consumer: builds the document like nlohmann's own DOM parser, but also rejects
// duplicate keys (which nlohmann silently overwrites) and records the first error.
class DocumentBuilder {
 public:
  DocumentBuilder(std::string_view text, const std::string& file_name) : text_(text), file_name_(file_name) {}

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool value) { return add(Json(value)); }
  bool number_integer(Json::number_integer_t value) { return add(Json(value)); }
  bool number_unsigned(Json::number_unsigned_t value) { return add(Json(value)); }
  bool number_float(Json::number_float_t value, const Json::string_t&) { return add(Json(value)); }
  bool string(Json::string_t& value) { return add(Json(std::move(value))); }
  bool binary(Json::binary_t& value) { return add(Json(std::move(value))); }

  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(Json::string_t& key) {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(key).second) {
      return refuse(where_of(child(pointer(), key)), "duplicate key " + flythrough::quoted(key));
    }
    frame.pending_key = std::move(key);
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    if (position > 0)
      if (const auto comma = trailing_comma(text_, position - 1))
        return refuse(line_column(text_, *comma + 1),
                      std::string("trailing comma before '") + text_[position - 1] + "' (JSON allows none)");
    return refuse(line_column(text_, position), syntax_message(e.what()));
  }

  Json& document() { return root_; }
  // Success until the first error, which is kept.
  const Status& status() const { return status_; }

 private:
  struct Frame {
    Json* value;                           // the open object or array
    std::string token;                     // its key or index in the enclosing container
    std::unordered_set<std::string> keys;  // keys seen so far, for duplicate detection
    std::string pending_key;               // key of the next member value
  };

  // Puts `value` into the open container; returns where it now lives and its pointer token.
  // Pointers into a container stay valid while it is open: only its last element is ever filled.
  std::pair<Json*, std::string> insert(Json&& value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return {&root_, ""};
    }
    Frame& frame = frames_.back();
    if (frame.value->is_array()) {
      std::string token = std::to_string(frame.value->size());
      frame.value->push_back(std::move(value));
      return {&frame.value->back(), std::move(token)};
    }
    // The key is known to be new, so append without ordered_map's linear search.
    auto& members = frame.value->get_ref<Json::object_t&>();
    members.emplace_back(frame.pending_key, std::move(value));
    return {&members.back().second, frame.pending_key};
  }

  bool add(Json&& value) {
    insert(std::move(value));
    return true;
  }

  bool open(Json&& container) {
    // A path file nests 4 levels at most (/fov/keys/0, /curve/points/0/p); anything far deeper is
    // hostile, and copying or checking a deep value would recurse once per level. WHERE is the
    // top-level member that holds the nest (its own pointer would be thousands of "/0").
    if (frames_.size() >= kMaxDepth) {
      const bool in_member = frames_.front().value->is_object() && frames_.size() > 1;
      return refuse(in_member ? child("", frames_[1].token) : "(root)",
                    "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    auto [slot, token] = insert(std::move(container));
    frames_.push_back(Frame{slot, std::move(token), {}, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  bool refuse(std::string where, std::string what) {
    status_ = flythrough::fail(file_name_, std::move(where), std::move(what));
    return false;  // stops the SAX parse
  }

  std::string pointer() const {
    std::string result;
    for (std::size_t i = 1; i < frames_.size(); ++i) result = child(result, frames_[i].token);
    return result;
  }

  static constexpr std::size_t kMaxDepth = 64;

  std::string_view text_;
  const std::string& file_name_;
  Json root_;
  std::vector<Frame> frames_;
  Status status_;
};

}  // namespace

Result<Json> parse_document(std::string_view text, const std::string& file_name) {
  DocumentBuilder builder(text, file_name);
  const bool parsed = Json::sax_parse(text, &builder);
  if (!builder.status()) return flythrough::fail(builder.status().error());
  if (!parsed) return flythrough::fail(file_name, "(root)", "invalid JSON");
  return std::move(builder.document());
}

}  // namespace flythrough::pathfile

#include "app/sequence.h"

#include "app/frame_spec.h"

#include <nlohmann/json.hpp>
#include <xxhash.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace flythrough {

namespace {

using Json = nlohmann::json;  // std::map keys: sorted, so the text is deterministic

// A real sequence.json is a few hundred bytes; anything this large is not one.
constexpr std::streamsize kMaxSequenceBytes = 1 << 20;

Json identity_json(const InputIdentity& input) { return Json{{"name", input.name}, {"hash", input.hash}}; }

// The record's limits, the same as what render writes: the grid of render_inputs.h's kMaxFrames,
// --size's 1..16384 (render_inputs' parse_size), --fps's kMinFps..kMaxFps (motion/path_spec.h).
constexpr long long kMaxGridFrames = 1'000'000'000;
constexpr long long kMaxSide = 16384;

// Typed, range-checked access with the pointer of the first missing, mistyped or out-of-range key.
struct Reader {
  const Json& root;
  const std::string& file;
  std::optional<Error> error;

  const Json* find(const std::string& pointer) {
    if (error) return nullptr;
    const Json::json_pointer at(pointer);
    if (root.contains(at)) return &root.at(at);
    error = Error{file, pointer, "missing"};
    return nullptr;
  }
  void refuse(const std::string& pointer, const std::string& what) {
    if (!error) error = Error{file, pointer, what};
  }
  // A whole number in min..max (a JSON 3.0 or 1e300 is not one: nlohmann would cast it).
  long long integer(const std::string& pointer, long long min, long long max) {
    const Json* value = find(pointer);
    if (value == nullptr) return min;
    if (!value->is_number_integer()) {
      refuse(pointer, "has the wrong type");
      return min;
    }
    // nlohmann reads every non-negative integer as unsigned: both bounds apply to it too.
    const bool in_range = value->is_number_unsigned()
                              ? (min <= 0 || value->get<unsigned long long>() >= (unsigned long long)min) &&
                                    value->get<unsigned long long>() <= (unsigned long long)max
                              : value->get<long long>() >= min && value->get<long long>() <= max;
    if (!in_range) {
      refuse(pointer,
             "must be an integer in " + std::to_string(min) + ".." + std::to_string(max) + ", got " + value->dump());
      return min;
    }
    return value->get<long long>();
  }
  double number(const std::string& pointer) {
    const Json* value = find(pointer);
    if (value == nullptr) return 0;
    if (!value->is_number()) refuse(pointer, "has the wrong type");
    return value->is_number() ? value->get<double>() : 0;
  }
  std::string text(const std::string& pointer) {
    const Json* value = find(pointer);
    if (value == nullptr) return {};
    if (!value->is_string()) refuse(pointer, "has the wrong type");
    return value->is_string() ? value->get<std::string>() : std::string();
  }
  std::vector<std::string> texts(const std::string& pointer) {
    const Json* value = find(pointer);
    std::vector<std::string> out;
    if (value == nullptr) return out;
    if (!value->is_array()) refuse(pointer, "has the wrong type");
    for (size_t i = 0; value->is_array() && i < value->size(); ++i)
      out.push_back(text(pointer + "/" + std::to_string(i)));
    return out;
  }
  InputIdentity identity(const std::string& pointer) {
    InputIdentity input{text(pointer + "/name"), text(pointer + "/hash")};
    const bool hex = input.hash.size() == 41 && input.hash.rfind("xxh3-128:", 0) == 0 &&
                     input.hash.find_first_not_of("0123456789abcdef", 9) == std::string::npos;
    if (!error && !hex) refuse(pointer + "/hash", "expected xxh3-128: and 32 hex digits, got " + quoted(input.hash));
    return input;
  }
};

// The record's frames must be a --frames spec of its grid holding frame_count frames.
void check_frames(Reader& read, const SequenceRecord& r) {
  if (read.error || r.frames.empty()) {
    if (!read.error && r.frame_count != 0) read.refuse("/frames", "does not hold frame_count frames");
    return;
  }
  const Result<FrameSet> frames = parse_frame_spec(r.frames, r.grid_frames);
  if (!frames) return read.refuse("/frames", frames.error().what);
  if (frames->size() != r.frame_count) read.refuse("/frames", "does not hold frame_count frames");
}

// The optional annotation keys: "annotations" (each "coco", once) and "classes" (a class table's
// classes, names non-empty and unique, as class_table.h checks the file).
void read_annotations(Reader& read, const Json& root, SequenceRecord& r) {
  if (root.contains("annotations")) r.annotations = read.texts("/annotations");
  for (std::size_t i = 0; i < r.annotations.size(); ++i)
    if (r.annotations[i] != "coco" || i > 0)
      read.refuse("/annotations/" + std::to_string(i), "expected [\"coco\"], the one annotation format");
  if (!root.contains("classes")) return;
  const Json* list = read.find("/classes");
  if (list && (!list->is_array() || list->empty() || list->size() > kMaxClasses))
    return read.refuse("/classes", "must be a list of 1.." + std::to_string(kMaxClasses) + " classes");
  std::set<std::string> names;  // a set: a list of thousands is checked in n log n
  for (std::size_t i = 0; list && i < list->size(); ++i) {
    const std::string at = "/classes/" + std::to_string(i);
    SemanticClass c{read.text(at + "/name"), read.texts(at + "/nodes")};
    if (!read.error && c.name.empty()) read.refuse(at + "/name", "a class needs a name");
    if (!read.error && !names.insert(c.name).second) read.refuse(at + "/name", quoted(c.name) + " is listed twice");
    r.classes.push_back(std::move(c));
  }
}

}  // namespace

std::string content_hash(std::span<const std::uint8_t> bytes) {
  const XXH128_hash_t hash = XXH3_128bits(bytes.data(), bytes.size());
  char text[64];
  std::snprintf(text, sizeof text, "xxh3-128:%016llx%016llx", static_cast<unsigned long long>(hash.high64),
                static_cast<unsigned long long>(hash.low64));
  return text;
}

std::string sequence_json(const SequenceRecord& r) {
  const Json json = {
      {"flythrough_sequence", kSequenceFormatVersion},
      {"frames", r.frames},
      {"frame_count", r.frame_count},
      {"grid_frames", r.grid_frames},
      {"fps", r.fps},
      {"w", r.width},
      {"h", r.height},
      {"channels", r.channels},
      {"format", r.format},
      {"passes", r.passes},
      {"scene", identity_json(r.scene)},
      {"path", identity_json(r.path)},
  };
  Json out = json;
  if (!r.arc_length.empty()) out["arc_length"] = r.arc_length;
  if (!r.annotations.empty()) out["annotations"] = r.annotations;
  for (const SemanticClass& c : r.classes) out["classes"].push_back({{"name", c.name}, {"nodes", c.node_patterns}});
  return out.dump(2) + "\n";
}

Result<SequenceRecord> read_sequence_json(const std::string& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    return fail(file, "file", "not a regular file");  // a FIFO there would block the read
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(file, "", "cannot open (not a flythrough output folder, or not rendered yet)");
  std::string text(static_cast<size_t>(kMaxSequenceBytes) + 1, '\0');
  in.read(text.data(), kMaxSequenceBytes + 1);
  text.resize(static_cast<size_t>(in.gcount()));
  if (static_cast<std::streamsize>(text.size()) > kMaxSequenceBytes)
    return fail(file, "", "larger than 1 MiB: not a sequence.json");
  return parse_sequence_json(text, file);
}

Result<SequenceRecord> parse_sequence_json(std::string_view text, const std::string& file) {
  if (text.size() > size_t(kMaxSequenceBytes)) return fail(file, "", "larger than 1 MiB: not a sequence.json");
  const Json root = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded() || !root.is_object()) return fail(file, "(root)", "not a JSON object");
  Reader read{root, file, std::nullopt};
  SequenceRecord r;
  const long long version = read.integer("/flythrough_sequence", 0, 1LL << 40);
  if (!read.error && version != kSequenceFormatVersion)
    return fail(file, "/flythrough_sequence",
                "version " + std::to_string(version) + " is not supported (this flythrough writes 1)");
  r.frames = read.text("/frames");
  r.frame_count = read.integer("/frame_count", 0, kMaxGridFrames);
  r.grid_frames = int(read.integer("/grid_frames", 1, kMaxGridFrames));
  r.fps = read.number("/fps");
  if (!read.error && !(std::isfinite(r.fps) && r.fps > 0))
    read.refuse("/fps", "must be a finite number > 0, got " + root["fps"].dump());
  if (!read.error && !fps_in_range(r.fps))
    read.refuse("/fps", std::string(kFpsRangeRule) + ", got " + root["fps"].dump());
  r.width = int(read.integer("/w", 1, kMaxSide));
  r.height = int(read.integer("/h", 1, kMaxSide));
  r.channels = int(read.integer("/channels", 3, 4));
  r.format = read.text("/format");
  r.passes = read.texts("/passes");
  if (!read.error && (r.passes.empty() || r.passes.front() != "color"))
    read.refuse("/passes", "must list color first, as render writes it");
  r.scene = read.identity("/scene");
  r.path = read.identity("/path");
  if (root.contains("arc_length")) r.arc_length = read.text("/arc_length");
  read_annotations(read, root, r);
  check_frames(read, r);
  if (read.error) return fail(*read.error);
  return r;
}

}  // namespace flythrough

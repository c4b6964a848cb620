#include "app/sequence.h"

#include <nlohmann/json.hpp>
#include <xxhash.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace flythrough {

namespace {

using Json = nlohmann::json;  // std::map keys: sorted, so the text is deterministic

// A real sequence.json is a few hundred bytes; anything this large is not one.
constexpr std::streamsize kMaxSequenceBytes = 1 << 20;

Json identity_json(const InputIdentity& input) { return Json{{"name", input.name}, {"hash", input.hash}}; }

// Typed access with the pointer of the first missing or mistyped key.
struct Reader {
  const Json& root;
  const std::string& file;
  std::optional<Error> error;

  template <class T>
  T get(const std::string& pointer) {
    if (error) return T{};
    const Json::json_pointer at(pointer);
    try {
      if (!root.contains(at)) {
        error = Error{file, pointer, "missing"};
        return T{};
      }
      return root.at(at).get<T>();
    } catch (const Json::exception&) {
      error = Error{file, pointer, "has the wrong type"};
      return T{};
    }
  }
};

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
  return out.dump(2) + "\n";
}

Result<SequenceRecord> read_sequence_json(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(file, "", "cannot open (not a flythrough output folder, or not rendered yet)");
  std::string text(static_cast<size_t>(kMaxSequenceBytes) + 1, '\0');
  in.read(text.data(), kMaxSequenceBytes + 1);
  text.resize(static_cast<size_t>(in.gcount()));
  if (static_cast<std::streamsize>(text.size()) > kMaxSequenceBytes)
    return fail(file, "", "larger than 1 MiB: not a sequence.json");
  const Json root = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded() || !root.is_object()) return fail(file, "(root)", "not a JSON object");
  Reader read{root, file, std::nullopt};
  SequenceRecord r;
  const int version = read.get<int>("/flythrough_sequence");
  if (!read.error && version != kSequenceFormatVersion)
    return fail(file, "/flythrough_sequence",
                "version " + std::to_string(version) + " is not supported (this flythrough writes 1)");
  r.frames = read.get<std::string>("/frames");
  r.frame_count = read.get<long long>("/frame_count");
  r.grid_frames = read.get<int>("/grid_frames");
  r.fps = read.get<double>("/fps");
  r.width = read.get<int>("/w");
  r.height = read.get<int>("/h");
  r.channels = read.get<int>("/channels");
  r.format = read.get<std::string>("/format");
  r.passes = read.get<std::vector<std::string>>("/passes");
  r.scene = {read.get<std::string>("/scene/name"), read.get<std::string>("/scene/hash")};
  r.path = {read.get<std::string>("/path/name"), read.get<std::string>("/path/hash")};
  if (root.contains("arc_length")) r.arc_length = read.get<std::string>("/arc_length");
  if (read.error) return fail(*read.error);
  if (r.width < 1 || r.height < 1 || (r.channels != 3 && r.channels != 4) || r.grid_frames < 0)
    return fail(file, "(root)", "w, h, channels or grid_frames out of range");
  return r;
}

}  // namespace flythrough

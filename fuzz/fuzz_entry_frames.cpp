// The fuzzing entry points of what a render leaves behind and later commands read back (fuzz_entry.h):
// sequence.json, read by `encode`, `verify` and `--skip-existing`, and the frame headers they read
// to learn a planted frame's size without decoding it.
#include "fuzz/fuzz_entry.h"

#include "app/sequence.h"
#include "image/image_header.h"
#include "motion/path_spec.h"

#include <cmath>
#include <exception>
#include <string_view>

namespace flythrough::fuzz {
namespace {

constexpr const char* kSequenceName = "fuzz-input/sequence.json";

// "" or what is wrong with an error: it names the input, says something, and is one line.
std::string check_one_line(const Error& e, const std::string& file) {
  const std::string m = e.message();
  if (e.file != file || e.what.empty()) return "malformed error: '" + m + "'";
  if (m.find_first_of("\r\n") != std::string::npos) return "error is not one line: '" + m + "'";
  const std::string ours = without_quoted(m);  // the input's own strings may say anything
  if (ours.find("[json.exception.") != std::string::npos && ours.find("syntax error") == std::string::npos)
    return "error carries nlohmann's text: '" + m + "'";
  return "";
}

// The fields encode and verify rely on after a record was accepted (sequence.h's rules).
std::string check_record(const SequenceRecord& r) {
  if (r.width < 1 || r.width > 16384 || r.height < 1 || r.height > 16384) return "accepted a size out of 1..16384";
  if (!std::isfinite(r.fps) || !fps_in_range(r.fps)) return "accepted an fps out of kMinFps..kMaxFps";
  if (r.frame_count < 0 || r.grid_frames < 0) return "accepted a negative frame count";
  if (r.channels != 3 && r.channels != 4) return "accepted channels other than 3 or 4";
  if (r.passes.empty()) return "accepted a record without passes";
  return "";
}

}  // namespace

Verdict check_sequence_input(std::span<const std::uint8_t> bytes) {
  return guarded([&] {
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const Result<SequenceRecord> record = parse_sequence_json(text, kSequenceName);
    if (!record) return Verdict{false, check_one_line(record.error(), kSequenceName)};
    if (std::string problem = check_record(*record); !problem.empty()) return Verdict{true, problem};
    // What render writes, encode and verify must read back as the same record.
    const std::string written = sequence_json(*record);
    const Result<SequenceRecord> again = parse_sequence_json(written, kSequenceName);
    if (!again) return Verdict{true, "its own record is refused: " + again.error().message()};
    if (sequence_json(*again) != written) return Verdict{true, "the record does not round-trip"};
    return Verdict{true, ""};
  });
}

Verdict check_frame_header_input(std::span<const std::uint8_t> bytes) {
  return guarded([&] {
    const Result<ImageHeader> header = parse_image_header(bytes);
    if (!header) {
      const std::string& what = header.error().what;
      if (what.empty() || what.find_first_of("\r\n") != std::string::npos)
        return Verdict{false, "malformed error: '" + what + "'"};
      return Verdict{false, ""};
    }
    if (header->width < 1 || header->height < 1) return Verdict{true, "accepted a header without pixels"};
    if (header->channels < 1 || header->bit_depth < 1) return Verdict{true, "accepted a header without channels"};
    return Verdict{true, ""};
  });
}

}  // namespace flythrough::fuzz

#include "app/arc_length_option.h"

#include "motion/arc_length_spec.h"

namespace flythrough {

Result<std::optional<ArcLengthSettings>> parse_arc_length_option(const std::string& text) {
  if (text.empty()) return std::optional<ArcLengthSettings>();
  Result<ArcLengthSettings> parsed = parse_arc_length_spec(text);
  if (!parsed) return fail("", "--arc-length", one_line(parsed.error().message()));
  return std::optional<ArcLengthSettings>(*parsed);
}

void apply_arc_length(PathSpec& spec, const std::optional<ArcLengthSettings>& arc_length) {
  if (arc_length) spec.arc_length = *arc_length;
}

}  // namespace flythrough

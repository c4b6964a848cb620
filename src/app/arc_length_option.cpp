#include "app/arc_length_option.h"

#include "motion/arc_length_spec.h"

#include <variant>

namespace flythrough {

Result<std::optional<ArcLengthSettings>> parse_arc_length_option(const std::string& text) {
  if (text.empty()) return std::optional<ArcLengthSettings>();
  auto parsed = parse_arc_length_spec(text);
  if (const auto* error = std::get_if<ArcLengthSpecError>(&parsed))
    return fail("", "--arc-length", one_line(error->message()));
  return std::optional<ArcLengthSettings>(std::get<ArcLengthSettings>(parsed));
}

void apply_arc_length(PathSpec& spec, const std::optional<ArcLengthSettings>& arc_length) {
  if (arc_length) spec.arc_length = *arc_length;
}

}  // namespace flythrough

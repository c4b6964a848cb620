#include "app/path_loading.h"

#include "app/arc_length_option.h"

#include "pathfile/path_file.h"

#include <iostream>

namespace flythrough {

namespace {

Result<CameraPath> build_path(Result<ParsedPath> result, const std::string& file,
                              const std::optional<ArcLengthSettings>& arc_length) {
  if (!result) return fail(result.error());
  auto& parsed = *result;
  apply_arc_length(parsed.spec, arc_length);
  for (const Warning& warning : parsed.warnings) std::cerr << "flythrough: warning: " << warning.message() << "\n";
  Result<CameraPath> path = CameraPath::build(parsed.spec);
  // The parser should have caught it; still a bad file, not a crash.
  if (!path) return fail(file, "(root)", path.error().what);
  return path;
}

}  // namespace

Result<CameraPath> load_camera_path(const std::string& file, const std::optional<ArcLengthSettings>& arc_length) {
  return build_path(load_path_file(file), file, arc_length);
}

Result<CameraPath> load_camera_path_text(std::string_view text, const std::string& name,
                                         const std::optional<ArcLengthSettings>& arc_length) {
  return build_path(parse_path(text, name), name, arc_length);
}

}  // namespace flythrough

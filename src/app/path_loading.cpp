#include "app/path_loading.h"

#include "pathfile/path_file.h"

#include <iostream>

namespace flythrough {

namespace {

Result<CameraPath> build_path(Result<ParsedPath> result, const std::string& file, const MotionSettings& settings) {
  if (!result) return fail(result.error());
  const auto& parsed = *result;
  for (const auto& warning : parsed.warnings) std::cerr << "flythrough: warning: " << warning << "\n";
  try {
    return CameraPath::build(parsed.spec, settings);
  } catch (const std::invalid_argument& e) {
    // The parser should have caught it; still a bad file, not a crash.
    return fail(file, "(root)", e.what());
  }
}

}  // namespace

Result<CameraPath> load_camera_path(const std::string& file, const MotionSettings& settings) {
  return build_path(load_path_file(file), file, settings);
}

Result<CameraPath> load_camera_path_text(std::string_view text, const std::string& name,
                                         const MotionSettings& settings) {
  return build_path(parse_path(text, name), name, settings);
}

}  // namespace flythrough

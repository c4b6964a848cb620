// Loads a path file into a CameraPath for a command: warnings go to stderr as found (`flythrough:
// warning: ...`); the error is returned for the command to print (`flythrough: FILE: WHERE: WHAT`).
//
//   auto path = load_camera_path("fly.path.json");
//   if (!path) { std::cerr << "flythrough: " << path.error().message() << "\n"; return kExitBadInput; }
#pragma once

#include "base/error.h"
#include "motion/arc_length_settings.h"
#include "motion/camera_path.h"

#include <optional>
#include <string>
#include <string_view>

namespace flythrough {

// arc_length, when given (--arc-length), replaces the file's "arc_length" choice.
Result<CameraPath> load_camera_path(const std::string& file,
                                    const std::optional<ArcLengthSettings>& arc_length = std::nullopt);

// The same for path text held in memory (the embedded default); `name` labels messages.
Result<CameraPath> load_camera_path_text(std::string_view text, const std::string& name,
                                         const std::optional<ArcLengthSettings>& arc_length = std::nullopt);

}  // namespace flythrough

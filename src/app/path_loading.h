// Loads a path file into a CameraPath for a command, reporting problems the CLI way: warnings and
// the error line on stderr (`flythrough: FILE: WHERE: WHAT`).
#pragma once

#include "motion/camera_path.h"

#include <optional>
#include <string>

namespace flythrough {

// nullopt after printing the error line: the caller exits with kExitBadInput.
std::optional<CameraPath> load_camera_path(const std::string& file, const MotionSettings& settings = {});

// The same for path text held in memory (the embedded default); `name` labels messages.
std::optional<CameraPath> load_camera_path_text(std::string_view text, const std::string& name,
                                                const MotionSettings& settings = {});

}  // namespace flythrough

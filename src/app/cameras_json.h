// cameras.json beside a render: the NeRF `transforms.json` layout, so a render is a dataset with
// poses. Intrinsics w, h, fl_x, fl_y, cx = w/2, cy = h/2, camera_angle_x (horizontal fov, radians)
// at the top, or in each frame when the fov is animated; per frame `file_path` and the 4x4
// camera-to-world `transform_matrix` (OpenGL convention, columns [right, up, -forward, position]).
// It lists every frame of the path at this fps and size and holds nothing run-specific, so runs
// that render different ranges into one folder write the same bytes.
#pragma once

#include "motion/camera_path.h"

#include <string>

namespace flythrough {

std::string frame_file_name(int frame, int frame_count);  // frame_00042.png (>= 5 digits)

std::string cameras_json(const CameraPath& path, double fps, int width, int height);

}  // namespace flythrough

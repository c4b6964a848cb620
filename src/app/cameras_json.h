// cameras.json beside a render: the NeRF `transforms.json` layout, so a render is a dataset with
// poses. Intrinsics w, h, fl_x, fl_y, cx = w/2, cy = h/2, camera_angle_x (horizontal fov, radians)
// at the top, or in each frame when the fov is animated; per frame `file_path` and the 4x4
// camera-to-world `transform_matrix` (OpenGL convention, columns [right, up, -forward, position]).
// It lists the frames of the render job (--frames, all frames when absent; never narrowed by
// --chunk), so every file_path in it exists once the job is done, and holds nothing run-specific,
// so every chunk of one job writes the same bytes.
//
//   std::string text = cameras_json(path, 30, 1280, 720, job_frames, grid_frames);
#pragma once

#include "motion/camera_path.h"

#include <span>
#include <string>

namespace flythrough {

std::string frame_file_name(int frame, int frame_count);  // frame_00042.png (>= 5 digits)

// `frames`: sorted frame numbers of the grid of `frame_count` frames (which sets the names' digits);
// each frame's time is computed as it is written (k / fps), nothing is sized by the grid.
std::string cameras_json(const CameraPath& path, double fps, int width, int height, std::span<const int> frames,
                         int frame_count);

}  // namespace flythrough

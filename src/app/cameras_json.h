// cameras.json beside a render: the NeRF `transforms.json` layout, so a render is a dataset with
// poses. Intrinsics w, h, fl_x, fl_y, cx = w/2, cy = h/2, camera_angle_x (horizontal fov, radians)
// at the top, or in each frame when the fov is animated; per frame `file_path` and the 4x4
// camera-to-world `transform_matrix` (OpenGL convention, columns [right, up, -forward, position])
// and the same camera in OpenCV's form, `"opencv": {"K", "R", "t"}` (world to camera, x right,
// y down, z forward; docs/dataset.md).
// It lists the frames of the render job (--frames, all frames when absent; never narrowed by
// --chunk), so every file_path in it exists once the job is done, and holds nothing run-specific,
// so every chunk of one job writes the same bytes.
//
//   std::string text = cameras_json(path, 30, 1280, 720, job_frames, grid_frames);
#pragma once

#include "app/frame_spec.h"
#include "app/output_spec.h"
#include "base/error.h"
#include "motion/camera_path.h"

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flythrough {

std::string frame_file_name(int frame, int frame_count);  // frame_00042.png (>= 5 digits)
// frame_00042 + suffix: ".jpg", ".depth.exr", ... (output_spec.h lists them)
std::string frame_file_name(int frame, int frame_count, std::string_view suffix);

// What a dataset render adds (output_spec.h, `--format`, `--passes`): each frame's files under
// their keys (color first: file_path), the depth PNG's fixed-point scale and the object id table.
// The default, PNG color alone, gives the file cameras.json has always been.
struct DatasetFields {
  std::vector<FrameFile> files{{"file_path", ".png"}};
  // > 0: depth PNGs hold round(depth / scale); written as "depth_unit_scale_factor" (nerfstudio's
  // name: meters per stored unit when the scene is in meters).
  double depth_scale = 0;
  // id pass: "object_ids": {"<id>": "<node name>"}, ids ascending.
  std::vector<std::pair<int, std::string>> object_ids;
  // semantic pass: "semantic_classes": {"<class id>": "<class name>"}, ids ascending from 1.
  std::vector<std::pair<int, std::string>> semantic_classes;
  // transforms_<split>.json (dataset_split.h): file_path "./frame_00042" without its extension, as
  // the NeRF-synthetic loaders want it (they append ".png"); no other file keys.
  bool blender = false;
};

// `frames`: sorted frame numbers of the grid of `frame_count` frames (which sets the names' digits);
// each frame's time is computed as it is written (k / fps), nothing is sized by the grid.
std::string cameras_json(const CameraPath& path, double fps, int width, int height, std::span<const int> frames,
                         int frame_count, const DatasetFields& dataset = {});
std::string cameras_json(const CameraPath& path, double fps, int width, int height, const FrameSet& frames,
                         int frame_count, const DatasetFields& dataset = {});

// One object of a frame as --annotations coco finds it in the id pass (coco_annotations.h): its id
// pass value, the visible pixels' bounds [x, y, w, h] (pixels, top left origin) and their count;
// with --visibility also its bounds and visible fraction drawn alone (w = 0: not measured).
struct ObjectBox {
  int id = 0;
  int x = 0, y = 0, w = 0, h = 0;
  long long pixels = 0;
  int alone_x = 0, alone_y = 0, alone_w = 0, alone_h = 0;
  long long alone_pixels = 0;  // > 0 with --visibility: pixels the object covers drawn alone
};

// `cameras_text` (a cameras.json this file wrote) with "objects" set in each frame `objects` has,
// printed as cameras_json prints, so a file without objects keeps its bytes. Fails on text that
// is not a cameras.json of `frame_count` frames (every frame's file_path is a frame file name).
Result<std::string> cameras_json_with_objects(std::string_view cameras_text,
                                              const std::map<int, std::vector<ObjectBox>>& objects, int frame_count);

// `export --to opencv`: per frame file_path, time and the OpenCV K, R, t alone, with w and h at the top.
std::string opencv_cameras_json(const CameraPath& path, double fps, int width, int height, const FrameSet& frames,
                                int frame_count);

}  // namespace flythrough

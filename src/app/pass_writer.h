// The dataset side of `render --format exr` and `--passes depth,distance,normal,...`: per frame, the
// outputs of render/pass_outputs.h become files beside the color frame, encoded on the FrameWriter's
// threads (output_spec.h names them):
//   color  frame_N.exr         RGBA half float, premultiplied linear light before tone mapping (exr)
//   depth  frame_N.depth.exr   channel Z, 32-bit float, scene units along the camera's forward axis;
//          frame_N.depth.png   16-bit gray, round(depth / depth_scale) (png, jpeg); 0: background
//   distance frame_N.distance.exr / .png: the same along each pixel centre's ray from the eye
//   normal_camera frame_N.normal_camera.exr / .png: the normal in the OpenGL camera's axes
//   normal frame_N.normal.exr  R, G, B 32-bit float world-space unit normal (exr);
//          frame_N.normal.png  8-bit RGB, round((n + 1) / 2 * 255) (png, jpeg); 0, 0, 0: background
//   mask   frame_N.mask.png    8-bit gray: 255 where the single-sample pass hit geometry, 0 elsewhere
//   id     frame_N.id.png      16-bit gray: glTF node index + 1, 0 background (cameras.json object_ids)
//   semantic frame_N.semantic.png 16-bit gray: the node's class id (--classes), 0 background or no class
//   objects frame_N.objects.json (--annotations coco): the id pass's objects, boxes and RLE masks
// Also the job-wide numbers cameras.json records: the depth PNG scale and the id table.
//
//   PassWriter passes(spec, out_dir, frame_count, depth_scale, writer);
//   PassFrame frame;  ...  target.read(frame);
//   if (Status s = passes.take(k, std::move(frame), camera); !s) return s;
#pragma once

#include "app/cameras_json.h"
#include "app/frame_spec.h"
#include "app/output_spec.h"

#include "base/error.h"
#include "image/frame_writer.h"
#include "motion/camera_path.h"
#include "render/camera_view.h"
#include "render/pass_outputs.h"
#include "scene/scene.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace flythrough {

// Scene units per step of a depth PNG for the job: the farthest any job frame's camera is from a
// corner of the scene's bounds, over 65535, so no depth of the job overflows 16 bits.
double depth_png_scale(const CameraPath& path, double fps, const FrameSet& frames, const Scene& scene);

// The id pass's table: (node index + 1, node name or "nodes[i]") of every node that places a mesh,
// ascending; nodes past index 65534 are left out (16-bit ids; their pixels read 65535).
std::vector<std::pair<int, std::string>> object_id_table(const Scene& scene);

class PassWriter {
 public:
  // `class_of`: the semantic pass's class of each id pass value (class_table.h), empty without it.
  PassWriter(OutputSpec spec, std::string out_dir, int frame_count, double depth_scale, FrameWriter& writer,
             std::vector<std::uint16_t> class_of = {});

  // Queues the files of frame `frame` (every one the spec asks for apart from a PNG/JPEG color).
  // `camera` is the frame's: distance and normal_camera are derived from the pass with it.
  // `alone`: --visibility's boxes of the frame's objects drawn alone (coco_annotations.h alone_box).
  [[nodiscard]] Status take(int frame, PassFrame&& pixels, const ViewCamera& camera, std::vector<ObjectBox> alone = {});

 private:
  OutputSpec spec_;
  std::string out_dir_;
  int frame_count_ = 0;
  double depth_scale_ = 0;
  FrameWriter& writer_;
  std::shared_ptr<const std::vector<std::uint16_t>> class_of_;  // shared by the frames' encoder tasks
};

}  // namespace flythrough

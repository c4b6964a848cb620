// What `render` writes per frame: the image format of the color frame (--format png|jpeg|exr, --quality
// for JPEG) and the dataset passes beside it (--passes color,depth,...,id,semantic), with
// each file's name shape (frame_00042.png, frame_00042.depth.exr, ...) and the key cameras.json names
// it under (nerfstudio's depth_file_path and mask_path, plus normal_file_path and id_file_path).
//
//   auto spec = flythrough::parse_output_spec({"exr", 90, "color,depth,id"}, /*transparent=*/false);
//   if (!spec) return exit_with(spec.error());            // "--passes: unknown pass \"dpeth\" ..."
//   for (const flythrough::FrameFile& f : frame_files(*spec)) name = frame_file_name(k, n, f.suffix);
#pragma once

#include "base/error.h"

#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

enum class ImageFormat { Png, Jpeg, Exr };

struct OutputSpec {
  ImageFormat format = ImageFormat::Png;
  int quality = 90;  // JPEG quality 1..100
  bool depth = false, distance = false, normal = false, normal_camera = false, mask = false, id = false,
       semantic = false;
  // --annotations coco: frame_N.objects.json per frame, joined into coco_instances.json (coco_annotations.h);
  // --visibility: each object also drawn alone, for its unoccluded box and visib_fract.
  bool coco = false, visibility = false;
  bool flow = false, backward_flow = false;  // optical flow, from the CPU-posed geometry (flow_pass.h)

  // The single-sample pass is drawn (distance and normal_camera are derived from it per frame).
  bool geometry() const { return depth || distance || normal || normal_camera || mask || id || semantic || coco; }
  bool any_flow() const { return flow || backward_flow; }
  // The default: PNG color alone, which is what `render` wrote before there were passes.
  bool color_png_only() const { return format == ImageFormat::Png && !geometry() && !any_flow(); }
  std::vector<std::string> pass_names() const;        // "color" first, as sequence.json records them
  std::string format_name() const;                    // "png", "jpeg", "exr"
  std::vector<std::string> annotation_names() const;  // {"coco"} or {}, as sequence.json records them
};

struct OutputOptions {
  std::string format = "png";
  int quality = 90;
  std::string passes = "color";
  std::string annotations;  // --annotations: "" or "coco"
  bool visibility = false;  // --visibility (needs --annotations coco)
};

// Checks the options (exit 2 material): unknown or repeated passes, a list without color, JPEG
// with a transparent background (JPEG has no alpha), an annotation format other than coco,
// --visibility without it. The error's `where` is the option.
Result<OutputSpec> parse_output_spec(const OutputOptions& options, bool transparent);

// One file written per frame: the cameras.json key and the name's suffix after frame_NNNNN.
struct FrameFile {
  std::string key;     // "file_path", "depth_file_path", "distance_file_path", "normal_file_path", ...
  std::string suffix;  // ".png", ".jpg", ".exr", ".depth.exr", ".depth.png", ".normal.exr", ...
};

// Color first, then the passes in the order above.
std::vector<FrameFile> frame_files(const OutputSpec& spec);

// Every suffix any spec writes: the shapes --clean and the stale-frame warning know.
const std::vector<std::string>& all_frame_suffixes();

}  // namespace flythrough

#include "app/output_spec.h"

#include <set>
#include <sstream>

namespace flythrough {

std::vector<std::string> OutputSpec::pass_names() const {
  std::vector<std::string> names{"color"};
  if (depth) names.push_back("depth");
  if (distance) names.push_back("distance");
  if (normal) names.push_back("normal");
  if (normal_camera) names.push_back("normal_camera");
  if (mask) names.push_back("mask");
  if (id) names.push_back("id");
  if (semantic) names.push_back("semantic");
  if (flow) names.push_back("flow");
  if (backward_flow) names.push_back("backward_flow");
  return names;
}

std::vector<std::string> OutputSpec::annotation_names() const {
  return coco ? std::vector<std::string>{"coco"} : std::vector<std::string>{};
}

std::string OutputSpec::format_name() const {
  return format == ImageFormat::Png ? "png" : format == ImageFormat::Jpeg ? "jpeg" : "exr";
}

namespace {

Status add_pass(OutputSpec& spec, const std::string& name, std::set<std::string>& seen) {
  if (!seen.insert(name).second) return fail("", "--passes", quoted(name) + " is listed twice");
  if (name == "color") return {};
  bool* flag = name == "depth"           ? &spec.depth
               : name == "distance"      ? &spec.distance
               : name == "normal"        ? &spec.normal
               : name == "normal_camera" ? &spec.normal_camera
               : name == "mask"          ? &spec.mask
               : name == "id"            ? &spec.id
               : name == "semantic"      ? &spec.semantic
               : name == "flow"          ? &spec.flow
               : name == "backward_flow" ? &spec.backward_flow
                                         : nullptr;
  if (flag == nullptr)
    return fail(
        "", "--passes",
        "unknown pass " + quoted(name) +
            " (the passes are color, depth, distance, normal, normal_camera, mask, id, semantic, flow, backward_flow)");
  *flag = true;
  return {};
}

}  // namespace

Result<OutputSpec> parse_output_spec(const OutputOptions& options, bool transparent) {
  OutputSpec spec;
  if (options.format == "png") spec.format = ImageFormat::Png;
  else if (options.format == "jpeg" || options.format == "jpg") spec.format = ImageFormat::Jpeg;
  else if (options.format == "exr") spec.format = ImageFormat::Exr;
  else return fail("", "--format", quoted(options.format) + " is not png, jpeg or exr");
  if (spec.format == ImageFormat::Jpeg && transparent)
    return fail("", "--format", "jpeg has no alpha channel; use png or exr with --background transparent");
  spec.quality = options.quality;
  std::set<std::string> seen;
  std::stringstream list(options.passes);
  for (std::string name; std::getline(list, name, ',');) {
    if (Status added = add_pass(spec, name, seen); !added) return fail(added.error());
  }
  if (options.passes.empty() || options.passes.back() == ',')
    return fail("", "--passes", "empty pass name in " + quoted(options.passes));
  if (seen.count("color") == 0)
    return fail("", "--passes", "color is required: each frame's file_path in cameras.json is its color image");
  if (!options.annotations.empty() && options.annotations != "coco")
    return fail("", "--annotations", quoted(options.annotations) + " is not an annotation format (the one is coco)");
  spec.coco = options.annotations == "coco";
  if (options.visibility && !spec.coco)
    return fail("", "--visibility", "visible fractions are part of the COCO annotations: add --annotations coco");
  spec.visibility = options.visibility;
  return spec;
}

std::vector<FrameFile> frame_files(const OutputSpec& spec) {
  const bool exr = spec.format == ImageFormat::Exr;
  std::vector<FrameFile> files{{"file_path", exr ? ".exr" : spec.format == ImageFormat::Jpeg ? ".jpg" : ".png"}};
  if (spec.depth) files.push_back({"depth_file_path", exr ? ".depth.exr" : ".depth.png"});
  if (spec.distance) files.push_back({"distance_file_path", exr ? ".distance.exr" : ".distance.png"});
  if (spec.normal) files.push_back({"normal_file_path", exr ? ".normal.exr" : ".normal.png"});
  if (spec.normal_camera)
    files.push_back({"normal_camera_file_path", exr ? ".normal_camera.exr" : ".normal_camera.png"});
  if (spec.mask) files.push_back({"mask_path", ".mask.png"});
  if (spec.id) files.push_back({"id_file_path", ".id.png"});
  if (spec.semantic) files.push_back({"semantic_file_path", ".semantic.png"});
  if (spec.coco) files.push_back({"objects_file_path", ".objects.json"});  // this frame's part of the COCO file
  // Flow: one EXR with its occluded channel, or KITTI's PNG and an occluded mask beside it.
  const auto add_flow = [&](const std::string& name) {
    files.push_back({name + "_file_path", exr ? "." + name + ".exr" : "." + name + ".png"});
    if (!exr) files.push_back({name + "_occluded_file_path", "." + name + "_occluded.png"});
  };
  if (spec.flow) add_flow("flow");
  if (spec.backward_flow) add_flow("backward_flow");
  return files;
}

const std::vector<std::string>& all_frame_suffixes() {
  // One name a line keeps the list readable as it grows.
  static const std::vector<std::string> suffixes{".png",
                                                 ".jpg",
                                                 ".exr",  // color
                                                 ".depth.exr",
                                                 ".depth.png",
                                                 ".distance.exr",
                                                 ".distance.png",  // depth, distance
                                                 ".normal.exr",
                                                 ".normal.png",
                                                 ".normal_camera.exr",
                                                 ".normal_camera.png",
                                                 ".mask.png",
                                                 ".id.png",
                                                 ".semantic.png",
                                                 ".objects.json",  // --annotations coco
                                                 ".flow.exr",
                                                 ".flow.png",
                                                 ".flow_occluded.png",
                                                 ".backward_flow.exr",
                                                 ".backward_flow.png",
                                                 ".backward_flow_occluded.png"};  // flow_pass.h
  return suffixes;
}

}  // namespace flythrough

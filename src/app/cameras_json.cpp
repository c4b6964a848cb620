#include "app/cameras_json.h"

#include "app/frame_files.h"
#include "app/sample_output.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {

std::string frame_file_name(int frame, int frame_count) { return frame_file_name(frame, frame_count, ".png"); }

std::string frame_file_name(int frame, int frame_count, std::string_view suffix) {
  const int digits = std::max(5, static_cast<int>(std::to_string(std::max(0, frame_count - 1)).size()));
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < digits) number.insert(0, size_t(digits) - number.size(), '0');
  return "frame_" + number + std::string(suffix);
}

namespace {

using Json = nlohmann::ordered_json;  // keys in the order written: the file reads top-down as before

void add_intrinsics(Json& out, double fov_deg, int width, int height) {
  const double fl_y = 0.5 * height / std::tan(0.5 * fov_deg * std::numbers::pi / 180);
  const double fl_x = fl_y;  // square pixels
  out["camera_angle_x"] = 2 * std::atan(0.5 * width / fl_x);
  out["fl_x"] = fl_x;
  out["fl_y"] = fl_y;
  out["cx"] = width / 2.0;
  out["cy"] = height / 2.0;
  out["w"] = width;
  out["h"] = height;
}

// The document is built with nlohmann-json but printed here, because dump() cannot give the bytes
// cameras.json has always had (and tests and users diff): dump(2) puts every matrix entry on a line
// of its own, and it prints doubles its own way (1.0 for 1, -0.0, scientific notation from other
// magnitudes) where the file has std::to_chars' shortest form with -0 as 0 (append_number). So:
// objects and arrays of containers one item a line, indented by two spaces a level; arrays of
// numbers on one line as "[a, b, c]" (an empty one as "[\n<indent>]"); strings through dump() for their escaping.
void write(std::string& out, const Json& value, const std::string& indent) {
  if (value.is_number_float()) return append_number(out, value.get<double>());
  if (!value.is_structured()) {
    out += value.dump();
    return;
  }
  const bool flat = value.is_array() && !value.empty() &&
                    std::none_of(value.begin(), value.end(), [](const Json& item) { return item.is_structured(); });
  if (flat) {
    out += '[';
    for (size_t i = 0; i < value.size(); ++i) {
      if (i) out += ", ";
      write(out, value[i], indent);
    }
    out += ']';
    return;
  }
  const std::string inner = indent + "  ";
  out += value.is_object() ? "{\n" : "[\n";
  size_t left = value.size();
  for (auto item = value.begin(); item != value.end(); ++item) {
    out += inner;
    if (value.is_object()) out += Json(item.key()).dump() + ": ";
    write(out, item.value(), inner);
    out += --left > 0 ? ",\n" : "\n";
  }
  out += indent;
  out += value.is_object() ? '}' : ']';
}

// OpenCV's form of the same camera: K (pixel centres at +0.5, so the principal point is w/2, h/2)
// and the world-to-camera R, t with axes x right, y down, z forward: x_pixel ~ K (R X + t).
Json opencv_camera(const CameraSample& c, int width, int height) {
  const double fl_y = 0.5 * height / std::tan(0.5 * c.fov_deg * std::numbers::pi / 180);
  const dvec3 x = c.frame.right(), y = -c.frame.up, z = c.frame.forward;
  const dvec3 t = -dvec3(glm::dot(x, c.position), glm::dot(y, c.position), glm::dot(z, c.position));
  Json out = Json::object();
  out["K"] = Json::array(
      {Json::array({fl_y, 0.0, width / 2.0}), Json::array({0.0, fl_y, height / 2.0}), Json::array({0.0, 0.0, 1.0})});
  out["R"] = Json::array({Json::array({x.x, x.y, x.z}), Json::array({y.x, y.y, y.z}), Json::array({z.x, z.y, z.z})});
  out["t"] = Json::array({t.x, t.y, t.z});
  return out;
}

void add_dataset_fields(Json& document, const DatasetFields& dataset) {
  if (dataset.depth_scale > 0) document["depth_unit_scale_factor"] = dataset.depth_scale;
  if (!dataset.object_ids.empty()) {
    Json& ids = document["object_ids"] = Json::object();
    for (const auto& [id, name] : dataset.object_ids) ids[std::to_string(id)] = name;
  }
  if (!dataset.semantic_classes.empty()) {
    Json& classes = document["semantic_classes"] = Json::object();
    for (const auto& [id, name] : dataset.semantic_classes) classes[std::to_string(id)] = name;
  }
}

// The frames' document, for any range of frame numbers (a list, a FrameSet).
template <class Frames>
std::string frames_json(const CameraPath& path, double fps, int width, int height, const Frames& selected, int count,
                        const DatasetFields& dataset) {
  const bool animated_fov = !path.spec().fov_keys.empty();
  Json document = Json::object();
  if (!animated_fov) add_intrinsics(document, path.spec().fov, width, height);
  add_dataset_fields(document, dataset);
  Json& frames = document["frames"] = Json::array();
  for (const int k : selected) {
    const CameraSample c = path.at(k / fps);
    const dvec3 right = c.frame.right(), up = c.frame.up, back = -c.frame.forward;
    Json frame = Json::object();
    if (dataset.blender) frame["file_path"] = "./" + frame_file_name(k, count, "");
    for (const FrameFile& file : dataset.files)
      if (!dataset.blender) frame[file.key] = frame_file_name(k, count, file.suffix);
    if (animated_fov) add_intrinsics(frame, c.fov_deg, width, height);
    frame["time"] = c.t;
    frame["transform_matrix"] = Json::array(
        {Json::array({right.x, up.x, back.x, c.position.x}), Json::array({right.y, up.y, back.y, c.position.y}),
         Json::array({right.z, up.z, back.z, c.position.z}), Json::array({0.0, 0.0, 0.0, 1.0})});
    frame["opencv"] = opencv_camera(c, width, height);
    frames.push_back(std::move(frame));
  }
  std::string out;
  write(out, document, "");
  out += '\n';
  return out;
}

Json object_json(const ObjectBox& box) {
  Json out = Json::object();
  out["id"] = box.id;
  out["bbox"] = Json::array({box.x, box.y, box.w, box.h});
  out["pixels"] = box.pixels;
  if (box.alone_pixels > 0) {
    out["bbox_unoccluded"] = Json::array({box.alone_x, box.alone_y, box.alone_w, box.alone_h});
    out["pixels_unoccluded"] = box.alone_pixels;
    out["visib_fract"] = double(box.pixels) / double(box.alone_pixels);
  }
  return out;
}

}  // namespace

Result<std::string> cameras_json_with_objects(std::string_view cameras_text,
                                              const std::map<int, std::vector<ObjectBox>>& objects, int frame_count) {
  Json document = Json::parse(cameras_text, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded() || !document.is_object() || !document.contains("frames") ||
      !document["frames"].is_array())
    return fail("", "(root)", "not a cameras.json (no frames list)");
  for (Json& frame : document["frames"]) {
    const Json* name = frame.is_object() && frame.contains("file_path") ? &frame["file_path"] : nullptr;
    const auto k = name && name->is_string() ? frame_index(name->get<std::string>(), frame_count) : std::nullopt;
    if (!k) return fail("", "/frames", "a frame without a frame file_path");
    frame.erase("objects");
    const auto found = objects.find(int(*k));
    if (found == objects.end()) continue;
    Json& list = frame["objects"] = Json::array();
    for (const ObjectBox& box : found->second) list.push_back(object_json(box));
  }
  std::string out;
  write(out, document, "");
  out += '\n';
  return out;
}

std::string opencv_cameras_json(const CameraPath& path, double fps, int width, int height, const FrameSet& frames,
                                int count) {
  Json document = Json::object();
  document["w"] = width;
  document["h"] = height;
  Json& list = document["frames"] = Json::array();
  for (const int k : frames) {
    const CameraSample c = path.at(k / fps);
    Json frame = Json::object();
    frame["file_path"] = frame_file_name(k, count);
    frame["time"] = c.t;
    const Json camera = opencv_camera(c, width, height);
    for (auto item = camera.begin(); item != camera.end(); ++item) frame[item.key()] = item.value();
    list.push_back(std::move(frame));
  }
  std::string out;
  write(out, document, "");
  out += '\n';
  return out;
}

std::string cameras_json(const CameraPath& path, double fps, int width, int height, std::span<const int> frames,
                         int count, const DatasetFields& dataset) {
  return frames_json(path, fps, width, height, frames, count, dataset);
}

std::string cameras_json(const CameraPath& path, double fps, int width, int height, const FrameSet& frames, int count,
                         const DatasetFields& dataset) {
  return frames_json(path, fps, width, height, frames, count, dataset);
}

}  // namespace flythrough

#include "app/pass_writer.h"

#include "app/cameras_json.h"
#include "app/coco_annotations.h"

#include "image/atomic_file.h"

#include "image/exr_io.h"
#include "image/float_image.h"
#include "image/png_gray.h"
#include "image/png_io.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

namespace flythrough {

double depth_png_scale(const CameraPath& path, double fps, const FrameSet& frames, const Scene& scene) {
  if (scene.bounds.empty()) return 1e-3;
  double farthest = 0;
  for (const int k : frames) {
    const glm::dvec3 eye = path.at(k / fps).position;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p{(corner & 1) ? scene.bounds.max.x : scene.bounds.min.x,
                         (corner & 2) ? scene.bounds.max.y : scene.bounds.min.y,
                         (corner & 4) ? scene.bounds.max.z : scene.bounds.min.z};
      farthest = std::max(farthest, glm::length(p - eye));
    }
  }
  return farthest > 0 ? farthest / 65535.0 : 1e-3;
}

std::vector<std::pair<int, std::string>> object_id_table(const Scene& scene) {
  std::map<int, std::string> ids;
  for (const DrawInstance& d : scene.draws) {
    if (d.node < 0 || d.node > 65534) continue;
    ids.emplace(d.node + 1, d.node_name.empty() ? "nodes[" + std::to_string(d.node) + "]" : d.node_name);
  }
  return {ids.begin(), ids.end()};
}

namespace {

using Frame = std::shared_ptr<const PassFrame>;

// `normals`: 3 or more channels, x, y, z first (the pass's normal_depth or camera_normals_of).
Status write_normal_png(const std::string& file, const PassFrame& f, const FloatImage& normals) {
  Image rgb = make_image(normals.width, normals.height, 3);
  const std::size_t stride = std::size_t(normals.channels);
  for (std::size_t i = 0; i < std::size_t(normals.width) * std::size_t(normals.height); ++i) {
    if (f.object.pixels[i] <= 0) continue;  // background stays 0, 0, 0
    for (std::size_t c = 0; c < 3; ++c)
      rgb.pixels[i * 3 + c] =
          std::uint8_t(std::clamp(std::lround((normals.pixels[i * stride + c] + 1) * 127.5f), 0l, 255l));
  }
  return write_png(file, rgb);
}

// Distance along each pixel centre's ray from the eye: depth (eye-space -z) times the length of
// the ray direction (x_ndc tan(fov_x / 2), y_ndc tan(fov_y / 2), -1). Background stays 0.
FloatImage distance_of(const PassFrame& f, const ViewCamera& camera) {
  const FloatImage& nd = f.normal_depth;
  FloatImage out = make_float_image(nd.width, nd.height, 1);
  const double tan_y = std::tan(0.5 * glm::radians(camera.fov_y_deg)), tan_x = tan_y * nd.width / nd.height;
  for (int y = 0; y < nd.height; ++y) {
    const double dy = (1 - 2 * (y + 0.5) / nd.height) * tan_y;  // row 0 is the top of the image
    for (int x = 0; x < nd.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(nd.width) + std::size_t(x);
      const double dx = (2 * (x + 0.5) / nd.width - 1) * tan_x;
      out.pixels[i] = float(nd.pixels[i * 4 + 3] * std::sqrt(dx * dx + dy * dy + 1));
    }
  }
  return out;
}

// World normals in the OpenGL camera's axes (x right, y up, z towards the viewer); background 0.
FloatImage camera_normals_of(const PassFrame& f, const ViewCamera& camera) {
  const FloatImage& nd = f.normal_depth;
  FloatImage out = make_float_image(nd.width, nd.height, 3);
  const glm::dvec3 back = -glm::normalize(camera.forward);
  const glm::dvec3 right = glm::normalize(glm::cross(camera.up, back)), up = glm::cross(back, right);
  for (std::size_t i = 0; i < std::size_t(nd.width) * std::size_t(nd.height); ++i) {
    const glm::dvec3 n{nd.pixels[i * 4], nd.pixels[i * 4 + 1], nd.pixels[i * 4 + 2]};
    out.pixels[i * 3] = float(glm::dot(n, right));
    out.pixels[i * 3 + 1] = float(glm::dot(n, up));
    out.pixels[i * 3 + 2] = float(glm::dot(n, back));
  }
  return out;
}

Status write_scaled_png(const std::string& file, const FloatImage& values, double scale) {
  std::vector<std::uint16_t> stored(values.pixels.size());
  for (std::size_t i = 0; i < stored.size(); ++i)
    stored[i] = std::uint16_t(std::clamp(std::lround(values.pixels[i] / scale), 0l, 65535l));
  return write_png_gray16(file, values.width, values.height, stored);
}

Status write_mask_or_id(const std::string& file, const PassFrame& f, bool id) {
  const FloatImage& o = f.object;
  std::vector<std::uint16_t> ids(o.pixels.size());
  std::vector<std::uint8_t> mask(o.pixels.size());
  for (std::size_t i = 0; i < o.pixels.size(); ++i) {
    ids[i] = std::uint16_t(std::clamp(o.pixels[i], 0.0f, 65535.0f));
    mask[i] = o.pixels[i] > 0 ? 255 : 0;
  }
  return id ? write_png_gray16(file, o.width, o.height, ids) : write_png_gray8(file, o.width, o.height, mask);
}

// Each pixel's class: the id pass value through the class table (ids it does not list are 0).
Status write_semantic(const std::string& file, const PassFrame& f, const std::vector<std::uint16_t>& class_of) {
  const FloatImage& o = f.object;
  std::vector<std::uint16_t> classes(o.pixels.size());
  for (std::size_t i = 0; i < o.pixels.size(); ++i) {
    const std::size_t id = std::size_t(std::clamp(o.pixels[i], 0.0f, 65535.0f));
    classes[i] = id < class_of.size() ? class_of[id] : 0;
  }
  return write_png_gray16(file, o.width, o.height, classes);
}

}  // namespace

PassWriter::PassWriter(OutputSpec spec, std::string out_dir, int frame_count, double depth_scale, FrameWriter& writer,
                       std::vector<std::uint16_t> class_of)
    : spec_(spec),
      out_dir_(std::move(out_dir)),
      frame_count_(frame_count),
      depth_scale_(depth_scale),
      writer_(writer),
      class_of_(std::make_shared<const std::vector<std::uint16_t>>(std::move(class_of))) {}

Status PassWriter::take(int frame, PassFrame&& pixels, const ViewCamera& camera, std::vector<ObjectBox> alone) {
  const Frame f = std::make_shared<const PassFrame>(std::move(pixels));
  const bool exr = spec_.format == ImageFormat::Exr;
  const double scale = depth_scale_;
  for (const FrameFile& file : frame_files(spec_)) {
    const std::string path =
        (std::filesystem::path(out_dir_) / frame_file_name(frame, frame_count_, file.suffix)).string();
    std::function<Status()> write;
    if (file.key == "file_path" && exr) {
      write = [path, f] { return write_exr(path, f->color, {"R", "G", "B", "A"}, ExrPixel::Half); };
    } else if (file.key == "depth_file_path") {
      write = exr ? std::function<Status()>([path, f] {
        return write_exr(path, float_channels(f->normal_depth, 3, 1), {"Z"}, ExrPixel::Float);
      })
                  : [path, f, scale] { return write_scaled_png(path, float_channels(f->normal_depth, 3, 1), scale); };
    } else if (file.key == "normal_file_path") {
      write = exr ? std::function<Status()>([path, f] {
        return write_exr(path, float_channels(f->normal_depth, 0, 3), {"R", "G", "B"}, ExrPixel::Float);
      })
                  : [path, f] { return write_normal_png(path, *f, f->normal_depth); };
    } else if (file.key == "distance_file_path") {
      write = exr ? std::function<Status()>(
                        [path, f, camera] { return write_exr(path, distance_of(*f, camera), {"Z"}, ExrPixel::Float); })
                  : [path, f, camera, scale] { return write_scaled_png(path, distance_of(*f, camera), scale); };
    } else if (file.key == "normal_camera_file_path") {
      write = exr ? std::function<Status()>([path, f, camera] {
        return write_exr(path, camera_normals_of(*f, camera), {"R", "G", "B"}, ExrPixel::Float);
      })
                  : [path, f, camera] { return write_normal_png(path, *f, camera_normals_of(*f, camera)); };
    } else if (file.key == "mask_path" || file.key == "id_file_path") {
      const bool id = file.key == "id_file_path";
      write = [path, f, id] { return write_mask_or_id(path, *f, id); };
    } else if (file.key == "semantic_file_path") {
      write = [path, f, classes = class_of_] { return write_semantic(path, *f, *classes); };
    } else if (file.key == "objects_file_path") {
      write = [path, f, classes = class_of_, alone] {
        const FloatImage& ids = f->object;
        std::vector<FrameObject> objects = find_frame_objects(ids, *classes);
        add_alone_boxes(objects, alone);
        return write_file_atomically(path, frame_objects_json(ids.width, ids.height, objects));
      };
    } else {
      continue;  // a PNG or JPEG color frame comes from the color sink
    }
    if (Status queued = writer_.submit_task(path, std::move(write)); !queued) return queued;
  }
  return {};
}

}  // namespace flythrough

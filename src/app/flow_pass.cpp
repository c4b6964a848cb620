#include "app/flow_pass.h"

#include "app/cameras_json.h"

#include "image/exr_io.h"
#include "image/float_image.h"
#include "image/png_gray.h"
#include "render/camera_view.h"
#include "render/frame_view.h"
#include "scene/animate.h"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

namespace flythrough {

std::optional<int> next_frame_in(const FrameSet& set, int frame) {
  for (const FrameRun& run : set.runs()) {
    if (frame < run.first) return int(run.first);
    if (frame < run.last) return int(run.first + ((frame - run.first) / run.step + 1) * run.step);
  }
  return std::nullopt;
}

std::optional<int> previous_frame_in(const FrameSet& set, int frame) {
  for (auto run = set.runs().rbegin(); run != set.runs().rend(); ++run) {
    if (frame > run->last) return int(run->last);
    if (frame > run->first) return int(run->first + ((frame - run->first - 1) / run->step) * run->step);
  }
  return std::nullopt;
}

std::uint16_t kitti_flow_value(float v) {
  const double stored = std::round(double(v) * 64.0 + 32768.0);
  return std::uint16_t(std::clamp(std::isfinite(stored) ? stored : 32768.0, 0.0, 65535.0));
}

FlowPasses::FlowPasses(const LoadedInputs& inputs, const FrameSet& job, OutputSpec spec, std::string out_dir,
                       int frame_count, int width, int height)
    : inputs_(inputs),
      job_(job),
      spec_(spec),
      out_dir_(std::move(out_dir)),
      frame_count_(frame_count),
      width_(width),
      height_(height),
      animated_(!inputs.animation.empty() && scene_moves(inputs.scene)) {}

Result<std::shared_ptr<const PosedSurfaces>> FlowPasses::surfaces_at(int frame) {
  const int key = animated_ ? frame : 0;  // a static scene has one pose for every frame
  if (auto found = posed_.find(key); found != posed_.end()) return found->second;
  std::optional<ScenePose> pose;
  if (animated_) pose = evaluate_pose(inputs_.scene, inputs_.animation, frame / inputs_.fps);
  auto posed = posed_surfaces(inputs_.scene, pose ? &*pose : nullptr);
  if (!posed) return fail(posed.error());
  // Frames come in order: keep the three around the current one (previous, this, next).
  while (posed_.size() >= 3) posed_.erase(posed_.begin());
  posed_.emplace(key, *posed);
  return *posed;
}

FlowCamera FlowPasses::camera_at(int frame) const {
  const ViewCamera view = frame_view(inputs_.path.at(frame / inputs_.fps));
  const glm::dmat4 m = view_matrix(view);  // rows 0, 1, 2: right, up, back in world space
  FlowCamera c;
  c.eye = view.position;
  c.right = {m[0][0], m[1][0], m[2][0]};
  c.up = {m[0][1], m[1][1], m[2][1]};
  c.back = {m[0][2], m[1][2], m[2][2]};
  c.tan_half_fov_y = std::tan(0.5 * glm::radians(view.fov_y_deg));
  c.width = width_;
  c.height = height_;
  // The renderer's near plane (render/scene_pass.cpp, 24-bit depth): nothing nearer is drawn.
  c.near_plane = clip_planes(inputs_.scene.bounds, view).near_plane;
  return c;
}

namespace {

// One frame's flow, computed once by whichever of its file tasks runs first (call_once blocks the other).
struct LazyFlow {
  std::shared_ptr<const PosedSurfaces> here, there;
  FlowCamera from, to;
  bool none = false;  // no frame to flow to: zero, invalid
  std::once_flag once;
  FlowField field;
  const FlowField& get() {
    std::call_once(once, [this] {
      field = none ? empty_flow(from.width, from.height) : surface_flow(*here, from, *there, to);
      here.reset();  // the posed scene may go as soon as its frames are done
      there.reset();
    });
    return field;
  }
};

Status write_flow_exr(const std::string& path, const FlowField& f) {
  FloatImage image = make_float_image(f.width, f.height, 4);
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    image.pixels[i * 4] = f.x[i];
    image.pixels[i * 4 + 1] = f.y[i];
    image.pixels[i * 4 + 2] = float(f.occluded[i]);
    image.pixels[i * 4 + 3] = float(f.valid[i]);
  }
  return write_exr(path, image, {"X", "Y", "occluded", "valid"}, ExrPixel::Float);
}

Status write_flow_kitti(const std::string& path, const FlowField& f) {
  std::vector<std::uint16_t> rgb(f.x.size() * 3);
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    rgb[i * 3] = kitti_flow_value(f.x[i]);
    rgb[i * 3 + 1] = kitti_flow_value(f.y[i]);
    rgb[i * 3 + 2] = f.valid[i];
  }
  return write_png_rgb16(path, f.width, f.height, rgb);
}

Status write_occluded_png(const std::string& path, const FlowField& f) {
  std::vector<std::uint8_t> mask(f.occluded.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = f.occluded[i] ? 255 : 0;
  return write_png_gray8(path, f.width, f.height, mask);
}

}  // namespace

Status FlowPasses::queue(int frame, std::optional<int> other, bool backward, FrameWriter& writer) {
  auto flow = std::make_shared<LazyFlow>();
  flow->from = camera_at(frame);
  flow->none = !other;
  if (other) {
    auto here = surfaces_at(frame);
    if (!here) return fail(here.error());
    auto there = surfaces_at(*other);
    if (!there) return fail(there.error());
    flow->here = *here;
    flow->there = *there;
    flow->to = camera_at(*other);
  }
  const std::string key = backward ? "backward_flow" : "flow";
  for (const FrameFile& file : frame_files(spec_)) {
    if (file.key != key + "_file_path" && file.key != key + "_occluded_file_path") continue;
    const std::string path =
        (std::filesystem::path(out_dir_) / frame_file_name(frame, frame_count_, file.suffix)).string();
    const bool occluded = file.key == key + "_occluded_file_path", exr = spec_.format == ImageFormat::Exr;
    std::function<Status()> write = [path, flow, occluded, exr] {
      const FlowField& f = flow->get();
      return occluded ? write_occluded_png(path, f) : exr ? write_flow_exr(path, f) : write_flow_kitti(path, f);
    };
    if (Status queued = writer.submit_task(path, std::move(write)); !queued) return queued;
  }
  return {};
}

Status FlowPasses::take(int frame, FrameWriter& writer) {
  if (spec_.flow)
    if (Status s = queue(frame, next_frame_in(job_, frame), false, writer); !s) return s;
  if (spec_.backward_flow)
    if (Status s = queue(frame, previous_frame_in(job_, frame), true, writer); !s) return s;
  return {};
}

}  // namespace flythrough

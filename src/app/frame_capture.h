// One frame into memory instead of files: the library entry point of the Python module (python/,
// docs/python.md). It resolves the CLI's own camera and render options (camera_options.h: --size,
// --samples, --background, the lighting options, --exposure, --shadows) with the CLI's checks and
// messages, and draws exactly as `render` does: the color is the bytes `render` writes to its PNG
// (png_frame_sink.h's to_output_image of the same readback), the geometry passes are the floats its
// EXR passes hold (pass_outputs.h). It owns its GL context, so captures are independent objects
// (no global state); one capture is used by one thread at a time (the caller locks).
//
//   auto arguments = parse_camera_options({"--size", "640x360", "--environment", "none"});  // CLI11, as `render`
//   auto capture = FrameCapture::create(scene, *arguments, "osmesa");   // error: CaptureError::exit_code 2 or 1
//   CapturedFrame frame;
//   Status drawn = (*capture)->draw({.camera = frame_view(path.at(t)), .geometry = true}, frame);
//   // frame.color: RGB8 (RGBA8 with a transparent background), frame.depth: eye-space z, 0 background
#pragma once

#include "app/camera_options.h"
#include "base/error.h"
#include "image/float_image.h"
#include "image/image.h"
#include "render/camera_view.h"
#include "scene/pose.h"
#include "scene/scene.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace flythrough {

// An error with the exit code the CLI gives it: 2 for bad input (options, files), 1 for runtime (GL).
struct CaptureError {
  Error error;
  int exit_code = 2;
};

// `render`'s camera and image options (add_camera_options) parsed from `options` by CLI11 as the CLI
// parses them: the same checks, and on failure the CLI's line without "flythrough: " (what + exit 2).
tl::expected<CameraArguments, CaptureError> parse_camera_options(const std::vector<std::string>& options);

// The help of those options as `flythrough render --help` prints them (for the Python docstrings).
std::string camera_options_help();

// What one draw asks for. `pose`: the scene posed at the frame's time (animate.h), or null for the
// pose the renderer has (the bind pose until a pose is given).
struct CaptureRequest {
  ViewCamera camera;
  const ScenePose* pose = nullptr;
  bool color = true;      // tone-mapped display color (the PNG's bytes)
  bool linear = false;    // premultiplied linear RGBA before tone mapping (the EXR color's values, as float)
  bool geometry = false;  // depth, world normal, object id (and so the mask)
};

struct CapturedFrame {
  Image color;                    // RGB8, or RGBA8 straight alpha with a transparent background
  FloatImage linear;              // 4 channels
  FloatImage depth;               // 1 channel: eye-space depth along the forward axis, scene units; 0 background
  FloatImage normal;              // 3 channels: world-space unit normal; 0 background
  std::vector<std::uint16_t> id;  // glTF node index + 1; 0 background
};

class FrameCapture {
 public:
  // Checks `arguments` as `render` does (its positional inputs, --camera and --fps are not used here)
  // and makes the GL context, renderer and target on `backend` ("osmesa" or "egl").
  static tl::expected<std::unique_ptr<FrameCapture>, CaptureError> create(std::shared_ptr<const Scene> scene,
                                                                          const CameraArguments& arguments,
                                                                          const std::string& backend);
  ~FrameCapture();
  FrameCapture(const FrameCapture&) = delete;
  FrameCapture& operator=(const FrameCapture&) = delete;

  int width() const;
  int height() const;
  int samples() const;  // MSAA samples the target got
  bool transparent() const;
  std::string renderer_string();  // "llvmpipe (LLVM 15.0.6, 256 bits) via osmesa"

  // Draws what `request` asks for into `out` (its fields not asked for are left empty). Makes the
  // context current on the calling thread and releases it after, so the next call may be on another.
  Status draw(const CaptureRequest& request, CapturedFrame& out);

 private:
  struct Parts;
  explicit FrameCapture(std::unique_ptr<Parts> parts);
  Status draw_current(const CaptureRequest& request, CapturedFrame& out);
  std::unique_ptr<Parts> parts_;
};

}  // namespace flythrough

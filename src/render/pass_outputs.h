// The dataset outputs of a frame beside its color image (`render --format exr --passes ...`): the
// color in linear light before tone mapping (RGBA16F, MSAA like the color frame, premultiplied), and
// the geometry passes: world-space unit normal after normal mapping, depth along the camera's
// forward axis in scene units, and an object id (the glTF node index + 1; 0 is the background,
// where normal and depth are 0 too). The geometry passes are ONE single-sample draw of the scene
// (shaders/passes.frag with pbr.vert, same view and projection as the color frame), so an edge
// pixel holds the values of the one surface under its center, never a blend of two; the mask
// (coverage) is where that draw hit geometry. Reads are synchronous (glReadPixels into memory).
//
//   auto target = flythrough::PassTarget::create(ctx, {.width = 640, .height = 360, .samples = 4,
//                                                      .linear_color = false, .geometry = true});
//   if (!target) return fail(target.error());
//   flythrough::PassFrame frame;
//   if (auto s = target->draw(renderer, camera); !s) return s;   // the same camera as the color frame
//   if (auto s = target->read(frame); !s) return s;
//   float depth_at_center = frame.normal_depth.pixels[(y * w + x) * 4 + 3];
//
// Lifetime: like every GL object, destroy it before its context.
#pragma once

#include "base/error.h"
#include "image/float_image.h"
#include "render/camera_view.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"

#include <glm/vec3.hpp>

namespace flythrough {

class SceneRenderer;

// The linear value of an sRGB-encoded background color (what linear output clears to).
glm::vec3 linear_background(glm::vec3 srgb);

struct PassTargetDesc {
  int width = 0, height = 0;  // the color frame's size
  int samples = 0;            // MSAA samples of the linear color (the color frame's); 0 or 1: none
  bool linear_color = false;  // draw the linear color (the renderer needs RendererOptions::linear_output)
  bool geometry = false;      // draw the normal, depth and id passes
};

// One frame's outputs, top row first.
struct PassFrame {
  FloatImage color;         // 4 channels RGBA, premultiplied linear light (desc.linear_color)
  FloatImage normal_depth;  // 4 channels: world normal xyz, depth (desc.geometry)
  FloatImage object;        // 1 channel: node index + 1, an exact integer in a float (desc.geometry)
};

class PassTarget {
 public:
  // Builds the framebuffers; fails naming the size, the GL error or the incomplete framebuffer.
  static Result<PassTarget> create(GlContext& context, const PassTargetDesc& desc);

  const PassTargetDesc& desc() const { return desc_; }
  int samples() const { return samples_; }

  // Draws what desc() asks for with `renderer` (made on the same context) from `camera`.
  [[nodiscard]] Status draw(SceneRenderer& renderer, const ViewCamera& camera);
  // Reads the last draw into `frame` (its images resized as needed).
  [[nodiscard]] Status read(PassFrame& frame);
  // The id pass of glTF node `node` drawn alone (no other draw occludes it), read into `object`:
  // --visibility's extra draw per object. Call after read(): it overwrites the geometry passes.
  [[nodiscard]] Status draw_node_alone(SceneRenderer& renderer, const ViewCamera& camera, int node, FloatImage& object);

 private:
  PassTarget() = default;
  Status create_color();
  Status create_geometry();

  GlContext* context_ = nullptr;
  PassTargetDesc desc_;
  int samples_ = 1;
  GlFramebuffer color_fbo_;  // drawn into: multisampled when samples_ > 1
  GlRenderbuffer color_rb_, color_depth_rb_;
  GlFramebuffer resolved_fbo_;  // samples_ > 1: the resolve target
  GlRenderbuffer resolved_rb_;
  GlFramebuffer geometry_fbo_;
  GlRenderbuffer normal_depth_rb_, object_rb_, geometry_depth_rb_;
};

}  // namespace flythrough

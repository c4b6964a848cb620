#include "render/frame_view.h"

namespace flythrough {

ViewCamera frame_view(const CameraSample& camera) {
  return ViewCamera{camera.position, camera.frame.forward, camera.frame.up, camera.fov_deg};
}

RenderTargetDesc frame_target(int width, int height, int samples) {
  return RenderTargetDesc{width, height, samples, DepthFormat::Depth24, 2};
}

}  // namespace flythrough

// ScreenProjector: world points to window pixels for the overlay and for picking, with the renderer's
// own camera math (render/camera_view.h view_matrix and the perspective of projection_matrix), so
// the path drawn over the scene lines up with it exactly. Pixels: x right, y down, (0, 0) the top-left
// corner of the framebuffer, pixel centers at +0.5. Pure math, no GL.
//
//   ScreenProjector projector(camera, 1280, 720);
//   if (auto pixel = projector.project(knot)) canvas.square(*pixel, 4, white);
//   Ray ray = projector.pixel_ray(mouse);             // for dragging in a plane
//   auto hit = intersect_plane(ray, knot, camera.forward);
#pragma once

#include "render/camera_view.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <span>

namespace flythrough {

struct Ray {
  glm::dvec3 origin{0};
  glm::dvec3 direction{0, 0, -1};  // unit
};

class ScreenProjector {
 public:
  // `near_plane` (> 0, eye distance) is where lines are cut: the overlay has no far plane.
  ScreenProjector(const ViewCamera& camera, double width, double height, double near_plane = 1e-3);

  double width() const { return width_; }
  double height() const { return height_; }
  const ViewCamera& camera() const { return camera_; }

  glm::dvec3 to_eye(const glm::dvec3& world) const;
  // Pixel of an eye-space point in front of the camera (z < 0).
  glm::dvec2 eye_to_pixel(const glm::dvec3& eye) const;
  // nullopt when the point is behind the near plane.
  std::optional<glm::dvec2> project(const glm::dvec3& world) const;
  // The segment's part in front of the near plane, in pixels; false when none of it is.
  bool clip_segment(const glm::dvec3& a, const glm::dvec3& b, glm::dvec2* pixel_a, glm::dvec2* pixel_b) const;
  // The ray from the eye through a pixel position.
  Ray pixel_ray(const glm::dvec2& pixel) const;

 private:
  ViewCamera camera_;
  glm::dmat4 view_;
  double width_, height_, near_;
  double focal_;  // 1 / tan(fov_y / 2)
};

// Where the ray meets the plane through `point` with normal `normal`; nullopt when it is parallel
// to it or the plane lies behind the origin.
std::optional<glm::dvec3> intersect_plane(const Ray& ray, const glm::dvec3& point, const glm::dvec3& normal);

// Index of the point whose projection is nearest to `pixel`, if within `radius` pixels. Ties go to
// the point nearer the camera.
std::optional<size_t> nearest_on_screen(std::span<const glm::dvec3> points, const ScreenProjector& projector,
                                        const glm::dvec2& pixel, double radius);

}  // namespace flythrough

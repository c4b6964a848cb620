#include "viewer/screen_projection.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace flythrough {

ScreenProjector::ScreenProjector(const ViewCamera& camera, double width, double height, double near_plane)
    : camera_(camera),
      view_(view_matrix(camera)),
      width_(width),
      height_(height),
      near_(near_plane > 0 ? near_plane : 1e-3),
      focal_(1.0 / std::tan(camera.fov_y_deg * std::numbers::pi / 360.0)) {}

glm::dvec3 ScreenProjector::to_eye(const glm::dvec3& world) const { return glm::dvec3(view_ * glm::dvec4(world, 1.0)); }

glm::dvec2 ScreenProjector::eye_to_pixel(const glm::dvec3& eye) const {
  // projection_matrix's x and y rows, then the viewport transform with y flipped to go down.
  const double aspect = width_ / height_;
  const double ndc_x = focal_ / aspect * eye.x / -eye.z;
  const double ndc_y = focal_ * eye.y / -eye.z;
  return {(ndc_x + 1) * 0.5 * width_, (1 - ndc_y) * 0.5 * height_};
}

std::optional<glm::dvec2> ScreenProjector::project(const glm::dvec3& world) const {
  const glm::dvec3 eye = to_eye(world);
  if (!(-eye.z >= near_)) return std::nullopt;
  return eye_to_pixel(eye);
}

bool ScreenProjector::clip_segment(const glm::dvec3& a, const glm::dvec3& b, glm::dvec2* pixel_a,
                                   glm::dvec2* pixel_b) const {
  glm::dvec3 ea = to_eye(a), eb = to_eye(b);
  const double da = -ea.z - near_, db = -eb.z - near_;  // >= 0: in front of the near plane
  if (!(da >= 0) && !(db >= 0)) return false;
  if (da < 0) ea = ea + (eb - ea) * (da / (da - db));
  if (db < 0) eb = eb + (ea - eb) * (db / (db - da));
  ea.z = std::min(ea.z, -near_);  // rounding may leave it a hair behind the plane
  eb.z = std::min(eb.z, -near_);
  *pixel_a = eye_to_pixel(ea);
  *pixel_b = eye_to_pixel(eb);
  return true;
}

Ray ScreenProjector::pixel_ray(const glm::dvec2& pixel) const {
  const double aspect = width_ / height_;
  const double ndc_x = pixel.x / width_ * 2 - 1;
  const double ndc_y = 1 - pixel.y / height_ * 2;
  const glm::dvec3 eye_direction(ndc_x * aspect / focal_, ndc_y / focal_, -1);
  // The view matrix's rotation is orthonormal: its transpose takes eye directions to world ones.
  const glm::dmat3 to_world = glm::transpose(glm::dmat3(view_));
  return {camera_.position, glm::normalize(to_world * eye_direction)};
}

std::optional<glm::dvec3> intersect_plane(const Ray& ray, const glm::dvec3& point, const glm::dvec3& normal) {
  const double denominator = glm::dot(ray.direction, normal);
  if (std::abs(denominator) < 1e-12 * glm::length(normal)) return std::nullopt;
  const double distance = glm::dot(point - ray.origin, normal) / denominator;
  if (!(distance >= 0)) return std::nullopt;
  return ray.origin + distance * ray.direction;
}

std::optional<size_t> nearest_on_screen(std::span<const glm::dvec3> points, const ScreenProjector& projector,
                                        const glm::dvec2& pixel, double radius) {
  std::optional<size_t> best;
  double best_distance = 0, best_depth = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto p = projector.project(points[i]);
    if (!p) continue;
    const double distance = glm::length(*p - pixel);
    const double depth = -projector.to_eye(points[i]).z;
    if (!(distance <= radius)) continue;
    if (!best || distance < best_distance || (distance == best_distance && depth < best_depth)) {
      best = i;
      best_distance = distance;
      best_depth = depth;
    }
  }
  return best;
}

}  // namespace flythrough

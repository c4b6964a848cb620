#include "viewer/free_camera.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flythrough {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

}  // namespace

FreeCamera FreeCamera::from_pose(const glm::dvec3& position, const glm::dvec3& forward, double fov_y_deg,
                                 const glm::dvec3& world_up) {
  FreeCamera camera;
  const double up_length = glm::length(world_up);
  camera.up_ = up_length > 0 ? world_up / up_length : glm::dvec3(0, 1, 0);
  // The yaw basis: world -Z made perpendicular to up, or -Y when up is along Z.
  glm::dvec3 reference(0, 0, -1);
  if (std::abs(glm::dot(reference, camera.up_)) > 0.99) reference = glm::dvec3(0, -1, 0);
  camera.axis0_ = glm::normalize(reference - glm::dot(reference, camera.up_) * camera.up_);
  camera.axis1_ = glm::cross(camera.axis0_, camera.up_);
  camera.position_ = position;
  camera.fov_y_deg_ = fov_y_deg;
  camera.set_forward(forward);
  return camera;
}

void FreeCamera::set_forward(const glm::dvec3& forward) {
  const double length = glm::length(forward);
  if (!(length > 0)) return;
  const glm::dvec3 f = forward / length;
  pitch_deg_ = std::clamp(std::asin(std::clamp(glm::dot(f, up_), -1.0, 1.0)) * kDegrees, -max_pitch_deg, max_pitch_deg);
  const double a = glm::dot(f, axis0_), b = glm::dot(f, axis1_);
  if (a != 0 || b != 0) yaw_deg_ = std::atan2(b, a) * kDegrees;
}

glm::dvec3 FreeCamera::forward() const {
  const double yaw = yaw_deg_ / kDegrees, pitch = pitch_deg_ / kDegrees;
  return std::cos(pitch) * (std::cos(yaw) * axis0_ + std::sin(yaw) * axis1_) + std::sin(pitch) * up_;
}

glm::dvec3 FreeCamera::right() const { return glm::normalize(glm::cross(forward(), up_)); }

glm::dvec3 FreeCamera::position() const {
  return mode_ == FreeCameraMode::Orbit ? center_ - distance_ * forward() : position_;
}

ViewCamera FreeCamera::view() const { return ViewCamera{position(), forward(), up_, fov_y_deg_}; }

void FreeCamera::look(double yaw_deg, double pitch_deg) {
  yaw_deg_ = std::remainder(yaw_deg_ + yaw_deg, 360.0);
  pitch_deg_ = std::clamp(pitch_deg_ + pitch_deg, -max_pitch_deg, max_pitch_deg);
}

void FreeCamera::move(const glm::dvec3& direction, double distance) {
  const double length = glm::length(direction);
  if (!(length > 0) || !std::isfinite(distance)) return;
  const glm::dvec3 d = direction / length * distance;
  if (mode_ == FreeCameraMode::Fly) {
    const glm::dvec3 f = forward(), r = right(), u = glm::cross(r, f);
    position_ += d.x * r + d.y * u + d.z * f;
    return;
  }
  distance_ = std::max(min_orbit_distance, distance_ - d.z);
  const double degrees_per_unit = kDegrees / std::max(distance_, min_orbit_distance);
  look(-d.x * degrees_per_unit, -d.y * degrees_per_unit);  // moving right circles the camera rightwards
}

void FreeCamera::set_fly() {
  if (mode_ == FreeCameraMode::Fly) return;
  position_ = position();
  mode_ = FreeCameraMode::Fly;
}

void FreeCamera::set_orbit(const glm::dvec3& center) {
  const glm::dvec3 eye = position();
  center_ = center;
  distance_ = std::max(min_orbit_distance, glm::length(center - eye));
  if (glm::length(center - eye) > 0) set_forward(center - eye);
  mode_ = FreeCameraMode::Orbit;
}

void FreeCamera::set_pose(const glm::dvec3& position, const glm::dvec3& forward) {
  position_ = position;
  set_forward(forward);
  if (mode_ == FreeCameraMode::Orbit) {
    distance_ = std::max(min_orbit_distance, glm::length(center_ - position));
    if (glm::length(center_ - position) > 0) set_forward(center_ - position);
  }
}

}  // namespace flythrough

// FreeCamera: the viewer's own camera, apart from the path. Fly mode: WASD-style moves along the
// view and yaw/pitch mouse look about the world up. Orbit mode: the camera circles a center (the
// scene's), looking at it; look turns it around the center and forward/back moves it closer/farther.
//
//   FreeCamera camera = FreeCamera::from_pose(sample.position, sample.frame.forward, sample.fov_deg, up);
//   camera.look(dx_pixels * 0.2, dy_pixels * 0.2);        // degrees
//   camera.move({0, 0, 1}, speed * dt);                    // forward
//   camera.set_orbit(scene_center);                        // circle the scene from where it is
//   renderer.draw(target, camera.view());
#pragma once

#include "render/camera_view.h"

#include <glm/vec3.hpp>

namespace flythrough {

enum class FreeCameraMode { Fly, Orbit };

class FreeCamera {
 public:
  // Looking along `forward` from `position`; `world_up` (non-zero) is what yaw turns about.
  static FreeCamera from_pose(const glm::dvec3& position, const glm::dvec3& forward, double fov_y_deg,
                              const glm::dvec3& world_up);

  ViewCamera view() const;
  glm::dvec3 position() const;
  glm::dvec3 forward() const;
  glm::dvec3 right() const;  // cross(forward, world up), unit
  FreeCameraMode mode() const { return mode_; }
  double yaw_deg() const { return yaw_deg_; }
  double pitch_deg() const { return pitch_deg_; }
  double orbit_distance() const { return distance_; }

  // Turns by yaw (positive: to the right) and pitch (positive: up) degrees; pitch stays within
  // +-max_pitch_deg so the view never flips over the pole. Orbit: moves around the center.
  void look(double yaw_deg, double pitch_deg);
  // Moves by `distance` along (right, up, forward) in `direction` (any length; normalized). Orbit:
  // forward changes the distance to the center (never below min_orbit_distance), right/up turn
  // around it by distance / orbit distance radians.
  void move(const glm::dvec3& direction, double distance);
  // Fly mode, from where the camera is.
  void set_fly();
  // Orbit mode around `center`: the camera stays where it is and turns to look at the center.
  void set_orbit(const glm::dvec3& center);
  void set_pose(const glm::dvec3& position, const glm::dvec3& forward);

  static constexpr double max_pitch_deg = 89.0;
  static constexpr double min_orbit_distance = 1e-3;

 private:
  void set_forward(const glm::dvec3& forward);

  FreeCameraMode mode_ = FreeCameraMode::Fly;
  glm::dvec3 up_{0, 1, 0};
  glm::dvec3 axis0_{0, 0, -1}, axis1_{1, 0, 0};  // yaw 0 looks along axis0_, yaw 90 along axis1_
  glm::dvec3 position_{0};
  double yaw_deg_ = 0, pitch_deg_ = 0;
  double fov_y_deg_ = 60;
  glm::dvec3 center_{0};
  double distance_ = 1;
};

}  // namespace flythrough

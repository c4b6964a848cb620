// ViewerState's mouse actions (viewer_state.h): picking and dragging knots and tangent handles,
// looking and flying the free camera, scrubbing with the wheel.
#include "viewer/viewer_state.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace flythrough {

namespace {

// Something the left button can pick.
struct Candidate {
  int knot;
  std::optional<TangentHandle> handle;
  glm::dvec3 point;
};

}  // namespace

void ViewerState::mouse_button(int button, bool pressed, glm::dvec2 pixel, const Viewport& viewport) {
  cursor_ = pixel;
  dirty_ = true;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    looking_ = pressed && mode_ == CameraMode::Free;
    return;
  }
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  if (!pressed) {
    if (drag_) editor_.end_drag();
    drag_.reset();
    return;
  }
  if (mode_ != CameraMode::Free) return;
  const ScreenProjector projector = free_projector(viewport);
  // Candidates in groups, the first group with a hit wins: the selected knot's handles (they sit
  // near it), then the knots, then the other knots' handles; in a group the nearest on screen.
  std::vector<std::vector<Candidate>> groups(3);
  const auto selected = editor_.selection();
  for (int i = 0; i < editor_.knot_count(); ++i) {
    groups[1].push_back({i, std::nullopt, editor_.spec().curve.points[size_t(i)].p});
    if (!show_overlay_) continue;  // handles are only there to grab while they are drawn
    for (TangentHandle h : {TangentHandle::In, TangentHandle::Out})
      if (editor_.has_tangent(i, h))
        groups[selected && *selected == i ? 0 : 2].push_back({i, h, editor_.handle_position(i, h)});
  }
  const double radius = controls_.pick_radius_pixels * viewport.content_scale;
  std::optional<Candidate> hit;
  for (const auto& group : groups) {
    std::vector<glm::dvec3> points;
    for (const auto& c : group) points.push_back(c.point);
    if (auto i = nearest_on_screen(points, projector, pixel, radius)) {
      hit = group[*i];
      break;
    }
  }
  if (!hit) {
    editor_.select(std::nullopt);
    return;
  }
  const Candidate& c = *hit;
  editor_.select(c.knot);
  DragTarget drag;
  drag.knot = c.knot;
  drag.handle = c.handle;
  drag.plane_point = c.point;
  drag.plane_normal = free_camera_.forward();
  if (auto at = intersect_plane(projector.pixel_ray(pixel), drag.plane_point, drag.plane_normal))
    drag.grab_offset = *at - drag.plane_point;
  drag_ = drag;
  editor_.begin_drag();
}

void ViewerState::cursor_moved(glm::dvec2 pixel, const Viewport& viewport) {
  const glm::dvec2 delta = pixel - cursor_;
  cursor_ = pixel;
  if (looking_ && mode_ == CameraMode::Free) {
    const double k = controls_.look_degrees_per_pixel / viewport.content_scale;
    free_camera_.look(delta.x * k, -delta.y * k);
    dirty_ = true;
    return;
  }
  if (!drag_) return;
  const ScreenProjector projector = free_projector(viewport);
  const auto at = intersect_plane(projector.pixel_ray(pixel), drag_->plane_point, drag_->plane_normal);
  if (!at) return;
  const glm::dvec3 target = *at - drag_->grab_offset;
  // A position the path refuses (e.g. onto a neighbour) is skipped; the drag goes on.
  const EditResult r = drag_->handle ? editor_.set_handle_position(drag_->knot, *drag_->handle, target)
                                     : editor_.move_knot(drag_->knot, target);
  if (r) edited();
}

void ViewerState::scroll(double offset) {
  playback_.scrub(offset * controls_.scrub_seconds);
  dirty_ = true;
}

void ViewerState::fly(const glm::dvec3& direction, bool fast, double dt) {
  if (!looking_ || mode_ != CameraMode::Free || !(dt > 0) || direction == glm::dvec3(0)) return;
  free_camera_.move(direction, controls_.fly_speed * move_scale() * (fast ? controls_.fast_factor : 1) * dt);
  dirty_ = true;
}

std::optional<glm::dvec2> ViewerState::knot_on_screen(int knot, const Viewport& viewport) const {
  return free_projector(viewport).project(editor_.spec().curve.points[size_t(knot)].p);
}

}  // namespace flythrough

// Shadow-map projections, GL-free: the light view and projection a directional or spot light's
// shadow map (or each of a point light's 6 cube faces) is rendered with, fitted to the scene's bounds (and, for
// directional lights, to the
// part of them the camera sees), plus the settings the shadow pass and the shader's filter use.
// Pure math in double precision; shadow_maps.h renders the maps with it.
//
//   flythrough::ShadowOptions options{.enabled = true, .map_size = 2048};
//   std::array<glm::dvec3, 8> view = flythrough::frustum_corners(frame.frustum);
//   std::optional<flythrough::ShadowProjection> sun =
//       flythrough::fit_directional_shadow(scene_bounds, light.direction, &view, options.map_size);
//   glm::dmat4 world_to_clip = sun->projection * sun->view;  // every visible receiver's caster inside
#pragma once

#include "render/camera_view.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <vector>

namespace flythrough {

// Shadows of KHR_lights_punctual directional, spot and point lights and of the default key light.
// The library default is off, so RendererOptions{} draws what it drew before shadows existed; `render` and `view`
// turn them on unless `--shadows off`.
struct ShadowOptions {
  bool enabled = false;
  // Point lights cast too (6 cube-face layers each); false: they cast none, the frames of before
  // point shadows (`--point-shadows off`).
  bool point_lights = true;
  // Texels per side of each light's square shadow map (64..8192). 2048 keeps a directional map over
  // a 10 m model at 5 mm per texel; each map is map_size^2 * 4 bytes (16 MiB at 2048).
  int map_size = 2048;
  // glPolygonOffset(slope_bias, constant_bias) in the shadow pass: the depth written moves away from
  // the light by slope_bias times the triangle's depth slope plus constant_bias depth steps, which
  // removes acne on surfaces the light grazes without moving contact shadows (docs/shadows.md).
  float slope_bias = 2.0f;
  float constant_bias = 2.0f;
  // The receiver's lookup point moves this many shadow-map texels along its geometric normal, scaled
  // by sin(angle to the light) (nothing when the light is straight on), which removes the acne a
  // slope bias alone leaves at grazing angles without lifting shadows off their casters.
  float normal_offset_texels = 1.5f;
  // PCF lookups per pixel and light, each a hardware-filtered (2x2 bilinear) comparison: 1 (an
  // antialiased edge one texel wide) or 4 at +-filter_radius_texels diagonally (a soft edge about
  // 2 * radius + 1 texels wide). 0: automatic, 4 on GPUs and 1 on software rasterizers (llvmpipe,
  // softpipe), where 4 cost a 720p frame 12-19% more than 1 (docs/shadows.md).
  int filter_taps = 0;
  float filter_radius_texels = 1.0f;
};

// What one shadow map is rendered with.
struct ShadowProjection {
  glm::dmat4 view{1.0};        // world to light eye (the light looks down its -Z)
  glm::dmat4 projection{1.0};  // light eye to clip, OpenGL conventions (depth -1 near, +1 far)
  bool perspective = false;    // spot and point faces: perspective; directional: orthographic
  // World size of one texel: at any depth (orthographic), or at distance 1 along the light's axis
  // (perspective; multiply by the distance).
  double texel_world = 0.0;
};

// The 8 corners of a frustum given by its planes (frustum_planes order: left, right, bottom, top,
// near, far), each the meeting point of one of left/right, bottom/top and near/far: bit 0 of the
// index picks right, bit 1 top, bit 2 far.
std::array<glm::dvec3, 8> frustum_corners(const FrustumPlanes& planes);

// Vertices of the intersection of a frustum (its 8 corners, frustum_corners' order) and a box: the
// corners of each inside the other and where the edges of each cross the faces of the other. Empty
// when they do not meet.
std::vector<glm::dvec3> view_in_bounds(const std::array<glm::dvec3, 8>& view_corners, const DoubleAabb& bounds);

// Orthographic shadow of a light travelling along `direction` (need not be unit) over
// `scene_bounds`. Depth covers the whole scene along the light (every caster); across the light the
// map covers the light-space rectangle of the part of the scene inside `view_corners` (the camera's
// frustum, view_in_bounds; the whole scene when not given or not overlapping), grown to a square of side 2^(k/4) and
// snapped to a
// grid of 1/8 of that side in light space, so the map stays put while the camera moves a little
// (no shimmering edges, and the map can be reused). nullopt for empty bounds or a zero direction.
std::optional<ShadowProjection> fit_directional_shadow(const DoubleAabb& scene_bounds, const glm::dvec3& direction,
                                                       const std::array<glm::dvec3, 8>* view_corners, int map_size);

// Perspective shadow of a spot light at `position` pointing along `direction` with outer cone
// half-angle `outer_cone` (radians): a square frustum whose inscribed cone is the outer cone (at
// most 80 degrees half-angle: wider cones are shadowed only within 80 degrees of the axis), near and
// far planes around the scene's bounds as the light sees them (far / near at most 10^4). nullopt
// for empty bounds, a zero direction, or bounds wholly behind the light.
std::optional<ShadowProjection> fit_spot_shadow(const DoubleAabb& scene_bounds, const glm::dvec3& position,
                                                const glm::dvec3& direction, double outer_cone, int map_size);

// A point light's shadow is 6 such maps, one 90-degree face per cube axis: face 2a + (d[a] < 0)
// holds the directions d from the light whose major axis is a (0 x, 1 y, 2 z). Its view is the
// translation to the light (world axes); its clip coordinates are x, y = d[a+1], d[a+2] (indices mod
// 3) over the face's widening, w = |d[a]|, z the perspective depth of w, so the shader (given the
// widening and depth terms) picks the face and its texel without a matrix per face.
inline constexpr int kPointFaces = 6;

// The face (0..5) that holds direction `d` (from the light), as shaders/shadows.glsl picks it: the
// axis of d's largest component (ties: x before y before z), + 1 when that component is negative.
int point_shadow_face(const glm::dvec3& d);

// The `face` map (0..5) of a point light at `position` with range `range` (0: infinite). Each face
// is widened by two texels on every side (tan of its half-angle 1 + 4 / map_size) so the filter's
// taps at a face's edge stay inside it; near and far planes: the scene's bounds as the light sees
// them (far also at most the range, past which the light is 0; far / near at most 10^4). nullopt
// for empty bounds.
std::optional<ShadowProjection> fit_point_shadow(const DoubleAabb& scene_bounds, const glm::dvec3& position,
                                                 double range, int face, int map_size);

}  // namespace flythrough

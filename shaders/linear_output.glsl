// What the PBR fragment shader writes: display values (exposure, tone mapping, sRGB: tone_map.glsl),
// or with u_linear_output (RendererOptions::linear_output, `render --format exr`) the linear
// radiance times exposure, before tone mapping, for compositing. A uniform, not a variant: the
// branch is the same for every fragment, so the default path computes exactly what it did.

uniform bool u_linear_output;

vec3 output_color(vec3 linear) {
  return u_linear_output ? max(linear, vec3(0.0)) * u_exposure : display(linear);
}

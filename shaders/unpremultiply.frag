#version 330 core
// Transparent output: turns the resolved frame (premultiplied display color, alpha = coverage) into
// straight alpha, as PNG stores it. Averaging premultiplied samples and dividing once by the average
// alpha is the alpha-weighted mean of the samples' own colors.

uniform sampler2D u_frame;  // the resolved frame, same size as the viewport

out vec4 frag_color;

void main() {
  vec4 p = texelFetch(u_frame, ivec2(gl_FragCoord.xy), 0);
  frag_color = p.a > 0.0 ? vec4(min(p.rgb / p.a, vec3(1.0)), p.a) : vec4(0.0);
}

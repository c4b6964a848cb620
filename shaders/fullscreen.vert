#version 330 core
// One triangle that covers the viewport, from gl_VertexID alone (draw 3 vertices, empty VAO):
// vertices (-1,-1), (3,-1), (-1,3) in clip space.
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}

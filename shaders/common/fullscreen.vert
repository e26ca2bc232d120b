#version 450 core
// One triangle that covers the viewport: vertices (-1,-1), (3,-1), (-1,3); no vertex buffer.
void main() {
  const vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID >> 1) * 4 - 1);
  gl_Position = vec4(p, 0.0, 1.0);
}

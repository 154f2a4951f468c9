#version 310 es
// One full-screen triangle from gl_VertexID (no attributes): draw 3 vertices.
// Vertices (-1,-1), (3,-1), (-1,3) cover the viewport; vUv is 0..1 over it.
out highp vec2 vUv;

void main() {
  highp vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  vUv = p * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}

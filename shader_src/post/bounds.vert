#version 310 es
// The drawn bounds: an octagon of six triangles from gl_VertexID (no attributes; draw 18
// vertices) around the projection of the sphere that holds everything the frame draws, grown
// by BOUNDS_GROWTH pixels of the pass's target. A post pass whose result differs from what it
// clears its targets to only there covers it instead of the whole screen. vUv is the same 0..1
// over the viewport as fullscreen.vert's, and the corners lie on pixel corners (as the
// full-screen triangle's do), so the rasterizer's sub-pixel snapping moves no interpolated vUv
// and a pixel inside computes what the full-screen pass would.
// The octagon is the box of the projected sphere cut by its bounds along the diagonals; each
// bound is exact (the tangent planes through the eye, or along the view axis when
// orthographic), so the octagon holds the projected sphere. Contract: shader_src/post/README.md.
layout(constant_id = 0) const bool ORTHOGRAPHIC = false;
layout(constant_id = 8) const float BOUNDS_GROWTH = 2.0;  // pixels of the pass's target

uniform highp vec4 uDrawnSphere;  // centre (camera view space), radius of all that is drawn
uniform highp mat4 uProj;         // the camera projection
uniform highp vec2 uTargetTexel;  // 1 / size of the target the pass draws

out highp vec2 vUv;

// Lower and upper bound of x / -z (perspective) or x (orthographic) over the sphere of centre
// (x, z) and radius r in the plane through the view axis; g: the growth in the same units.
highp vec2 axisBounds(highp float x, highp float z, highp float r, highp float g) {
  highp float d = -z;  // distance along the view axis
  highp float denom = d * d - r * r;
  // The eye inside or on the sphere: no tangent planes, the bound is the whole view. (Selects,
  // not early returns, which would come back as do { ... } while (false) wrappers.)
  bool inside = denom <= 1e-6 * d * d;
  highp float s = r * sqrt(max(x * x + denom, 0.0));
  highp float q = inside ? 1.0 : denom;
  highp vec2 perspective = inside ? vec2(-1e4, 1e4)
                                  : vec2((x * d - s) / q - g, (x * d + s) / q + g);
  return ORTHOGRAPHIC ? vec2(x - r - g, x + r + g) : perspective;
}

void main() {
  highp vec3 c = uDrawnSphere.xyz;
  highp float r = uDrawnSphere.w;
  // The growth, and one more pixel for the snapping below, in slope units (pixels are square:
  // P00 W = P11 H).
  highp float g = 2.0 * (BOUNDS_GROWTH + 1.0) * uTargetTexel.y / uProj[1][1];
  const highp float h = 0.70710678;  // 1 / sqrt(2)
  highp vec2 bx = axisBounds(c.x, c.z, r, g);
  highp vec2 by = axisBounds(c.y, c.z, r, g);
  highp vec2 bu = axisBounds((c.x + c.y) * h, c.z, r, g);  // along (1, 1) / sqrt(2)
  highp vec2 bv = axisBounds((c.x - c.y) * h, c.z, r, g);  // along (1, -1) / sqrt(2)
  // The octagon's corners counter-clockwise, where the box meets the diagonal bounds
  // (u = (x + y) h, v = (x - y) h), each kept inside the box.
  highp float su = bu.y / h, sv = bv.y / h, tu = bu.x / h, tv = bv.x / h;
  highp vec2 corners[8] = vec2[8](vec2(bx.y, bx.y - sv), vec2(bx.y, su - bx.y),
                                  vec2(su - by.y, by.y), vec2(tv + by.y, by.y),
                                  vec2(bx.x, bx.x - tv), vec2(bx.x, tu - bx.x),
                                  vec2(tu - by.x, by.x), vec2(sv + by.x, by.x));
  // A fan from corner 0: triangle t is (0, t + 1, t + 2).
  int t = gl_VertexID / 3, k = gl_VertexID - 3 * t;
  highp vec2 slope = corners[k == 0 ? 0 : t + k];
  slope = clamp(slope, vec2(bx.x, by.x), vec2(bx.y, by.y));
  // Slope -> clip: ndc = P00 x/-z + P20 z/-z (persp; the lens jitter's shift is P20, P21), or
  // P00 x + P30 (ortho).
  highp vec2 ndc = ORTHOGRAPHIC ? slope * vec2(uProj[0][0], uProj[1][1]) + uProj[3].xy
                                : slope * vec2(uProj[0][0], uProj[1][1]) - uProj[2].xy;
  // To the nearest pixel corner (half a pixel at most: the extra pixel of growth covers it).
  highp vec2 uv = floor((ndc * 0.5 + 0.5) / uTargetTexel + 0.5) * uTargetTexel;
  vUv = uv;
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}

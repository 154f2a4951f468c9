#version 310 es
#extension GL_EXT_control_flow_attributes : require
// SSAO apply: the vertical half of the depth- and normal-aware B x B blur (ssao_blur.frag took
// the horizontal half; at half resolution it took the vertical one too and SSAO_BLUR is 1 here:
// one LINEAR fetch upsamples), then colour * (1 - intensity * ao) on pixels with a surface: a
// background pixel keeps its colour. With the vertical taps the AO buffer's packed depth tells
// the background and uDepth is not read (the planner binds it only when SSAO_BLUR <= 1).
// dof_compose.frag with DOF_SSAO_APPLY runs the same helper on its composed colour when the
// chain lists SSAO right after the DoF. Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

uniform highp sampler2D uColor;  // scene colour, sRGB storage: the fetch decodes to light
uniform highp sampler2D uDepth;  // DEPTH_COMPONENT24, NEAREST, full resolution: 1 = background
                                 // (read only when SSAO_BLUR <= 1)
uniform highp vec2 uNearFar;     // near, far (view-space distances, positive): the taps' depth

in highp vec2 vUv;
layout(location = 0) out mediump vec4 oColor;

// --- shared ssao apply (identical text in ssao_apply.frag, dof_compose.frag) ---
layout(constant_id = 100) const float SSAO_RADIUS = 1.0;
layout(constant_id = 103) const int SSAO_BLUR = 4;  // vertical taps here; 0 or 1: one fetch
layout(constant_id = 104) const float SSAO_INTENSITY = 1.0;
uniform highp sampler2D uAo;      // B > 1: RGBA8 AO .r (blurred along x), depth .gb, normal .a,
                                  // NEAREST; else AO .r, LINEAR (may be half resolution)
uniform highp vec2 uAoTexelSize;  // 1 / size of the AO buffer

// The depth- and normal-aware weight of a tap: 1 on the centre pixel's surface, 0 across a
// depth discontinuity or a crease (normalized linear depth further than depthTol, or the
// normals' 4-bit x, y codes more than sqrt(kSsaoNormalTolerance) steps apart, about 25 degrees
// near the view axis), so neither a nearer nor a farther surface lends a pixel its occlusion.
// The AO buffer holds 1 - the depth in .gb (16 bits; 0 the far plane, as a pass that leaves a
// texel out clears it) and the normal's x, y in .a (4 bits each).
const float kSsaoDepthTolerance = 0.25;  // in SSAO radii
const float kSsaoNormalTolerance = 11.25;  // squared 4-bit code steps
highp vec3 ssaoSurfaceCode(highp vec4 texel) {  // (normalized depth, normal x code, y code)
  highp float code = texel.a * 255.0;
  highp float nx = floor(code * (1.0 / 16.0) + (1.0 / 32.0));
  return vec3(1.0 - dot(texel.gb, vec2(65280.0, 255.0) / 65535.0), nx, code - 16.0 * nx);
}
highp float ssaoTapWeight(highp vec4 texel, highp vec3 centre, highp float depthTol) {
  highp vec3 d = ssaoSurfaceCode(texel) - centre;
  return abs(d.x) <= depthTol && dot(d.yz, d.yz) <= kSsaoNormalTolerance ? 1.0 : 0.0;
}

// colour * (1 - intensity * ao) at a surface pixel (depth d < 1); the background keeps it.
mediump vec3 ssaoDarken(mediump vec3 colour, highp float d) {
  mediump float ao;
  // B > 1: the AO buffer's normalized depth tells the background (1, to 16 bits) instead of d.
  bool background = d >= 1.0;
  if (SSAO_BLUR <= 1) {
    ao = texture(uAo, vUv).r;
  } else {
    highp vec4 c = texture(uAo, vUv);
    highp vec3 centre = ssaoSurfaceCode(c);
    background = centre.x >= 0.99999;
    highp float depthTol = kSsaoDepthTolerance * SSAO_RADIUS / (uNearFar.y - uNearFar.x);
    highp float sum = 0.0, wsum = 0.0;
    [[unroll]] for (highp int j = -(SSAO_BLUR / 2); j <= (SSAO_BLUR - 1) / 2; ++j) {
      highp vec4 s = j == 0 ? c : texture(uAo, vUv + vec2(0.0, float(j) * uAoTexelSize.y));
      highp float w = j == 0 ? 1.0 : ssaoTapWeight(s, centre, depthTol);
      sum += w * s.r;
      wsum += w;
    }
    ao = sum / wsum;
  }
  // Background has nothing to occlude (and the depth-aware taps give it no surface's AO).
  if (background) ao = 0.0;
  return colour * clamp(1.0 - SSAO_INTENSITY * ao, 0.0, 1.0);
}
// --- end shared ssao apply ---

// --- shared srgb encode (identical in surface.frag, ssao_apply, dof_compose, present) ---
// LINEAR_OUTPUT: the colour target is sRGB storage (bundle target format srgba8), which
// encodes on write; otherwise it is RGBA8 holding display values, encoded here.
layout(constant_id = 6) const bool LINEAR_OUTPUT = false;
// Linear -> the display value an RGBA8 target stores (no sRGB decode on it): the sRGB transfer
// function (IEC 61966-2-1, jcf/bundle/srgb.h), 12.92 c below 0.0031308 and above it
// 1.055 c^(1/2.4) - 0.055 as a degree-4 polynomial in t = c^(1/4), within 0.011 of an 8-bit
// level everywhere (fitted in double, tests/stability). Two inversesqrt and four FMA instead of
// pow, which costs three conversions more on Mali and a long polynomial on llvmpipe. highp:
// fp16 would round t to 5e-4. Clamped first, as the target clamps; a select, not a blend.
highp vec3 linearToSrgb(highp vec3 c) {
  highp vec3 x = clamp(c, 0.0, 1.0);
  highp vec3 t = inversesqrt(inversesqrt(max(x, 0.0031308)));
  highp vec3 curve = -0.0648437802 + t * (0.198040778 + t * (1.117347 + t * (-0.32937187 +
                                                                             t * 0.0788557995)));
  return mix(curve, x * 12.92, lessThan(x, vec3(0.0031308)));
}
highp vec3 outputColour(highp vec3 linear) {
  return LINEAR_OUTPUT ? linear : linearToSrgb(linear);
}
// --- end shared srgb encode ---

void main() {
  mediump vec3 colour = texture(uColor, vUv).rgb;
  // With the vertical taps the AO buffer carries the depth: no depth fetch.
  highp float d = 0.0;
  if (SSAO_BLUR <= 1) d = texture(uDepth, vUv).r;
  oColor = vec4(outputColour(ssaoDarken(colour, d)), 1.0);
}

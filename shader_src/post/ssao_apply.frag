#version 310 es
#extension GL_EXT_control_flow_attributes : require
// SSAO apply: the vertical half of the B x B box blur (ssao_blur.frag took the horizontal
// half; at half resolution it took the vertical one too and SSAO_BLUR is 1 here: one LINEAR
// fetch upsamples), then colour * (1 - intensity * ao) on pixels with a surface: a background
// pixel keeps its colour however much occlusion the blur brings from beside a silhouette.
// dof_compose.frag with DOF_SSAO_APPLY runs the same helper on its composed colour when the
// chain lists SSAO right after the DoF. Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

uniform highp sampler2D uColor;  // scene colour, sRGB storage: the fetch decodes to light
uniform highp sampler2D uDepth;  // DEPTH_COMPONENT24, NEAREST, full resolution: 1 = background

in highp vec2 vUv;
layout(location = 0) out mediump vec4 oColor;

// --- shared ssao apply (identical text in ssao_apply.frag, dof_compose.frag) ---
layout(constant_id = 103) const int SSAO_BLUR = 4;  // vertical taps here; 0 or 1: one fetch
layout(constant_id = 104) const float SSAO_INTENSITY = 1.0;
uniform highp sampler2D uAo;      // R8 AO (.r), blurred along x (and y at half resolution)
                                  // when B > 1, LINEAR, CLAMP_TO_EDGE; may be half resolution
uniform highp vec2 uAoTexelSize;  // 1 / size of the AO buffer

// colour * (1 - intensity * ao) at a surface pixel (depth d < 1); the background keeps it.
mediump vec3 ssaoDarken(mediump vec3 colour, highp float d) {
  mediump float ao;
  if (SSAO_BLUR <= 1) {
    ao = texture(uAo, vUv).r;
  } else {
    // Offsets j - (B-1)/2 texels: integers for odd B; for even B half-integers, where the
    // LINEAR fetch averages two texels, which is exactly a box of width B centred on the pixel
    // (end texels weighted 1/2), not a box shifted by half a texel.
    highp float sum = 0.0;  // highp as the 2D sum was (tests/stability)
    [[unroll]] for (highp int y = 0; y < SSAO_BLUR; ++y) {
      highp float offset = float(y) - 0.5 * float(SSAO_BLUR - 1);
      sum += texture(uAo, vUv + vec2(0.0, offset * uAoTexelSize.y)).r;
    }
    ao = sum / float(SSAO_BLUR);
  }
  // Background has nothing to occlude; the blur brings it the occlusion of the surface beside it.
  if (d >= 1.0) ao = 0.0;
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
  oColor = vec4(outputColour(ssaoDarken(colour, texture(uDepth, vUv).r)), 1.0);
}

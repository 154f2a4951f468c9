#version 310 es
#extension GL_EXT_control_flow_attributes : require
// SSAO apply: the vertical half of the B x B box blur (ssao_blur.frag took the horizontal
// half), then colour * (1 - intensity * ao) on pixels with a surface: a background pixel keeps
// its colour however much occlusion the blur brings from beside a silhouette. Contract:
// shader_src/post/README.md.
precision highp float;
precision highp int;

layout(constant_id = 103) const int SSAO_BLUR = 4;            // 0 or 1: no blur
layout(constant_id = 104) const float SSAO_INTENSITY = 1.0;

uniform highp sampler2D uColor;   // RGBA8 scene colour
uniform highp sampler2D uDepth;   // DEPTH_COMPONENT24, NEAREST, full resolution: 1 = background
uniform highp sampler2D uAo;      // R8 AO (.r), horizontally blurred when B > 1, LINEAR,
                                  // CLAMP_TO_EDGE; may be half resolution
uniform highp vec2 uAoTexelSize;  // 1 / size of the AO buffer

in highp vec2 vUv;
layout(location = 0) out mediump vec4 oColor;

void main() {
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
  if (texture(uDepth, vUv).r >= 1.0) ao = 0.0;
  mediump vec3 colour = texture(uColor, vUv).rgb;
  oColor = vec4(colour * clamp(1.0 - SSAO_INTENSITY * ao, 0.0, 1.0), 1.0);
}

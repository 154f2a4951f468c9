#version 310 es
#extension GL_EXT_control_flow_attributes : require
// SSAO blur, one half of the B x B box: B taps along x (SSAO_BLUR_VERTICAL false) or along y
// into an R8 buffer of the AO buffer's size. At full resolution ssao_apply.frag (or the fused
// DoF compose) takes the B taps along y itself; at half resolution a second pass of this
// shader takes them at the AO buffer's size, a quarter of the fetches, and the apply only
// upsamples. The box is separable, so this is the same filter for 2B fetches per pixel instead
// of B^2. Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

layout(constant_id = 103) const int SSAO_BLUR = 4;  // > 1 (no pass is planned otherwise)
layout(constant_id = 105) const bool SSAO_BLUR_VERTICAL = false;

uniform highp sampler2D uAo;      // R8 AO (.r), LINEAR, CLAMP_TO_EDGE
uniform highp vec2 uAoTexelSize;  // 1 / size of the AO buffer (this pass's target alike)

in highp vec2 vUv;
layout(location = 0) out mediump vec4 oAo;

void main() {
  // Offsets j - (B-1)/2 texels, as in ssao_apply.frag: for even B the LINEAR fetch at a
  // half-integer averages two texels, a width-B box centred on the texel. vUv is at a texel
  // centre, so each fetch filters along the blur direction only.
  highp vec2 dir = SSAO_BLUR_VERTICAL ? vec2(0.0, uAoTexelSize.y) : vec2(uAoTexelSize.x, 0.0);
  highp float sum = 0.0;
  [[unroll]] for (highp int j = 0; j < SSAO_BLUR; ++j) {
    highp float offset = float(j) - 0.5 * float(SSAO_BLUR - 1);
    sum += texture(uAo, vUv + dir * offset).r;
  }
  oAo = vec4(sum / float(SSAO_BLUR), 0.0, 0.0, 1.0);
}

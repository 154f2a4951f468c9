#version 310 es
#extension GL_EXT_control_flow_attributes : require
// SSAO blur, horizontal half of the B x B box: B taps along x into an R8 buffer of the AO
// buffer's size; ssao_apply.frag takes the B taps along y. The box is separable, so this is the
// same filter for 2B fetches per pixel instead of B^2. Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

layout(constant_id = 103) const int SSAO_BLUR = 4;  // > 1 (no pass is planned otherwise)

uniform highp sampler2D uAo;      // R8 AO (.r), LINEAR, CLAMP_TO_EDGE
uniform highp vec2 uAoTexelSize;  // 1 / size of the AO buffer (this pass's target alike)

in highp vec2 vUv;
layout(location = 0) out mediump vec4 oAo;

void main() {
  // Offsets j - (B-1)/2 texels, as in ssao_apply.frag: for even B the LINEAR fetch at a
  // half-integer averages two texels, a width-B box centred on the texel. vUv.y is at a texel
  // centre, so each fetch filters along x only.
  highp float sum = 0.0;
  [[unroll]] for (highp int x = 0; x < SSAO_BLUR; ++x) {
    highp float offset = float(x) - 0.5 * float(SSAO_BLUR - 1);
    sum += texture(uAo, vUv + vec2(offset * uAoTexelSize.x, 0.0)).r;
  }
  oAo = vec4(sum / float(SSAO_BLUR), 0.0, 0.0, 1.0);
}

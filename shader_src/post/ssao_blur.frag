#version 310 es
#extension GL_EXT_control_flow_attributes : require
// SSAO blur, one half of the depth- and normal-aware B x B box: B taps along x
// (SSAO_BLUR_VERTICAL false) or along y, each weighted 1 where it lies on the centre pixel's
// surface and 0 elsewhere, renormalized; writes the blurred AO in .r and the centre's depth and
// normal codes in .gba (RGBA8, the AO buffer's size; the half-resolution vertical pass writes R8).
// At full resolution ssao_apply.frag (or the fused DoF compose) takes the B taps along y; at half
// resolution a second pass of this shader does and the apply only upsamples.
// Taps at integer offsets -B/2 .. (B-1)/2 (NEAREST: the packed depth does not filter): for even
// B a box shifted by half a texel, B fetches, whose B consecutive texels cover one period of the
// 4 x 4 noise tile exactly. Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

layout(constant_id = 100) const float SSAO_RADIUS = 1.0;
layout(constant_id = 103) const int SSAO_BLUR = 4;  // > 1 (no pass is planned otherwise)
layout(constant_id = 105) const bool SSAO_BLUR_VERTICAL = false;

uniform highp sampler2D uAo;      // RGBA8: AO .r, 16-bit linear depth .gb, normal .a, NEAREST
uniform highp vec2 uAoTexelSize;  // 1 / size of the AO buffer (this pass's target alike)
uniform highp vec2 uNearFar;      // near, far (view-space distances, positive)

in highp vec2 vUv;
layout(location = 0) out highp vec4 oAo;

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

void main() {
  highp vec2 dir = SSAO_BLUR_VERTICAL ? vec2(0.0, uAoTexelSize.y) : vec2(uAoTexelSize.x, 0.0);
  highp vec4 c = texture(uAo, vUv);
  highp vec3 centre = ssaoSurfaceCode(c);
  highp float depthTol = kSsaoDepthTolerance * SSAO_RADIUS / (uNearFar.y - uNearFar.x);
  highp float sum = 0.0, wsum = 0.0;
  [[unroll]] for (highp int j = -(SSAO_BLUR / 2); j <= (SSAO_BLUR - 1) / 2; ++j) {
    highp vec4 s = j == 0 ? c : texture(uAo, vUv + dir * float(j));
    highp float w = j == 0 ? 1.0 : ssaoTapWeight(s, centre, depthTol);
    sum += w * s.r;
    wsum += w;
  }
  oAo = vec4(sum / wsum, c.gba);
}

#version 310 es
#extension GL_EXT_control_flow_attributes : require
// DoF step 2: one direction of the separable Gaussian over all layers at once (MRT),
// premultiplied alpha so empty texels (alpha 0) add no black. Near and far have their own
// tap tables; the near layer's complement ("behind") takes the near one. Run twice:
// DOF_VERTICAL false, then true. Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

#ifndef DOF_HAS_NEAR
#define DOF_HAS_NEAR 1
#endif
#ifndef DOF_HAS_FAR
#define DOF_HAS_FAR 1
#endif
#if !DOF_HAS_NEAR && !DOF_HAS_FAR
#error "DoF with neither near nor far layer is the identity: do not plan the pass"
#endif

layout(constant_id = 114) const bool DOF_VERTICAL = false;

uniform highp vec2 uTexelSize;  // 1 / size of the layer buffers (source and target alike)
in highp vec2 vUv;

#if DOF_HAS_NEAR
#ifndef DOF_NEAR_TAPS
#error "DOF_NEAR_TAPS must be defined (vec2(offset,weight) list from jcf::effects::gaussianTaps)"
#endif
const vec2 kNearTaps[] = vec2[](DOF_NEAR_TAPS);
uniform highp sampler2D uNear;    // premultiplied RGBA8, LINEAR, CLAMP_TO_EDGE
uniform highp sampler2D uBehind;  // the near layer's complement, likewise
layout(location = 0) out mediump vec4 oNear;
layout(location = 1) out mediump vec4 oBehind;
#endif
#if DOF_HAS_FAR
#ifndef DOF_FAR_TAPS
#error "DOF_FAR_TAPS must be defined (vec2(offset,weight) list from jcf::effects::gaussianTaps)"
#endif
const vec2 kFarTaps[] = vec2[](DOF_FAR_TAPS);
uniform highp sampler2D uFar;  // premultiplied RGBA8, LINEAR, CLAMP_TO_EDGE
#if DOF_HAS_NEAR
layout(location = 2) out mediump vec4 oFar;
#else
layout(location = 0) out mediump vec4 oFar;
#endif
#endif

void main() {
  highp vec2 dir = DOF_VERTICAL ? vec2(0.0, uTexelSize.y) : vec2(uTexelSize.x, 0.0);
#if DOF_HAS_NEAR
  mediump vec4 near = texture(uNear, vUv) * kNearTaps[0].y;
  mediump vec4 behind = texture(uBehind, vUv) * kNearTaps[0].y;
  [[unroll]] for (highp int i = 1; i < kNearTaps.length(); ++i) {
    highp vec2 o = dir * kNearTaps[i].x;
    near += (texture(uNear, vUv + o) + texture(uNear, vUv - o)) * kNearTaps[i].y;
    behind += (texture(uBehind, vUv + o) + texture(uBehind, vUv - o)) * kNearTaps[i].y;
  }
  oNear = near;
  oBehind = behind;
#endif
#if DOF_HAS_FAR
  mediump vec4 far = texture(uFar, vUv) * kFarTaps[0].y;
  [[unroll]] for (highp int i = 1; i < kFarTaps.length(); ++i) {
    highp vec2 o = dir * kFarTaps[i].x;
    far += (texture(uFar, vUv + o) + texture(uFar, vUv - o)) * kFarTaps[i].y;
  }
  oFar = far;
#endif
}

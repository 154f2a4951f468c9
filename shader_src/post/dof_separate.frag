#version 310 es
// DoF step 1 (paper Section 4.3, Filion & McNaughton five layers): separate the near and far
// layers into premultiplied RGBA8 targets (full or half resolution); with a near layer, also
// its complement ("behind"), which stands in for what the near layer hides.
// DOF_HAS_NEAR / DOF_HAS_FAR are defines (0/1, default 1): they decide which outputs exist
// and their locations, which a spec constant cannot. Contract: shader_src/post/README.md.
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

layout(constant_id = 0) const bool ORTHOGRAPHIC = false;
#if DOF_HAS_NEAR
layout(constant_id = 110) const float DOF_TR0 = 0.0;
layout(constant_id = 111) const float DOF_TR1 = 0.0;
#endif
#if DOF_HAS_FAR
layout(constant_id = 112) const float DOF_TR2 = 0.7;
layout(constant_id = 113) const float DOF_TR3 = 0.9;
#endif

uniform highp sampler2D uColor;  // scene colour, sRGB storage, LINEAR (half resolution: 4)
uniform highp sampler2D uDepth;  // DEPTH_COMPONENT24, NEAREST
uniform highp vec2 uNearFar;     // near, far (view-space distances, positive)

in highp vec2 vUv;
#if DOF_HAS_NEAR
layout(location = 0) out mediump vec4 oNear;
layout(location = 1) out mediump vec4 oBehind;
#if DOF_HAS_FAR
layout(location = 2) out mediump vec4 oFar;
#endif
#else
layout(location = 0) out mediump vec4 oFar;
#endif

// --- shared depth helpers (identical text in ssao.frag, dof_separate.frag, dof_compose.frag) ---
// View distance (positive) from window depth d in [0,1].
highp float linearViewDepth(highp float d) {
  highp float n = uNearFar.x;
  highp float f = uNearFar.y;
  return ORTHOGRAPHIC ? n + d * (f - n) : (n * f) / (f - d * (f - n));
}
// --- end shared depth helpers ---

void main() {
  // At half resolution vUv lies on the corner of four depth texels, where NEAREST breaks the tie
  // by rounding (an ulp of vUv picks another one); a quarter texel up and right picks the one the
  // exact corner rounds to, every time. At full resolution it stays in the pixel's own texel.
  highp float d = texture(uDepth, vUv + 0.25 / vec2(textureSize(uDepth, 0))).r;
  highp float t = (linearViewDepth(d) - uNearFar.x) / (uNearFar.y - uNearFar.x);
  mediump vec3 colour = texture(uColor, vUv).rgb;
#if DOF_HAS_NEAR
  // Near weight: 1 in the near layer [0,TR0), linear 1 -> 0 across the near transition
  // [TR0,TR1), 0 beyond. Zero-width transition: the select folds, nothing divides.
  highp float wNear = t < DOF_TR0 ? 1.0
                    : (DOF_TR1 > DOF_TR0 ? clamp((DOF_TR1 - t) / (DOF_TR1 - DOF_TR0), 0.0, 1.0)
                                         : 0.0);
  oNear = vec4(colour * wNear, wNear);
  // The complement, blurred with the near kernel: around a near pixel, the colour of what is
  // not near, which the compose shows through the near layer's blurred rim.
  oBehind = vec4(colour * (1.0 - wNear), 1.0 - wNear);
#endif
#if DOF_HAS_FAR
  // Far coverage: every pixel behind the focus layer (far transition and far layer).
  highp float inFar = t > DOF_TR2 ? 1.0 : 0.0;
  oFar = vec4(colour * inFar, inFar);
#endif
}

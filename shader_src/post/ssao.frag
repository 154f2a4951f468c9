#version 310 es
#extension GL_EXT_control_flow_attributes : require
// SSAO, random-vector variant of Filion & McNaughton (paper Section 4.2): a hemisphere kernel
// (cosine-weighted, from compiler/effects) turned about the normal by the per-pixel random
// vector. Writes occlusion in [0,1] to .r (full or half resolution); with a blur the target is
// RGBA8 and .gba carry the depth and normal the depth-aware blur compares (else R8).
// Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

layout(constant_id = 0) const bool ORTHOGRAPHIC = false;
layout(constant_id = 100) const float SSAO_RADIUS = 1.0;  // view units (angstrom)
layout(constant_id = 101) const float SSAO_BIAS = 0.05;   // view units
layout(constant_id = 102) const int SSAO_NOISE_SIZE = 4;  // uNoise is NOISE x NOISE texels

// Kernel from compiler/effects (ssaoKernel + glslVec3List): "vec3(..),vec3(..),..".
#ifndef SSAO_KERNEL
#error "SSAO_KERNEL must be defined (comma-separated vec3 list from jcf::effects::ssaoKernel)"
#endif
const vec3 kKernel[] = vec3[](SSAO_KERNEL);
const int kSamples = kKernel.length();

uniform highp sampler2D uDepth;   // DEPTH_COMPONENT24, NEAREST
uniform highp sampler2D uNormal;  // RGBA8, n * 0.5 + 0.5, alpha 0 = background
uniform highp sampler2D uNoise;   // RGBA8, SSAO_NOISE_SIZE^2, REPEAT, NEAREST
uniform highp vec2 uNearFar;      // near, far (view-space distances, positive)
uniform highp vec2 uProjScale;    // persp: tan(fovY/2)*aspect, tan(fovY/2); ortho: half w, half h

in highp vec2 vUv;
layout(location = 0) out highp vec4 oAo;

// --- shared depth helpers (identical text in ssao.frag, dof_separate.frag, dof_compose.frag) ---
// View distance (positive) from window depth d in [0,1].
highp float linearViewDepth(highp float d) {
  highp float n = uNearFar.x;
  highp float f = uNearFar.y;
  return ORTHOGRAPHIC ? n + d * (f - n) : (n * f) / (f - d * (f - n));
}
// --- end shared depth helpers ---

// View-space position (camera looks down -z) of the pixel at uv with view distance z.
highp vec3 viewPosition(highp vec2 uv, highp float z) {
  highp vec2 ndc = uv * 2.0 - 1.0;
  highp vec2 xy = ORTHOGRAPHIC ? ndc * uProjScale : ndc * uProjScale * z;
  return vec3(xy, -z);
}

void main() {
  // At half resolution vUv lies on the corner of four depth texels, where NEAREST breaks the tie
  // by rounding (an ulp of vUv picks another one); a quarter texel up and right picks the one the
  // exact corner rounds to, every time. At full resolution it stays in the pixel's own texel.
  highp float d = texture(uDepth, vUv + 0.25 / vec2(textureSize(uDepth, 0))).r;
  mediump vec4 normalEnc = texture(uNormal, vUv);
  highp float ao = 0.0;  // background (depth 1 or normal alpha 0): no occlusion
  highp float t = 1.0;   // normalized linear depth; background 1
  highp vec2 nxy = vec2(0.5);  // the normal's view-space x, y as x * 0.5 + 0.5
  // No early return: it would come back as a do { ... } while (false) wrapper.
  if (d < 1.0 && normalEnc.a > 0.0) {
    highp float z = linearViewDepth(d);
    t = (z - uNearFar.x) / (uNearFar.y - uNearFar.x);
    highp vec3 p = viewPosition(vUv, z);
    // Premultiplied by alpha where an MSAA resolve averaged surface and empty samples:
    // (2 xyz - a) / a has the direction of the surface's own encoded normal.
    highp vec3 n = normalize(normalEnc.xyz * 2.0 - normalEnc.a);
    nxy = n.xy * 0.5 + 0.5;
    mediump vec2 noise = texture(uNoise, gl_FragCoord.xy / float(SSAO_NOISE_SIZE)).xy * 2.0 - 1.0;
    // Tangent frame (tg, bt, n) turned about n by the random vector r (Gram-Schmidt; where r
    // is parallel to n, a silhouette pixel now and then, tg is 0 and all samples lie along n).
    highp vec3 r = vec3(noise, 0.0);
    highp vec3 tg = r - n * dot(r, n);
    tg *= inversesqrt(max(dot(tg, tg), 1e-8));
    highp vec3 bt = cross(n, tg);

    // Hoisted out of the unrolled loop (every operation in it is paid once per sample).
    highp vec2 uvScale = 0.5 / uProjScale;
    highp float nf = uNearFar.x * uNearFar.y;
    highp float fn = uNearFar.y - uNearFar.x;
    highp float rangeAt0 = 2.0 - z / SSAO_RADIUS;  // range weight = rangeAt0 + storedZ / R
    highp float occlusion = 0.0;
    [[unroll]] for (highp int i = 0; i < kSamples; ++i) {
      // The kernel in the tangent frame; the products with the radius fold into immediates.
      highp vec3 s = p + tg * (kKernel[i].x * SSAO_RADIUS) + bt * (kKernel[i].y * SSAO_RADIUS) +
                     n * (kKernel[i].z * SSAO_RADIUS);
      highp float sampleZ = -s.z;
      highp vec2 uv = ORTHOGRAPHIC ? s.xy * uvScale + 0.5
                                   : s.xy * (uvScale / max(sampleZ, uNearFar.x)) + 0.5;
      highp float sd = texture(uDepth, uv).r;
      // linearViewDepth(sd) with the products of near and far hoisted.
      highp float storedZ = ORTHOGRAPHIC ? uNearFar.x + sd * fn : nf / (uNearFar.y - sd * fn);
      // Range check: full weight for an occluder up to R in front of the pixel, falling
      // linearly to 0 at 2R (an occluder behind the sample within R is always in range).
      highp float inRange = clamp(rangeAt0 + storedZ / SSAO_RADIUS, 0.0, 1.0);
      occlusion += storedZ <= sampleZ - SSAO_BIAS ? inRange : 0.0;
    }
    ao = occlusion / float(kSamples);
  }
  // For the depth- and normal-aware blur (an R8 target keeps .r only): .gb 1 - the normalized
  // linear depth in 16 bits (0 the far plane: what a pass that leaves the pixel out clears it
  // to, shader_src/post/README.md), .a the normal's view-space x and y in 4 bits each.
  highp float q = floor(clamp(1.0 - t, 0.0, 1.0) * 65535.0 + 0.5);
  highp float hi = floor(q * (1.0 / 256.0));
  highp vec2 nq = floor(nxy * 15.0 + 0.5);
  oAo = vec4(ao, vec3(hi, q - hi * 256.0, nq.x * 16.0 + nq.y) * (1.0 / 255.0));
}

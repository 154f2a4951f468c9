#pragma once
// The colour arithmetic of the shaders, written once as templates over the precision of
// what the shader declares mediump (M = float: the fp32 reference; M = Half: fp16). Variables
// the shaders declare highp are plain float here. Mirrors shader_src/surface/surface.frag
// (toonBand, basicBrdf, the light sum and linearToSrgb), post/ssao_apply.frag,
// post/dof_blur.frag and post/dof_compose.frag; keep the precisions in step with them.

#include <array>
#include <cmath>
#include <vector>

#include "half_float.h"

namespace jcf::stability {

using Vec3 = std::array<float, 3>;

inline float dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 normalize3(const Vec3& v) {
  float l = std::sqrt(dot3(v, v));
  return {v[0] / l, v[1] / l, v[2] / l};
}
inline Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// What jcfc bakes for a toon shader (surface_constants.cpp), in float as the shader gets it.
struct ToonConstants {
  float scale, bias, exponent, stepsOverNorm, normOverSteps;
};
inline ToonConstants toonConstants(double scale, double bias, double exponent, int steps) {
  double norm = std::pow(scale + bias, exponent);
  return {static_cast<float>(scale), static_cast<float>(bias), static_cast<float>(exponent),
          static_cast<float>(steps / norm), static_cast<float>(norm / steps)};
}

constexpr float kAmbient = 0.15f;
constexpr float kBrightnessCap = 128.0f;  // surface.frag: keeps 4 lights x colour 100 in fp16

// toonBand(): highp in the shader (range of (scale+bias)^exponent and its inverse).
inline float toonBand(const ToonConstants& t, float nDotL) {
  float base = std::fmax(t.scale * nDotL + t.bias, 0.0f);
  float shaped = t.exponent == 1.0f ? base : fpow(base, t.exponent);
  return std::fmin(t.normOverSteps * std::floor(t.stepsOverNorm * shaped), kBrightnessCap);
}

// The light slot and main(): lit = shade * colour (mediump), summed onto the ambient term,
// encoded by linearToSrgb (highp: float). One channel; albedo and light colour linear.
inline float linearToSrgb(float c) {
  float x = fclamp01(c);
  float t = 1.0f / std::sqrt(1.0f / std::sqrt(std::fmax(x, 0.0031308f)));
  float curve = -0.0648437802f +
                t * (0.198040778f + t * (1.117347f + t * (-0.32937187f + t * 0.0788557995f)));
  return x < 0.0031308f ? x * 12.92f : curve;
}

template <class M>
float encodeLit(M albedo, M shade, float lightColor) {
  M lit = shade * M(lightColor);
  M color = M(kAmbient) * albedo + lit;
  return linearToSrgb(toFloat(color));
}

template <class M>
float toonPixel(const ToonConstants& t, float nDotL, float albedo, float lightColor) {
  M a(albedo);
  M shade = toFloat(a) * toonBand(t, nDotL);  // shade(): a highp product, stored mediump
  return encodeLit<M>(a, shade, lightColor);
}

// basicBrdf() of surface.frag for one channel of albedo.
template <class M>
M basicBrdf(float smoothness, float metallic, M albedo, const Vec3& n, const Vec3& v,
            const Vec3& l) {
  const float pi = 3.14159265f;
  // Constant-folded in fp32 by the compiler; the literals then enter mediump arithmetic.
  float perceptual = 1.0f - smoothness;
  float alpha = std::fmax(perceptual * perceptual, 0.002f);
  float alpha2 = alpha * alpha;
  Vec3 h = normalize3({l[0] + v[0], l[1] + v[1], l[2] + v[2]});
  M nDotL = fmax(dot3(n, l), 0.0f);
  M nDotV = fmax(dot3(n, v), 1e-4f);
  float nDotH = std::fmax(dot3(n, h), 0.0f);
  M lDotH = fmax(dot3(l, h), 0.0f);
  // 1 - nDotH^2 as |n x h|^2, in highp: the mediump form cancels to 0 at the highlight.
  Vec3 nxh = cross3(n, h);
  float d = dot3(nxh, nxh) + nDotH * nDotH * alpha2;
  float distribution = alpha2 / (pi * d * d);
  M visibility = M(0.5f) / (nDotL * fsqrt(nDotV * nDotV * M(1.0f - alpha2) + M(alpha2)) +
                            nDotV * fsqrt(nDotL * nDotL * M(1.0f - alpha2) + M(alpha2)) + M(1e-5f));
  M f0 = albedo * M(metallic) + M(0.04f * (1.0f - metallic));
  M x = M(1.0f) - lDotH;
  M fresnel = f0 + (M(1.0f) - f0) * (x * x * x * x * x);
  M diffuse = albedo * M(1.0f - metallic);
  // highp operands make the product highp; capped before it is stored mediump.
  M specular =
      std::fmin(pi * distribution * toFloat(visibility) * toFloat(fresnel), kBrightnessCap);
  return (diffuse + specular) * nDotL;
}

template <class M>
float basicPixel(float smoothness, float metallic, float albedo, const Vec3& n, const Vec3& v,
                 const Vec3& l, float lightColor) {
  M a(albedo);
  return encodeLit<M>(a, basicBrdf<M>(smoothness, metallic, a, n, v, l), lightColor);
}

// ssao_apply.frag: B x B box of AO texels (already filtered), then colour * (1 - I * ao).
template <class M>
float ssaoApply(const std::vector<float>& aoTaps, float colour, float intensity) {
  M ao;
  if (aoTaps.size() == 1) {
    ao = aoTaps[0];
  } else {
    float sum = 0;  // highp: 256 taps of up to 1 outgrow fp16's 2^-11 steps
    for (float t : aoTaps) sum += t;
    ao = sum / static_cast<float>(aoTaps.size());
  }
  return toFloat(M(colour) * fclamp01(M(1.0f) - M(intensity) * ao));
}

// dof_blur.frag: one direction of the Gaussian, centre tap + symmetric pairs.
template <class M>
float dofBlur(const std::vector<float>& texels, const std::vector<std::array<float, 2>>& taps) {
  M acc = M(texels[0]) * M(taps[0][1]);
  for (std::size_t i = 1; i < taps.size(); ++i)
    acc = acc + (M(texels[2 * i - 1]) + M(texels[2 * i])) * M(taps[i][1]);
  return toFloat(acc);
}

// dof_compose.frag: far layer mixed over the sharp colour by wFar (highp), unpremultiplied.
template <class M>
float dofCompose(float sharp, float farRgb, float farAlpha, float wFar) {
  M s(sharp);
  M a(farAlpha);
  M unpremultiplied = a > M(0.0f) ? M(farRgb) / a : s;
  M result = s + (unpremultiplied - s) * M(wFar);
  return toFloat(result);
}

}  // namespace jcf::stability

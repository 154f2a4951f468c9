#version 310 es
#extension GL_EXT_control_flow_attributes : require
// The surface uber-shader of every scene object: ray-cast impostor (sphere or capped
// cylinder) + shading model (basic PBR or toon, Equation 2 of the paper) + outlines + up to
// four light slots with optional shadow maps. Every JCF decision is a specialization constant;
// after specialization only the chosen path is left. Ids: shader_src/README.md.

precision highp float;

// -- what is drawn --------------------------------------------------------------------------
layout(constant_id = 0) const bool ORTHOGRAPHIC = false;
layout(constant_id = 1) const int OBJECT_KIND = 0;   // 0 sphere (atom), 1 cylinder (connector)
layout(constant_id = 2) const int SHADING = 0;       // 0 basic, 1 toon
// 0 colour, 1 hull outline, 2 depth only, 3 geometry (depth, and the normal into location 0:
// the single-sampled prepass the post effects read under MSAA), 4 the hull's geometry (its
// depth, and "no surface" into location 0).
layout(constant_id = 3) const int PASS_MODE = 0;
layout(constant_id = 4) const bool WRITE_NORMAL = false;  // second output for SSAO
// MSAA: alpha = the share of the pixel inside the silhouette (alpha to coverage turns it into
// samples). Impostors discard per pixel, so without it MSAA would leave their edges jagged.
layout(constant_id = 5) const bool EDGE_COVERAGE = false;
// -- basic ----------------------------------------------------------------------------------
layout(constant_id = 10) const float SMOOTHNESS = 0.5;
layout(constant_id = 11) const float METALLIC = 0.0;
layout(constant_id = 12) const bool ALBEDO_OVERRIDE = false;
layout(constant_id = 13) const float ALBEDO_R = 1.0;  // linear
layout(constant_id = 14) const float ALBEDO_G = 1.0;
layout(constant_id = 15) const float ALBEDO_B = 1.0;
layout(constant_id = 16) const float AMBIENT = 0.15;
// -- toon: Equation 2 = NORM/s * floor(s/NORM * max(scale*n.l + bias, 0)^exponent) ------------
layout(constant_id = 20) const float TOON_SCALE = 0.5;
layout(constant_id = 21) const float TOON_BIAS = 0.5;
layout(constant_id = 22) const float TOON_EXPONENT = 1.0;
layout(constant_id = 23) const float TOON_STEPS_OVER_NORM = 4.0;  // s / (scale+bias)^exponent
layout(constant_id = 24) const float TOON_NORM_OVER_STEPS = 0.25; // (scale+bias)^exponent / s
layout(constant_id = 25) const float OUTLINE_BIAS = 0.0;           // 0 = no n.v outline
layout(constant_id = 26) const float OUTLINE_R = 0.0;              // linear
layout(constant_id = 27) const float OUTLINE_G = 0.0;
layout(constant_id = 29) const float OUTLINE_B = 0.0;
// -- light slots: SOURCE 0 off, 1 baked constants, 2 uniforms (movable) ----------------------
//    TYPE 0 point, 1 directional; SHADOW 0 none, 1 hard, 2 soft
layout(constant_id = 40) const int L0_SOURCE = 0;
layout(constant_id = 41) const int L0_TYPE = 1;
layout(constant_id = 42) const float L0_X = 0.0;
layout(constant_id = 43) const float L0_Y = 0.0;
layout(constant_id = 44) const float L0_Z = 1.0;
layout(constant_id = 45) const float L0_R = 1.0;
layout(constant_id = 46) const float L0_G = 1.0;
layout(constant_id = 47) const float L0_B = 1.0;
layout(constant_id = 48) const int L0_SHADOW = 0;
layout(constant_id = 49) const float L0_STRENGTH = 1.0;
layout(constant_id = 50) const int L1_SOURCE = 0;
layout(constant_id = 51) const int L1_TYPE = 1;
layout(constant_id = 52) const float L1_X = 0.0;
layout(constant_id = 53) const float L1_Y = 0.0;
layout(constant_id = 54) const float L1_Z = 1.0;
layout(constant_id = 55) const float L1_R = 1.0;
layout(constant_id = 56) const float L1_G = 1.0;
layout(constant_id = 57) const float L1_B = 1.0;
layout(constant_id = 58) const int L1_SHADOW = 0;
layout(constant_id = 59) const float L1_STRENGTH = 1.0;
layout(constant_id = 60) const int L2_SOURCE = 0;
layout(constant_id = 61) const int L2_TYPE = 1;
layout(constant_id = 62) const float L2_X = 0.0;
layout(constant_id = 63) const float L2_Y = 0.0;
layout(constant_id = 64) const float L2_Z = 1.0;
layout(constant_id = 65) const float L2_R = 1.0;
layout(constant_id = 66) const float L2_G = 1.0;
layout(constant_id = 67) const float L2_B = 1.0;
layout(constant_id = 68) const int L2_SHADOW = 0;
layout(constant_id = 69) const float L2_STRENGTH = 1.0;
layout(constant_id = 70) const int L3_SOURCE = 0;
layout(constant_id = 71) const int L3_TYPE = 1;
layout(constant_id = 72) const float L3_X = 0.0;
layout(constant_id = 73) const float L3_Y = 0.0;
layout(constant_id = 74) const float L3_Z = 1.0;
layout(constant_id = 75) const float L3_R = 1.0;
layout(constant_id = 76) const float L3_G = 1.0;
layout(constant_id = 77) const float L3_B = 1.0;
layout(constant_id = 78) const int L3_SHADOW = 0;
layout(constant_id = 79) const float L3_STRENGTH = 1.0;
// sin of the angular radius of the light a soft shadow stands for (self-shadow penumbra).
layout(constant_id = 83) const float SHADOW_SOFT_SIN = 0.05;
// -- per shadow-casting slot: 1 / map size (JCF shadow_map), and for soft shadows the
//    Vogel-disc PCF radius in map texels (the assumed light size, docs/accuracy.md "Shadows",
//    so it follows the map size) and its tap count (JCF shadow_taps)
layout(constant_id = 84) const float L0_SHADOW_TEXEL = 1.0 / 1024.0;
layout(constant_id = 85) const float L0_SHADOW_RADIUS = 6.0;
layout(constant_id = 86) const int L0_SHADOW_TAPS = 6;
layout(constant_id = 87) const float L1_SHADOW_TEXEL = 1.0 / 1024.0;
layout(constant_id = 88) const float L1_SHADOW_RADIUS = 6.0;
layout(constant_id = 89) const int L1_SHADOW_TAPS = 6;
layout(constant_id = 90) const float L2_SHADOW_TEXEL = 1.0 / 1024.0;
layout(constant_id = 91) const float L2_SHADOW_RADIUS = 6.0;
layout(constant_id = 92) const int L2_SHADOW_TAPS = 6;
layout(constant_id = 93) const float L3_SHADOW_TEXEL = 1.0 / 1024.0;
layout(constant_id = 94) const float L3_SHADOW_RADIUS = 6.0;
layout(constant_id = 95) const int L3_SHADOW_TAPS = 6;

layout(location = 0) in highp vec3 vViewPos;
layout(location = 1) in highp vec4 vPrimitiveA;  // sphere: centre, radius; cylinder: end A, radius
layout(location = 2) in highp vec3 vPrimitiveB;  // cylinder: end B
layout(location = 3) in mediump vec3 vColorA;
layout(location = 4) in mediump vec3 vColorB;

uniform highp mat4 uProj;
uniform highp vec4 uFrame;  // molecule centre in view space, bounding radius (light units)
// Movable light slots (SOURCE 2): position or direction in bounding radii, colour x intensity.
uniform highp vec3 uLight0Position;
uniform mediump vec3 uLight0Color;
uniform highp vec3 uLight1Position;
uniform mediump vec3 uLight1Color;
uniform highp vec3 uLight2Position;
uniform mediump vec3 uLight2Color;
uniform highp vec3 uLight3Position;
uniform mediump vec3 uLight3Color;
// Shadow-casting slots: view space -> shadow-map texture space [0,1]^3.
uniform highp mat4 uShadowMatrix0;
uniform highp mat4 uShadowMatrix1;
uniform highp mat4 uShadowMatrix2;
uniform highp mat4 uShadowMatrix3;
uniform highp sampler2DShadow uShadowMap0;
uniform highp sampler2DShadow uShadowMap1;
uniform highp sampler2DShadow uShadowMap2;
uniform highp sampler2DShadow uShadowMap3;

layout(location = 0) out mediump vec4 oColor;
layout(location = 1) out mediump vec4 oNormal;  // view-space normal * 0.5 + 0.5 (SSAO input)

struct Hit {
  highp float t;
  highp vec3 normal;
  mediump float endB;  // cylinders: 1 on the half towards end B
  // The ray's discriminant: > 0 inside the silhouette, 0 on it; a function of the ray alone
  // (not of where on the impostor it starts), so smooth across the quad for derivatives.
  highp float discriminant;
};

// Ray from the impostor's own surface (not the eye): keeps |origin - centre| about one radius,
// so the quadratic does not cancel catastrophically for molecules far from the camera.
// Single-exit functions throughout: early returns become do/while(false) after inlining
// (SPIRV-Tools merge-return), which some mobile drivers handle badly (Filament's notes).
bool raySphere(highp vec3 ro, highp vec3 rd, bool farSide, out Hit hit) {
  highp vec3 oc = ro - vPrimitiveA.xyz;
  highp float b = dot(oc, rd);
  highp float c = dot(oc, oc) - vPrimitiveA.w * vPrimitiveA.w;
  highp float h = b * b - c;
  highp float root = sqrt(max(h, 0.0));
  hit.t = farSide ? -b + root : -b - root;
  hit.normal = (oc + rd * hit.t) / vPrimitiveA.w;
  hit.endB = 0.0;
  hit.discriminant = h;
  return h >= 0.0;
}

bool rayCylinder(highp vec3 ro, highp vec3 rd, bool farSide, out Hit hit) {
  highp vec3 a = vPrimitiveA.xyz;
  highp float r = vPrimitiveA.w;
  highp vec3 ba = vPrimitiveB - a;
  highp vec3 oc = ro - a;
  highp float baba = dot(ba, ba);
  highp float bard = dot(ba, rd);
  highp float baoc = dot(ba, oc);
  highp float k2 = baba - bard * bard;
  highp float k1 = baba * dot(oc, rd) - baoc * bard;
  highp float k0 = baba * dot(oc, oc) - baoc * baoc - r * r * baba;
  highp float h = k1 * k1 - k2 * k0;
  highp float root = sqrt(max(h, 0.0));
  highp float t = (-k1 + (farSide ? root : -root)) / k2;
  highp float y = baoc + t * bard;
  bool body = y > 0.0 && y < baba;
  // Otherwise the cap at the end that the body hit overshot.
  highp float capT = ((y < 0.0 ? 0.0 : baba) - baoc) / bard;
  bool cap = !body && abs(k1 + k2 * capT) < root;
  hit.t = body ? t : capT;
  hit.normal = body ? (oc + t * rd - ba * (y / baba)) / r : ba * (sign(y) * inversesqrt(baba));
  hit.endB = body ? step(0.5 * baba, y) : (y < 0.0 ? 0.0 : 1.0);
  hit.discriminant = h;
  return (h >= 0.0 || EDGE_COVERAGE) && (body || cap);
}

// The share of the pixel inside the silhouette: the discriminant over its screen gradient is
// the signed distance to the silhouette in pixels, box-filtered over one pixel.
mediump float edgeCoverage(highp float discriminant) {
  highp vec2 gradient = vec2(dFdx(discriminant), dFdy(discriminant));
  highp float pixels = discriminant * inversesqrt(max(dot(gradient, gradient), 1e-30));
  return clamp(0.5 + pixels, 0.0, 1.0);
}

// The shadow maps span 2.1 bounding radii (runtime lightView: the sphere x 1.05), so a texel
// covers about 2.1 uFrame.w texel at the molecule, whatever the light type.
highp float shadowTexelSize(highp float texel) { return 2.1 * uFrame.w * texel; }

// Receiver bias in view space: the lookup moves along the normal (normal offset, growing
// with sin of the light angle) and towards the light (depth bias, growing with its tangent:
// the slope of the surface across one filter footprint). Both in texels of the map, scaled
// by the filter's reach, so no texel of the surface's own depth ever passes for an occluder.
highp vec3 shadowLookupPoint(int mode, highp float mapTexel, highp float radius, highp vec3 p,
                             highp vec3 n, highp vec3 l) {
  highp float texel = shadowTexelSize(mapTexel);
  highp float reach = mode == 1 ? 1.0 : radius + 1.0;
  highp float cosTheta = clamp(dot(n, l), 0.05, 1.0);
  highp float sinTheta = sqrt(1.0 - cosTheta * cosTheta);
  highp float tanTheta = sinTheta / cosTheta;
  return p + n * (1.5 * reach * texel * sinTheta) +
         l * (texel * (1.0 + reach * min(tanTheta, 4.0)));
}

// Spheres and cylinders are convex: a ray leaving the surface below its tangent plane meets
// the primitive itself. So where n.l < 0 the primitive shadows itself, exactly, whatever the
// map's bias lets through near the terminator; for a soft light, the share of its disc
// (angular radius asin SHADOW_SOFT_SIN) above the tangent plane: a circular segment.
mediump float selfVisibility(int mode, highp float nDotL) {
  if (mode == 1) return nDotL > 0.0 ? 1.0 : 0.0;
  highp float t = clamp(nDotL / SHADOW_SOFT_SIN, -1.0, 1.0);
  return 0.5 + (t * sqrt(1.0 - t * t) + asin(t)) / 3.14159265;
}

// A slot's map and filter arrive as its spec constants (`texel` = 1 / map size, `radius` the
// soft disc in texels, `taps`), so they fold once the slot's call is inlined.
mediump float shadowVisibility(int mode, highp float texel, highp float radius, int taps,
                               highp sampler2DShadow map, highp mat4 toShadow, highp vec3 p,
                               highp vec3 n, highp vec3 l) {
  highp vec4 s = toShadow * vec4(shadowLookupPoint(mode, texel, radius, p, n, l), 1.0);
  highp vec3 coord = s.xyz / s.w;
  mediump float visible = 0.0;
  if (mode == 1) {
    visible = texture(map, coord);  // one bilinear comparison: hardware 2x2 PCF
  } else {
    // A fixed Vogel (golden-angle) disc of `taps` bilinear comparisons: even density over
    // the disc with no per-pixel noise; positions fold to constants once the loop unrolls.
    // A literal bound (at most 16 taps) keeps the unspecialized shader's cost bounded.
    [[unroll]] for (int i = 0; i < 16; ++i) {
      if (i < taps) {
        highp float r = sqrt((float(i) + 0.5) / float(taps)) * radius;
        highp float a = 2.39996323 * float(i);
        highp vec2 o = r * texel * vec2(cos(a), sin(a));
        visible += texture(map, coord + vec3(o, 0.0));
      }
    }
    visible *= 1.0 / float(taps);
  }
  return min(visible, selfVisibility(mode, dot(n, l)));
}

// Any one light's brightness is capped here: x light colour (<= 100) x 4 lights stays inside
// mediump's range, so no fp16 infinity can meet a zero channel or shadow and give NaN.
const float BRIGHTNESS_CAP = 128.0;

// Equation 2 of the paper, with the base clamped (pow of a negative number is undefined).
// highp: (scale+bias)^exponent and its inverse span far beyond mediump's 2^-14..2^14, and a
// mediump pow moves band borders by 4 steps at exponent 64 (tests/stability).
highp float toonBand(highp float nDotL) {
  highp float base = max(TOON_SCALE * nDotL + TOON_BIAS, 0.0);
  highp float shaped = TOON_EXPONENT == 1.0 ? base : pow(base, TOON_EXPONENT);
  return min(TOON_NORM_OVER_STEPS * floor(TOON_STEPS_OVER_NORM * shaped), BRIGHTNESS_CAP);
}

const float PI = 3.14159265;

// Unity-Standard-like metallic/smoothness GGX with height-correlated Smith visibility.
mediump vec3 basicBrdf(mediump vec3 albedo, highp vec3 n, highp vec3 v, highp vec3 l) {
  mediump float perceptual = 1.0 - SMOOTHNESS;
  mediump float alpha = max(perceptual * perceptual, 0.002);
  mediump float alpha2 = alpha * alpha;
  highp vec3 h = normalize(l + v);
  mediump float nDotL = max(dot(n, l), 0.0);
  mediump float nDotV = max(dot(n, v), 1e-4);
  highp float nDotH = max(dot(n, h), 0.0);
  mediump float lDotH = max(dot(l, h), 0.0);
  // GGX's denominator nDotH^2 (alpha2 - 1) + 1 in highp, with 1 - nDotH^2 as |n x h|^2: in
  // mediump it cancels to 0 at the highlight (inf, then NaN against a zero light channel).
  highp vec3 nxh = cross(n, h);
  highp float d = dot(nxh, nxh) + nDotH * nDotH * alpha2;
  highp float distribution = alpha2 / (PI * d * d);
  mediump float visibility =
      0.5 / (nDotL * sqrt(nDotV * nDotV * (1.0 - alpha2) + alpha2) +
             nDotV * sqrt(nDotL * nDotL * (1.0 - alpha2) + alpha2) + 1e-5);
  // Not mix(0.04, albedo, METALLIC): as 0.04 + (albedo - 0.04) * METALLIC a dark metal's f0
  // cancels in mediump (2.4 steps at albedo 5/255); both terms here are positive.
  mediump vec3 f0 = albedo * METALLIC + vec3(0.04 * (1.0 - METALLIC));
  mediump float x = 1.0 - lDotH;
  mediump vec3 fresnel = f0 + (1.0 - f0) * (x * x * x * x * x);
  mediump vec3 diffuse = albedo * (1.0 - METALLIC);
  mediump vec3 specular = min(PI * distribution * visibility * fresnel, vec3(BRIGHTNESS_CAP));
  return (diffuse + specular) * nDotL;
}

mediump vec3 shade(mediump vec3 albedo, highp vec3 n, highp vec3 v, highp vec3 l) {
  return SHADING == 1 ? albedo * toonBand(dot(n, l)) : basicBrdf(albedo, n, v, l);
}

mediump vec3 lightSlot(int source, int type, highp vec3 baked, mediump vec3 bakedColor,
                       highp vec3 movable, mediump vec3 movableColor, int shadowMode,
                       float strength, highp float shadowTexel, highp float shadowRadius,
                       int shadowTaps, highp sampler2DShadow map, highp mat4 toShadow,
                       mediump vec3 albedo, highp vec3 p, highp vec3 n, highp vec3 v) {
  mediump vec3 lit = vec3(0.0);
  if (source == 0) return lit;  // folded away: source is a constant
  highp vec3 where = source == 1 ? baked : movable;
  mediump vec3 color = source == 1 ? bakedColor : movableColor;
  // Baked directions arrive normalized; movable ones may not be.
  highp vec3 l = type == 1 ? (source == 1 ? where : normalize(where))
                          : normalize(uFrame.xyz + where * uFrame.w - p);
  lit = shade(albedo, n, v, l) * color;
  if (shadowMode != 0)
    lit *= 1.0 - strength * (1.0 - shadowVisibility(shadowMode, shadowTexel, shadowRadius,
                                                    shadowTaps, map, toShadow, p, n, l));
  return lit;
}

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
  highp vec3 ro = vViewPos;
  highp vec3 rd = ORTHOGRAPHIC ? vec3(0.0, 0.0, -1.0) : normalize(vViewPos);
  bool farSide = PASS_MODE == 1 || PASS_MODE == 4;  // a hull is the enlarged back face
  Hit hit;
  bool found = OBJECT_KIND == 0 ? raySphere(ro, rd, farSide, hit) : rayCylinder(ro, rd, farSide, hit);
  // Derivatives before any discard (uniform control flow); a pixel whose centre lies up to
  // half a pixel outside the silhouette still covers part of it.
  mediump float coverage = EDGE_COVERAGE ? edgeCoverage(hit.discriminant) : 1.0;
  if (EDGE_COVERAGE) found = found || (OBJECT_KIND == 0 && coverage > 0.0);
  if (!found || coverage <= 0.0) discard;
  highp vec3 p = ro + rd * hit.t;
  highp vec4 clip = uProj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
  if (PASS_MODE == 2 || PASS_MODE == 4) {
    oColor = vec4(0.0);
  } else if (PASS_MODE == 3) {
    oColor = vec4(normalize(hit.normal) * 0.5 + 0.5, 1.0);
  } else if (PASS_MODE == 1) {
    oColor = vec4(outputColour(vec3(OUTLINE_R, OUTLINE_G, OUTLINE_B)), coverage);
    // An outline is no surface for SSAO, as in the geometry prepass (PASS_MODE 4).
    if (WRITE_NORMAL) oNormal = vec4(0.0);
  } else {
    highp vec3 n = normalize(hit.normal);
    highp vec3 v = -rd;
    mediump vec3 albedo = ALBEDO_OVERRIDE ? vec3(ALBEDO_R, ALBEDO_G, ALBEDO_B)
                          : OBJECT_KIND == 1 ? mix(vColorA, vColorB, hit.endB)
                                             : vColorA;
    mediump vec3 color = AMBIENT * albedo;
    color += lightSlot(L0_SOURCE, L0_TYPE, vec3(L0_X, L0_Y, L0_Z), vec3(L0_R, L0_G, L0_B),
                       uLight0Position, uLight0Color, L0_SHADOW, L0_STRENGTH, L0_SHADOW_TEXEL,
                       L0_SHADOW_RADIUS, L0_SHADOW_TAPS, uShadowMap0,
                       uShadowMatrix0, albedo, p, n, v);
    color += lightSlot(L1_SOURCE, L1_TYPE, vec3(L1_X, L1_Y, L1_Z), vec3(L1_R, L1_G, L1_B),
                       uLight1Position, uLight1Color, L1_SHADOW, L1_STRENGTH, L1_SHADOW_TEXEL,
                       L1_SHADOW_RADIUS, L1_SHADOW_TAPS, uShadowMap1,
                       uShadowMatrix1, albedo, p, n, v);
    color += lightSlot(L2_SOURCE, L2_TYPE, vec3(L2_X, L2_Y, L2_Z), vec3(L2_R, L2_G, L2_B),
                       uLight2Position, uLight2Color, L2_SHADOW, L2_STRENGTH, L2_SHADOW_TEXEL,
                       L2_SHADOW_RADIUS, L2_SHADOW_TAPS, uShadowMap2,
                       uShadowMatrix2, albedo, p, n, v);
    color += lightSlot(L3_SOURCE, L3_TYPE, vec3(L3_X, L3_Y, L3_Z), vec3(L3_R, L3_G, L3_B),
                       uLight3Position, uLight3Color, L3_SHADOW, L3_STRENGTH, L3_SHADOW_TEXEL,
                       L3_SHADOW_RADIUS, L3_SHADOW_TAPS, uShadowMap3,
                       uShadowMatrix3, albedo, p, n, v);
    if (SHADING == 1 && OUTLINE_BIAS > 0.0 && dot(n, v) < OUTLINE_BIAS)
      color = vec3(OUTLINE_R, OUTLINE_G, OUTLINE_B);
    oColor = vec4(outputColour(color), coverage);
    if (WRITE_NORMAL) oNormal = vec4(n * 0.5 + 0.5, 1.0);
  }
}

#version 310 es
// Present: the frame's linear colour (sRGB storage, resolved from the multisampled surfaces
// when no post effect runs) encoded into the output, which holds display values in RGBA8 for
// the app to read or blit. One fetch per pixel: the price of resolving in linear light.
// Contract: shader_src/post/README.md.
precision highp float;
precision highp int;

uniform highp sampler2D uColor;  // sRGB storage: the fetch decodes to light

in highp vec2 vUv;
layout(location = 0) out mediump vec4 oColor;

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

void main() { oColor = vec4(outputColour(texture(uColor, vUv).rgb), 1.0); }

// Normalized 1D Gaussian weights for the separable DoF blur.
#pragma once

#include <string>
#include <vector>

namespace jcf::effects {

// One-sided Gaussian: weights[0] is the centre tap, weights[i] (i >= 1) is used
// at offsets +i and -i, radius = ceil(3 * sigma). Normalized so that
// weights[0] + 2 * sum(weights[1..radius]) == 1 (computed in double).
// sigma <= 0 gives {1.0f} (no blur).
std::vector<float> gaussianWeights(float sigmaPixels);

// One tap of a symmetric blur: sample at +offset and -offset (texels) with
// |weight| each; the tap with offset 0 is sampled once.
struct BlurTap {
  float offset = 0.0f;
  float weight = 0.0f;
};

// Taps for the shader. With |bilinear| false: one tap per integer offset
// (radius + 1 taps). With |bilinear| true, neighbouring integer taps i, i+1
// (i = 1, 3, 5, ...) are folded into one linear-filtered tap at
// (i*w_i + (i+1)*w_{i+1}) / (w_i + w_{i+1}) with weight w_i + w_{i+1}
// (needs a LINEAR-filtered source): 1 + ceil(radius / 2) taps.
// Weights of the result still sum (centre + 2 * others) to 1.
std::vector<BlurTap> gaussianTaps(float sigmaPixels, bool bilinear);

// "vec2(offset,weight),vec2(...)" for -DDOF_NEAR_TAPS=... / -DDOF_FAR_TAPS=...
std::string glslTapList(const std::vector<BlurTap>& taps);

}  // namespace jcf::effects

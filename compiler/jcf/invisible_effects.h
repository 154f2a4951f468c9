#pragma once
// Settings that are valid and compile but leave an effect invisible or a setting inert (issue
// 13): a toon shader with one band, a post effect that changes no pixel, a light that lights
// nothing. Each is a warning that says what the picture will show and how to get the effect.

#include <string>

#include "jcf/diagnostic.h"
#include "jcf/json_document.h"
#include "jcf/model.h"

namespace jcf {

// Below this Gaussian sigma (output pixels) no neighbour moves an 8-bit colour by half a step:
// w1 / (1 + 2 w1) * 255 < 0.5 with w1 = exp(-1 / (2 sigma^2)).
inline constexpr double kInvisibleBlurSigma = 0.28;
// From this outline_bias on, n.v < outline_bias covers outline_bias^2 >= 81 % of a sphere's
// visible disc: the atoms are flat discs in the outline colour.
inline constexpr double kOutlineBiasCoversObject = 0.9;

// `config` must be the valid Config read from `document` (so /shaders/i and /lights/i are
// config.shaders[i] and config.lights[i]). Unused shaders are skipped: they already get a
// "defined but never used" warning.
void warnInvisibleEffects(const Config& config, const JsonDocument& document,
                          const std::string& fileName, Diagnostics& diagnostics);

}  // namespace jcf

#pragma once
// The JCFs of the sweep, as edits of the committed styles: Scientific plus one post effect
// (what is timed and costed), and the variants the errors are measured on (an over-lit white
// surface for SSAO, a perspective camera for DoF: see docs/accuracy.md).

#include <nlohmann/json.hpp>
#include <string>

namespace jcf::quality {

nlohmann::json loadStyle(const std::string& path);
// `style` with `effect` (a shader definition named "fx") as its only post effect.
nlohmann::json withPostEffect(nlohmann::json style, const nlohmann::json& effect);
nlohmann::json ssaoEffect(int samples, int blur, const std::string& resolution);
nlohmann::json dofEffect(const std::array<double, 4>& layers, double sigma,
                         const std::string& resolution);
// Scientific's surface made white and lit far past saturation from the viewer, so that
// output / scene colour is exactly 1 - applied occlusion.
nlohmann::json overLit(nlohmann::json style);
// Scientific under a 35 degree perspective camera (a thin lens needs one).
nlohmann::json perspective(nlohmann::json style);
// `style` with its first light moved to [1, 1.5, 2] (a light from the viewer throws shadows
// the camera cannot see) casting a `mode` ("hard" / "soft") shadow of strength 1 from a
// `mapSize` map, with `taps` for a soft one.
nlohmann::json withShadow(nlohmann::json style, const std::string& mode, int mapSize, int taps);

}  // namespace jcf::quality

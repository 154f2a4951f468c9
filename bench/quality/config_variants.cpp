#include "config_variants.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace jcf::quality {

nlohmann::json loadStyle(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return nlohmann::json::parse(s.str());
}

nlohmann::json withPostEffect(nlohmann::json style, const nlohmann::json& effect) {
  nlohmann::json fx = effect;
  fx["name"] = "fx";
  style["shaders"].push_back(fx);
  style["mapping"]["post_effects"] = nlohmann::json::array({"fx"});
  return style;
}

nlohmann::json ssaoEffect(int samples, int blur, const std::string& resolution) {
  return {{"shader", "ssaoPost"},
          {"properties", {{"samples", samples}, {"blur", blur}, {"resolution", resolution}}}};
}

nlohmann::json dofEffect(const std::array<double, 4>& layers, double sigma,
                         const std::string& resolution) {
  return {{"shader", "dofPost"},
          {"properties",
           {{"layers", {layers[0], layers[1], layers[2], layers[3]}},
            {"near_blur", sigma},
            {"far_blur", sigma},
            {"resolution", resolution}}}};
}

nlohmann::json overLit(nlohmann::json style) {
  for (auto& s : style["shaders"])
    if (s["shader"] == "basic")
      s["properties"] = {{"color", {255, 255, 255}}, {"smoothness", 0}, {"metallic", 0}};
  style["camera"]["bgcolor"] = {0, 0, 0};
  style["lights"] = nlohmann::json::array(
      {{{"type", "directional"}, {"position", {0, 0, 1}}, {"intensity", 50}}});
  return style;
}

nlohmann::json perspective(nlohmann::json style) {
  style["camera"]["orthographic"] = false;
  style["camera"]["fov"] = 35;
  return style;
}

nlohmann::json withShadow(nlohmann::json style, const std::string& mode, int mapSize, int taps) {
  nlohmann::json& light = style["lights"][0];
  light["position"] = {1, 1.5, 2};
  light["shadow"] = mode;
  light["strength"] = 1;
  light["shadow_map"] = mapSize;
  if (mode == "soft") light["shadow_taps"] = taps;
  return style;
}

}  // namespace jcf::quality

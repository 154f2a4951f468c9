#include "jcf/budget/profile.h"

#include <nlohmann/json.hpp>

#include "jcf/fileio/read_file.h"

namespace jcf::budget {

namespace {

using nlohmann::json;

// Reads a required positive number at obj[key]; records an error otherwise.
template <typename T>
void number(const json& obj, const char* section, const char* key, T& out,
            std::vector<std::string>& errors, bool required = true) {
  const std::string where = std::string(section) + "." + key;
  if (!obj.contains(key)) {
    if (required) errors.push_back("missing '" + where + "'");
    return;
  }
  const json& v = obj.at(key);
  if (!v.is_number()) {
    errors.push_back("'" + where + "' must be a number, got " + std::string(v.type_name()));
    return;
  }
  const double d = v.get<double>();
  if (!(d > 0)) {
    errors.push_back("'" + where + "' must be > 0, got " + v.dump());
    return;
  }
  out = static_cast<T>(d);
}

const json& section(const json& root, const char* key, std::vector<std::string>& errors) {
  static const json empty = json::object();
  if (!root.contains(key) || !root.at(key).is_object()) {
    errors.push_back("missing object '" + std::string(key) + "'");
    return empty;
  }
  return root.at(key);
}

}  // namespace

ProfileResult parseProfile(std::string_view text, const std::string& name) {
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded()) return {name + ": not valid JSON"};
  if (!root.is_object()) return {name + ": the profile must be a JSON object"};
  std::vector<std::string> errors;
  Profile p;
  if (root.contains("name") && root.at("name").is_string())
    p.name = root.at("name").get<std::string>();
  else
    errors.push_back("missing string 'name'");
  if (root.contains("gpuClass") && root.at("gpuClass").is_string())
    p.gpuClass = root.at("gpuClass").get<std::string>();
  else
    errors.push_back("missing string 'gpuClass'");

  if (root.contains("gpu")) {
    if (root.at("gpu").is_string() && !root.at("gpu").get<std::string>().empty())
      p.gpu = root.at("gpu").get<std::string>();
    else
      errors.push_back("'gpu' must be a non-empty string such as \"Mali-G57\"");
  }

  const json& t = section(root, "throughput", errors);
  number(t, "throughput", "fma", p.throughput.fma, errors);
  number(t, "throughput", "cvt", p.throughput.cvt, errors);
  number(t, "throughput", "sfu", p.throughput.sfu, errors);
  number(t, "throughput", "texture", p.throughput.texture, errors);
  number(t, "throughput", "loadStore", p.throughput.loadStore, errors);
  number(t, "throughput", "varying", p.throughput.varying, errors, /*required=*/false);
  if (t.contains("sharedArithmetic")) {
    if (t.at("sharedArithmetic").is_boolean())
      p.throughput.sharedArithmetic = t.at("sharedArithmetic").get<bool>();
    else
      errors.push_back("'throughput.sharedArithmetic' must be true or false");
  }

  const json& s = section(root, "stage", errors);
  number(s, "stage", "fragmentCycles", p.stage.fragmentCycles, errors);
  number(s, "stage", "vertexCycles", p.stage.vertexCycles, errors);
  number(s, "stage", "vertexUniformVectors", p.stage.vertexUniformVectors, errors);
  number(s, "stage", "fragmentUniformVectors", p.stage.fragmentUniformVectors, errors);
  number(s, "stage", "varyingVectors", p.stage.varyingVectors, errors);
  number(s, "stage", "samplers", p.stage.samplers, errors);
  number(s, "stage", "drawBuffers", p.stage.drawBuffers, errors);
  number(s, "stage", "uniformBlockSize", p.stage.uniformBlockSize, errors);

  const json& f = section(root, "frame", errors);
  number(f, "frame", "fragmentCyclesPerPixel", p.frame.fragmentCyclesPerPixel, errors);
  number(f, "frame", "textureSamplesPerPixel", p.frame.textureSamplesPerPixel, errors);
  number(f, "frame", "referenceWidth", p.frame.referenceWidth, errors);
  number(f, "frame", "referenceHeight", p.frame.referenceHeight, errors);
  number(f, "frame", "surfaceOverdraw", p.frame.surfaceOverdraw, errors);
  number(f, "frame", "msaa", p.frame.msaa, errors, /*required=*/false);
  if (p.frame.msaa != 1 && p.frame.msaa != 2 && p.frame.msaa != 4)
    errors.push_back("'frame.msaa' must be 1, 2 or 4 (samples per pixel), got " +
                     std::to_string(p.frame.msaa));

  number(f, "frame", "minimumFps", p.frame.minimumFps, errors, /*required=*/false);

  const json& d = section(root, "device", errors);
  number(d, "device", "cores", p.device.cores, errors);
  number(d, "device", "clockMHz", p.device.clockMHz, errors);
  number(d, "device", "bandwidthGBps", p.device.bandwidthGBps, errors);
  if (d.contains("bandwidthSource") && d.at("bandwidthSource").is_string() &&
      !d.at("bandwidthSource").get<std::string>().empty())
    p.device.bandwidthSource = d.at("bandwidthSource").get<std::string>();
  else
    errors.push_back("missing string 'device.bandwidthSource' (where the bandwidth comes from)");

  if (root.contains("precisionWarningsAreErrors")) {
    if (root.at("precisionWarningsAreErrors").is_boolean())
      p.precisionWarningsAreErrors = root.at("precisionWarningsAreErrors").get<bool>();
    else
      errors.push_back("'precisionWarningsAreErrors' must be true or false");
  }
  static const char* known[] = {"name",        "gpuClass",   "gpu",
                                "description", "throughput", "stage",
                                "frame",       "device",     "precisionWarningsAreErrors",
                                "sources"};
  for (const auto& [key, value] : root.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) errors.push_back("unknown key '" + key + "'");
  }
  if (!errors.empty()) {
    std::string msg = name + ":";
    for (const auto& e : errors) msg += " " + e + ";";
    msg.pop_back();
    return {msg};
  }
  return {p};
}

ProfileResult loadProfile(const std::string& path) {
  std::string text;
  // A profile is a few hundred bytes of JSON; 1 MiB bounds whatever path is given.
  if (std::string e = fileio::readFileLimited(path, 1u << 20, text); !e.empty())
    return {path + ": " + e};
  return parseProfile(text, path);
}

}  // namespace jcf::budget

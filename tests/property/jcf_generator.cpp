#include "jcf_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "jcf/validate.h"
#include "seeded_random.h"

namespace jcf::property {
namespace {

using json = nlohmann::json;

// How often an optional key is written out; the rest of the time it takes its default.
constexpr double kKeyPresent = 0.6;
// How often a number is one of its edge values rather than a random interior one.
constexpr double kEdgeValue = 0.4;
// How often a value from the costly end of a range is drawn. jcfc unrolls the SSAO kernel and
// the blur loops, so its compile time grows faster than linearly there (in-process, about
// 3.5 s for 256 SSAO samples against 0.2 s for 16): drawn this rarely, the ctest run of 100
// configs stays short, and the soak still reaches those values hundreds of times.
constexpr double kCostlyValue = 0.04;

struct Interval {
  double lo, hi;
  bool loOpen = false, hiOpen = false;
  bool contains(double v) const {
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
};

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : random_(seed) {}

  json config() {
    json jcf = json::object();
    if (random_.chance(0.8)) jcf["camera"] = camera();
    buildShadersAndMapping(jcf);
    double lightsChoice = random_.unit();
    if (lightsChoice < 0.1) return jcf;  // no "lights" key: a warning, still valid
    json lights = json::array();
    if (lightsChoice >= 0.2) {
      int count = random_.between(1, static_cast<int>(kMaxLights));
      for (int i = 0; i < count; ++i) lights.push_back(light());
    }
    jcf["lights"] = std::move(lights);
    return jcf;
  }

 private:
  // ---- values --------------------------------------------------------------------------
  // An edge value, or a random one inside `range`, rounded to 3 decimals to stay readable when
  // the rounding keeps it inside.
  double number(const std::vector<double>& edges, Interval range) {
    if (random_.chance(kEdgeValue)) return random_.pick(edges);
    double v = random_.uniform(range.lo, range.hi);
    double rounded = std::round(v * 1000) / 1000;
    if (range.contains(rounded)) return rounded;
    return range.contains(v) ? v : edges.front();
  }
  int integer(const std::vector<int>& edges, int lo, int hi) {
    return random_.chance(kEdgeValue) ? random_.pick(edges) : random_.between(lo, hi);
  }
  // Like integer() and number(), but values above `cheapHi` (up to and including the maximum `hi`)
  // only kCostlyValue of the time.
  int costlyIntegerAbove(const std::vector<int>& edges, int lo, int cheapHi, int hi) {
    if (random_.chance(kCostlyValue))
      return random_.chance(0.5) ? hi : random_.between(cheapHi, hi);
    return integer(edges, lo, cheapHi);
  }
  double costlyNumberAbove(const std::vector<double>& edges, Interval cheap, double hi) {
    if (random_.chance(kCostlyValue))
      return random_.chance(0.5) ? hi : number({hi}, {cheap.hi, hi});
    return number(edges, cheap);
  }
  json colour() {
    double choice = random_.unit();
    if (choice < 0.15) return {0, 0, 0};
    if (choice < 0.3) return {255, 255, 255};
    return {random_.between(0, 255), random_.between(0, 255), random_.between(0, 255)};
  }
  std::array<double, 3> vector(const std::vector<std::array<double, 3>>& edges, double extent) {
    if (random_.chance(kEdgeValue)) return random_.pick(edges);
    std::array<double, 3> v{};
    for (double& c : v) c = std::round(random_.uniform(-extent, extent) * 1000) / 1000;
    return v;
  }
  static json toJson(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }
  bool present() { return random_.chance(kKeyPresent); }

  // ---- camera --------------------------------------------------------------------------
  // The validator's test: |d x u| / (|d| |u|) must reach 1e-3.
  static bool acrossEachOther(const std::array<double, 3>& d, const std::array<double, 3>& u) {
    std::array<double, 3> c{d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
                            d[0] * u[1] - d[1] * u[0]};
    double lengths = std::sqrt((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) *
                               (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
    if (lengths == 0) return false;  // a zero vector is an error of its own
    return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / lengths >= 1e-3;
  }

  json camera() {
    json c = json::object();
    if (random_.chance(0.7)) c["orthographic"] = random_.chance(0.5);
    if (present()) c["bgcolor"] = colour();
    if (present()) c["fov"] = number({0.01, 179.999, 40, 1, 90}, {0.01, 180, false, true});
    if (present()) c["margin"] = number({1, 10, 1.1}, {1, 10});
    // Unset: the profile's count (4 in every shipped profile), halved while over budget.
    if (present()) c["msaa"] = random_.pick(std::vector<int>{1, 2, 4});
    const std::vector<std::array<double, 3>> axes{{0, 0, -1}, {0, 0, 1},  {1, 0, 0},
                                                  {0, 1, 0},  {0, -1, 0}, {1e-3, 0, 0}};
    const std::array<double, 3> defaultDirection{0, 0, -1}, defaultUp{0, 1, 0};
    bool hasDirection = random_.chance(0.3), hasUp = random_.chance(0.3);
    for (int attempt = 0; attempt < 16 && (hasDirection || hasUp); ++attempt) {
      std::array<double, 3> d = hasDirection ? vector(axes, 1) : defaultDirection;
      std::array<double, 3> u = hasUp ? vector(axes, 1) : defaultUp;
      if (!acrossEachOther(d, u)) continue;
      if (hasDirection) c["direction"] = toJson(d);
      if (hasUp) c["up"] = toJson(u);
      break;
    }
    return c;
  }

  // ---- shaders -------------------------------------------------------------------------
  json basic() {
    json p = json::object();
    if (present()) p["smoothness"] = number({0, 1, 0.5}, {0, 1});
    if (present()) p["metallic"] = number({0, 1}, {0, 1});
    if (present()) p["color"] = colour();
    return p;
  }

  json toon() {
    json p = json::object();
    // scale + bias > 0 and (scale + bias)^exponent in [1e-30, 1e30]; drawn until both hold.
    for (int attempt = 0; attempt < 32; ++attempt) {
      bool hasScale = present(), hasBias = present(), hasExponent = present();
      double scale = hasScale ? number({-100, 100, 0, 1, 0.5, -0.5}, {-100, 100}) : 0.5;
      double bias = hasBias ? number({-100, 100, 0, 1, 0.5, -0.5}, {-100, 100}) : 0.5;
      double exponent = hasExponent ? number({1e-3, 64, 1, 0.5, 2}, {0, 64, true, false}) : 1;
      double norm = std::pow(scale + bias, exponent);
      if (scale + bias <= 0 || !(norm >= 1e-30 && norm <= 1e30)) continue;
      if (hasScale) p["scale"] = scale;
      if (hasBias) p["bias"] = bias;
      if (hasExponent) p["exponent"] = exponent;
      break;
    }
    if (present()) p["steps"] = integer({1, 256, 4, 2}, 1, 256);
    if (present()) p["color"] = colour();
    if (present()) p["outline_bias"] = number({0, 0.999, 0.25, 0.5}, {0, 1, false, true});
    if (present()) p["hull_size"] = number({0, 1, 0.45}, {0, 1});
    if (present()) p["albedo"] = colour();
    return p;
  }

  json ssao() {
    json p = json::object();
    if (present()) p["samples"] = costlyIntegerAbove({1, 16, 2}, 1, 32, 256);
    bool hasRadius = present();
    double radius = hasRadius ? number({1e-6, 100, 1, 0.025}, {0, 100, true, false}) : 1;
    if (hasRadius) p["radius"] = radius;
    if (present()) p["intensity"] = number({0, 10, 1}, {0, 10});
    // bias must stay below radius; the default 0.025 does not when radius is that small.
    if (present() || radius <= 0.025) {
      double bias = random_.chance(kEdgeValue) ? 0.0 : radius * random_.uniform(0, 0.999);
      p["bias"] = bias < radius ? bias : 0.0;
    }
    if (present()) p["blur"] = costlyIntegerAbove({0, 4, 1}, 0, 6, 16);
    if (present()) p["noise_size"] = integer({1, 16, 4}, 1, 16);
    if (present()) p["resolution"] = random_.chance(0.5) ? "full" : "half";
    return p;
  }

  json layers() {
    static const std::vector<std::array<double, 4>> edges{
        {0, 0, 0.7, 0.9},     {0, 0, 1, 1}, {0, 0, 0, 0}, {1, 1, 1, 1},
        {0.5, 0.5, 0.5, 0.5}, {0, 1, 1, 1}, {0, 0, 0, 1}};
    std::array<double, 4> tr{};
    if (random_.chance(kEdgeValue)) {
      tr = random_.pick(edges);
    } else {
      for (double& b : tr) b = std::round(random_.unit() * 1000) / 1000;
      std::sort(tr.begin(), tr.end());
      for (std::size_t i = 1; i < 4; ++i)
        if (random_.chance(0.25)) tr[i] = tr[i - 1];  // zero-width layers
    }
    json borders = {tr[0], tr[1], tr[2], tr[3]};
    if (random_.chance(0.3)) return json::array({borders});  // the paper's [[...]] form
    return borders;
  }

  json dof() {
    json p = json::object();
    if (present()) p["layers"] = layers();
    if (present()) p["near_blur"] = costlyNumberAbove({0, 4, 1}, {0, 8}, 32);
    if (present()) p["far_blur"] = costlyNumberAbove({0, 4, 1}, {0, 8}, 32);
    if (present()) p["resolution"] = random_.chance(0.5) ? "full" : "half";
    return p;
  }

  // A definition of `kind` named after it; "properties" is omitted, empty or filled.
  json definition(const std::string& kind) {
    json d = {{"name", kind + "_" + std::to_string(nextName_++)}, {"shader", kind}};
    if (random_.chance(0.15)) return d;
    json p = kind == "basic"      ? basic()
             : kind == "toon"     ? toon()
             : kind == "ssaoPost" ? ssao()
                                  : dof();
    d["properties"] = std::move(p);
    return d;
  }

  std::string surfaceKind() { return random_.chance(0.5) ? "basic" : "toon"; }
  std::string postKind() { return random_.chance(0.5) ? "ssaoPost" : "dofPost"; }

  void buildShadersAndMapping(json& jcf) {
    json shaders = json::array();
    json mapping = json::object();
    double objects = random_.unit();
    bool atom = objects < 0.8, connector = objects >= 0.2;  // at least one is mapped
    json first = definition(surfaceKind());
    std::string firstName = first["name"].get<std::string>();
    shaders.push_back(std::move(first));
    if (atom) mapping["atom"] = firstName;
    if (connector) {
      if (atom && random_.chance(0.5)) {
        json second = definition(surfaceKind());
        mapping["connector"] = second["name"];
        shaders.push_back(std::move(second));
      } else {
        mapping["connector"] = firstName;
      }
    }
    int chainLength = random_.between(0, 3);
    std::vector<std::string> postNames;
    for (int i = 0; i < chainLength; ++i) {
      // A new definition, or (repeats are allowed: a warning) one already in the chain.
      if (postNames.empty() || random_.chance(0.7)) {
        json effect = definition(postKind());
        postNames.push_back(effect["name"].get<std::string>());
        shaders.push_back(std::move(effect));
      }
    }
    json chain = json::array();
    for (int i = 0; i < chainLength; ++i) chain.push_back(random_.pick(postNames));
    if (chainLength > 0 || random_.chance(0.5)) mapping["post_effects"] = std::move(chain);
    int unused = random_.between(0, 2);  // defined but never used: a warning
    for (int i = 0; i < unused; ++i)
      shaders.push_back(definition(random_.chance(0.5) ? surfaceKind() : postKind()));
    // Fisher-Yates: definitions in any order.
    for (std::size_t i = shaders.size(); i > 1; --i)
      std::swap(shaders[i - 1], shaders[static_cast<std::size_t>(random_.below(i))]);
    jcf["shaders"] = std::move(shaders);
    jcf["mapping"] = std::move(mapping);
  }

  // ---- lights --------------------------------------------------------------------------
  json light() {
    bool directional = random_.chance(0.5);
    json l = {{"type", directional ? "directional" : "point"}};
    std::string shadow = "none";
    if (random_.chance(0.7)) {
      shadow = random_.pick(std::vector<std::string>{"none", "hard", "soft"});
      l["shadow"] = shadow;
    }
    std::array<double, 3> p{};
    if (directional) {
      do {
        p = vector({{0, 0, 1}, {-1, 1, 2}, {1e-3, 0, 0}, {0, -1, 0}}, 5);
      } while (p[0] == 0 && p[1] == 0 && p[2] == 0);
    } else {
      p = vector({{0, 0, 0}, {2, 2, 2}, {0, 0, 1}, {0, 0, 1.001}, {3, -1, 2}}, 5);
      // A shadow-casting point light must be outside the bounding sphere (|p| > 1).
      double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      if (shadow != "none" && length <= 1) {
        if (length == 0) p = {0, 0, 1};
        double grow = 1.5 / (length == 0 ? 1 : length);
        for (double& c : p) c *= grow;
      }
    }
    l["position"] = toJson(p);
    if (present()) l["color"] = colour();
    if (present()) l["intensity"] = number({0, 100, 1}, {0, 100});
    if (present()) l["strength"] = number({0, 1, 0.5}, {0, 1});  // a warning without shadow
    if (random_.chance(0.5)) l["movable"] = random_.chance(0.5);
    if (shadow != "none" && present())
      l["shadow_map"] = random_.pick(std::vector<int>{256, 512, 1024, 2048});
    if (shadow == "soft" && present()) l["shadow_taps"] = integer({1, 16}, 1, 16);
    return l;
  }

  SeededRandom random_;
  int nextName_ = 0;
};

}  // namespace

nlohmann::json generateJcf(std::uint64_t seed) { return Generator(seed).config(); }

}  // namespace jcf::property

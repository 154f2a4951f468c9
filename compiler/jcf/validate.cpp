#include "jcf/validate.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "jcf/fileio/read_file.h"
#include "jcf/invisible_effects.h"
#include "jcf/number_text.h"
#include "jcf/suggest.h"

namespace jcf {
namespace {

using json = nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Below this the framing distance (radius / sin(fov / 2)) is so far that 32-bit view-space
// positions lose the molecule's depth range; 0.01 degrees still covers what an
// orthographic camera does (tests/render/hull_framing_test.cpp NarrowestFov).
constexpr double kMinFovDegrees = 0.01;

std::string formatNumber(double v) { return shortestNumber(v); }

// An interval with open or closed ends, printed the way the docs write it.
struct Range {
  double lo = -kInf, hi = kInf;
  bool loOpen = false, hiOpen = false;

  bool contains(double v) const {
    bool aboveLo = loOpen ? v > lo : v >= lo;
    bool belowHi = hiOpen ? v < hi : v <= hi;
    return aboveLo && belowHi;
  }
  std::string describe() const {
    if (hi == kInf) return (loOpen ? "> " : ">= ") + formatNumber(lo);
    if (lo == -kInf) return (hiOpen ? "< " : "<= ") + formatNumber(hi);
    return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hiOpen ? ")" : "]");
  }
};

Range closed(double lo, double hi) { return {lo, hi, false, false}; }
Range atLeast(double lo) { return {lo, kInf, false, true}; }

std::string describeJson(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::string: {
      std::string s = v.dump();
      return s.size() > 40 ? "a string" : s;
    }
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_float: {
      // Keep the decimal point the designer wrote: "got 1.0" explains why 1.0 is no integer.
      double d = v.get<double>();
      std::string text = formatNumber(d);
      if (std::isfinite(d) && text.find_first_of(".e") == std::string::npos) text += ".0";
      return text;
    }
    default: {
      std::string s = v.dump();
      return s;
    }
  }
}

std::vector<std::string> toStrings(std::initializer_list<std::string_view> words) {
  return {words.begin(), words.end()};
}

// Where a key may appear, and where each key may appear instead (for "belongs to" hints).
struct PropertySchema {
  ShaderKind kind;
  std::vector<std::string> keys;
};

const std::vector<PropertySchema>& propertySchemas() {
  static const std::vector<PropertySchema> schemas{
      {ShaderKind::Basic, toStrings({"smoothness", "metallic", "color"})},
      {ShaderKind::Toon, toStrings({"scale", "bias", "exponent", "steps", "color", "outline_bias",
                                    "hull_size", "albedo"})},
      {ShaderKind::SsaoPost,
       toStrings({"samples", "radius", "intensity", "bias", "blur", "noise_size", "resolution"})},
      {ShaderKind::DofPost, toStrings({"layers", "near_blur", "far_blur", "resolution"})},
  };
  return schemas;
}

const std::vector<std::string>& keysOf(ShaderKind kind) {
  for (const auto& s : propertySchemas())
    if (s.kind == kind) return s.keys;
  static const std::vector<std::string> none;
  return none;
}

class ConfigReader {
 public:
  ConfigReader(const JsonDocument& doc, const std::string& file, Diagnostics& diags)
      : doc_(doc), file_(file), diags_(diags) {}

  std::optional<Config> read() {
    const json& root = doc_.root;
    if (!root.is_object()) {
      error("", "expected the JCF to be a JSON object { ... }, got " + describeJson(root),
            "a JCF starts with { and has the keys \"camera\", \"mapping\", \"shaders\", "
            "\"lights\"");
      return std::nullopt;
    }
    Config config;
    checkKeys(root, "", toStrings({"camera", "mapping", "shaders", "lights"}), "a JCF");
    if (const json* camera = member(root, "", "camera"))
      readCamera(*camera, "/camera", config.camera);
    if (const json* shaders = require(root, "", "shaders", "the list of shader definitions"))
      readShaders(*shaders, "/shaders", config.shaders);
    if (const json* lights = member(root, "", "lights")) readLights(*lights, "/lights", config);
    const json* lightsValue = member(root, "", "lights");
    if (!lightsValue || (lightsValue->is_array() && lightsValue->empty()))
      warning(member(root, "", "lights") ? "/lights" : "",
              "no lights: surfaces are lit by the ambient term only and will look flat",
              "add a light, e.g. {\"type\": \"directional\", \"position\": [1, 1, 1]}");
    if (const json* mapping = require(root, "", "mapping", "which shader each object uses"))
      readMapping(*mapping, "/mapping", config);
    if (!unresolvedReference_) warnUnused(config);
    if (diags_.hasErrors()) return std::nullopt;
    // Needs the whole valid config: whether an effect shows can depend on other settings.
    warnInvisibleEffects(config, doc_, file_, diags_);
    return config;
  }

 private:
  // ---- reporting -------------------------------------------------------------------------
  void report(Severity s, const std::string& pointer, SourcePosition at, std::string message,
              std::string fix) {
    diags_.add({s, file_, at, pointer, std::move(message), std::move(fix)});
  }
  void error(const std::string& pointer, std::string message, std::string fix = {}) {
    report(Severity::Error, pointer, doc_.positionOf(pointer), std::move(message), std::move(fix));
  }
  void warning(const std::string& pointer, std::string message, std::string fix = {}) {
    report(Severity::Warning, pointer, doc_.positionOf(pointer), std::move(message),
           std::move(fix));
  }

  static std::string child(const std::string& pointer, std::string_view key) {
    return pointer + "/" + escapePointerToken(key);
  }
  static std::string child(const std::string& pointer, std::size_t index) {
    return pointer + "/" + std::to_string(index);
  }

  // ---- structure -------------------------------------------------------------------------
  const json* member(const json& object, const std::string&, std::string_view key) const {
    if (!object.is_object()) return nullptr;
    auto it = object.find(std::string(key));
    return it == object.end() ? nullptr : &*it;
  }

  const json* require(const json& object, const std::string& pointer, std::string_view key,
                      std::string_view what) {
    const json* value = member(object, pointer, key);
    if (!value)
      error(pointer,
            "missing required key \"" + std::string(key) + "\" (" + std::string(what) + ")",
            "add \"" + std::string(key) + "\" to this object; docs/jcf.md lists every key");
    return value;
  }

  bool expectObject(const json& v, const std::string& pointer, std::string_view what) {
    if (v.is_object()) return true;
    error(pointer,
          "expected " + std::string(what) + " as an object { ... }, got " + describeJson(v));
    return false;
  }

  bool expectArray(const json& v, const std::string& pointer, std::string_view what) {
    if (v.is_array()) return true;
    error(pointer,
          "expected " + std::string(what) + " as an array [ ... ], got " + describeJson(v));
    return false;
  }

  // Unknown keys are errors: a misspelt key silently ignored is a wrong picture.
  void checkKeys(const json& object, const std::string& pointer,
                 const std::vector<std::string>& allowed, std::string_view where,
                 std::optional<ShaderKind> kind = std::nullopt) {
    for (const auto& [key, value] : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string keyPointer = child(pointer, key);
      std::string fix;
      if (auto match = closestMatch(key, allowed)) {
        fix = "did you mean \"" + *match + "\"?";
      } else if (kind) {
        for (const auto& schema : propertySchemas())
          if (schema.kind != *kind &&
              std::find(schema.keys.begin(), schema.keys.end(), key) != schema.keys.end()) {
            fix = "\"" + key + "\" is a property of " + std::string(toString(schema.kind)) +
                  " shaders; " + std::string(toString(*kind)) + " takes: " + joinQuoted(allowed);
            break;
          }
      }
      if (fix.empty()) fix = "the keys allowed here are " + joinQuoted(allowed);
      report(Severity::Error, keyPointer, doc_.keyPositionOf(keyPointer),
             "unknown key \"" + key + "\" in " + std::string(where), fix);
    }
  }

  // ---- scalars ---------------------------------------------------------------------------
  void readBool(const json& object, const std::string& pointer, std::string_view key, bool& out) {
    const json* v = member(object, pointer, key);
    if (!v) return;
    if (!v->is_boolean()) {
      error(child(pointer, key), "expected true or false, got " + describeJson(*v),
            v->is_string() ? "write true or false without quotes" : "");
      return;
    }
    out = v->get<bool>();
  }

  bool readNumberValue(const json& v, const std::string& pointer, Range range, double& out,
                       std::string_view unit = {}) {
    if (!v.is_number()) {
      error(pointer, "expected a number " + range.describe() + ", got " + describeJson(v),
            v.is_string() ? "write the number without quotes" : "");
      return false;
    }
    double d = v.get<double>();
    const auto expected = [&] {
      return "expected a number " + range.describe() +
             (unit.empty() ? "" : " " + std::string(unit)) + ", got " + describeJson(v);
    };
    if (!std::isfinite(d)) {
      error(pointer, "expected a finite number " + range.describe() + ", got " + v.dump(),
            "the number is too large to represent");
      return false;
    }
    if (d != 0 && std::abs(d) < std::numeric_limits<float>::min()) {
      // Bundles store 32-bit floats: this would arrive as 0 or a subnormal whose reciprocal
      // overflows, and the picture would silently change (a zero fov draws only background).
      error(
          pointer,
          expected() + ", which is below 32-bit floating point's smallest normal number (1.2e-38)",
          "write 0 where the range allows it, or a value of magnitude at least 1.2e-38");
      return false;
    }
    if (!range.contains(d)) {
      error(pointer, expected(), "");
      return false;
    }
    out = d;
    return true;
  }

  bool readNumber(const json& object, const std::string& pointer, std::string_view key, Range range,
                  double& out, std::string_view unit = {}) {
    const json* v = member(object, pointer, key);
    return v && readNumberValue(*v, child(pointer, key), range, out, unit);
  }

  // Integers must be written as integers: 4, not 4.0 (a decimal point suggests a mistake).
  bool readInt(const json& object, const std::string& pointer, std::string_view key, int lo, int hi,
               int& out) {
    const json* v = member(object, pointer, key);
    if (!v) return false;
    std::string p = child(pointer, key);
    std::string expected = "expected an integer " + closed(lo, hi).describe();
    if (v->is_number_float()) {
      double d = v->get<double>();
      error(p, expected + ", got " + describeJson(*v),
            std::isfinite(d) && d == std::floor(d) && std::abs(d) < 1e9
                ? "write " + formatNumber(d) + " without the decimal point"
                : "use a whole number");
      return false;
    }
    if (!v->is_number()) {
      error(p, expected + ", got " + describeJson(*v),
            v->is_string() ? "write the number without quotes" : "");
      return false;
    }
    bool inRange = v->is_number_unsigned()
                       ? v->get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)
                       : v->get<std::int64_t>() >= lo && v->get<std::int64_t>() <= hi;
    if (v->is_number_unsigned() &&
        v->get<std::uint64_t>() < static_cast<std::uint64_t>(std::max(lo, 0)))
      inRange = false;
    if (!inRange) {
      error(p, expected + ", got " + v->dump());
      return false;
    }
    out = static_cast<int>(v->get<std::int64_t>());
    return true;
  }

  // Picks one of `options` (exact, case-sensitive); `out` is set to its index.
  bool readEnum(const json& object, const std::string& pointer, std::string_view key,
                const std::vector<std::string>& options, std::size_t& out) {
    const json* v = member(object, pointer, key);
    if (!v) return false;
    return readEnumValue(*v, child(pointer, key), options, out);
  }

  bool readEnumValue(const json& v, const std::string& p, const std::vector<std::string>& options,
                     std::size_t& out) {
    if (!v.is_string()) {
      error(p, "expected one of " + joinQuoted(options) + ", got " + describeJson(v));
      return false;
    }
    const std::string& s = v.get_ref<const std::string&>();
    for (std::size_t i = 0; i < options.size(); ++i)
      if (options[i] == s) {
        out = i;
        return true;
      }
    auto match = closestMatch(s, options);
    error(p, "unknown value \"" + s + "\"; expected one of " + joinQuoted(options),
          match ? "did you mean \"" + *match + "\"?" : "");
    return false;
  }

  // [r, g, b] as integers 0..255 (sRGB); any decimal point is rejected so that a 0..1 colour
  // is never silently read as almost black.
  bool readColor(const json& object, const std::string& pointer, std::string_view key, Rgb8& out) {
    const json* v = member(object, pointer, key);
    if (!v) return false;
    std::string p = child(pointer, key);
    const std::string fix = "a colour is [r, g, b] with integers 0..255, e.g. [255, 128, 0]";
    if (!v->is_array() || v->size() != 3) {
      error(p,
            v->is_array()
                ? "expected 3 colour components [r, g, b], got " + std::to_string(v->size())
                : "expected a colour [r, g, b], got " + describeJson(*v),
            fix);
      return false;
    }
    bool ok = true;
    std::uint8_t rgb[3]{};
    bool looksUnit = true;
    for (const auto& c : *v)
      looksUnit = looksUnit && c.is_number() && c.get<double>() >= 0 && c.get<double>() <= 1;
    for (std::size_t i = 0; i < 3; ++i) {
      const json& c = (*v)[i];
      std::string cp = child(p, i);
      if (c.is_number_integer() && c.get<std::int64_t>() >= 0 && c.get<std::int64_t>() <= 255) {
        rgb[i] = static_cast<std::uint8_t>(c.get<std::int64_t>());
        continue;
      }
      ok = false;
      std::string got = describeJson(c);
      if (c.is_number_float() && looksUnit)
        error(cp, "expected an integer 0..255, got " + got,
              "this looks like a 0..1 colour; JCF colours are 0..255 integers: write " +
                  std::to_string(static_cast<int>(std::lround(c.get<double>() * 255))));
      else
        error(cp, "expected an integer 0..255, got " + got, fix);
    }
    if (ok) out = {rgb[0], rgb[1], rgb[2]};
    return ok;
  }

  bool readVec3(const json& object, const std::string& pointer, std::string_view key, Vec3& out) {
    const json* v = member(object, pointer, key);
    if (!v) return false;
    std::string p = child(pointer, key);
    if (!v->is_array() || v->size() != 3) {
      error(p, v->is_array() ? "expected 3 coordinates [x, y, z], got " + std::to_string(v->size())
                             : "expected a vector [x, y, z], got " + describeJson(*v));
      return false;
    }
    // Vectors reach the device as floats and are normalized there: components within
    // +-kMaxVectorComponent and a length (when not zero) of at least kMinVectorLength keep
    // every square and sum finite and normal in float.
    double xyz[3]{};
    bool ok = true;
    for (std::size_t i = 0; i < 3; ++i)
      ok = readNumberValue((*v)[i], child(p, i), Range{-kMaxVectorComponent, kMaxVectorComponent},
                           xyz[i]) &&
           ok;
    if (!ok) return false;
    double length = std::hypot(xyz[0], xyz[1], xyz[2]);  // no underflow for tiny vectors
    if (length > 0 && length < kMinVectorLength) {
      error(p,
            "the vector is " + shortestNumber(length) +
                " long, too short to give a direction in "
                "float precision (at least " +
                shortestNumber(kMinVectorLength) + ")",
            "scale it up, e.g. to unit length");
      return false;
    }
    out = {xyz[0], xyz[1], xyz[2]};
    return true;
  }

  static bool isZero(const Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

  // ---- sections --------------------------------------------------------------------------
  // Samples per pixel: 1 (off), 2 or 4. ES 3.0 guarantees GL_MAX_SAMPLES >= 4 for the
  // formats the scene targets use, so 4 runs everywhere; more would need a device query.
  void readMsaa(const json& v, const std::string& p, Camera& camera) {
    int samples = 0;
    if (!readInt(v, p, "msaa", 1, 64, samples)) return;
    if (samples == 3) {
      error(child(p, "msaa"), "3 samples per pixel is not a multisample count GPUs offer",
            "use 2 or 4 (or 1 for no anti-aliasing)");
      return;
    }
    if (samples > 4) {
      error(child(p, "msaa"),
            std::to_string(samples) +
                " samples per pixel: OpenGL ES 3.0 guarantees 4, and a bundle must run on every "
                "device",
            "use 4 (or 2, or 1 for no anti-aliasing)");
      return;
    }
    camera.msaa = samples;
  }

  void readCamera(const json& v, const std::string& p, Camera& camera) {
    if (!expectObject(v, p, "\"camera\"")) return;
    checkKeys(v, p,
              toStrings({"orthographic", "bgcolor", "fov", "margin", "direction", "up", "msaa"}),
              "the camera");
    readBool(v, p, "orthographic", camera.orthographic);
    readColor(v, p, "bgcolor", camera.bgcolor);
    if (readNumber(v, p, "fov", Range{kMinFovDegrees, 180, false, true}, camera.fov, "degrees") &&
        camera.orthographic)
      warning(child(p, "fov"), "fov has no effect with an orthographic camera",
              "remove it, or set \"orthographic\": false");
    readNumber(v, p, "margin", closed(1, 10), camera.margin);
    readMsaa(v, p, camera);
    bool hasDirection = readVec3(v, p, "direction", camera.direction);
    if (hasDirection && isZero(camera.direction))
      error(child(p, "direction"), "the view direction is the zero vector",
            "give the direction the camera looks in, e.g. [0, 0, -1]");
    bool hasUp = readVec3(v, p, "up", camera.up);
    if (hasUp && isZero(camera.up))
      error(child(p, "up"), "the up vector is the zero vector", "use e.g. [0, 1, 0]");
    const Vec3& d = camera.direction;
    const Vec3& u = camera.up;
    Vec3 cross{d.y * u.z - d.z * u.y, d.z * u.x - d.x * u.z, d.x * u.y - d.y * u.x};
    double lengths =
        std::sqrt((d.x * d.x + d.y * d.y + d.z * d.z) * (u.x * u.x + u.y * u.y + u.z * u.z));
    double sine =
        lengths > 0 ? std::sqrt(cross.x * cross.x + cross.y * cross.y + cross.z * cross.z) / lengths
                    : 1;
    if (!isZero(d) && !isZero(u) && sine < 1e-3)
      error(child(p, hasUp ? "up" : "direction"),
            "the up vector is parallel to the view direction, so the camera's roll is undefined",
            "choose an up vector across the view direction, e.g. [0, 1, 0] when looking along z");
  }

  void readShaders(const json& v, const std::string& p, std::vector<ShaderDef>& shaders) {
    if (!expectArray(v, p, "\"shaders\"")) return;
    std::map<std::string, std::string> firstDefinition;  // name -> pointer of its "name"
    if (v.size() > kMaxShaderDefinitions)
      error(child(p, kMaxShaderDefinitions),
            std::to_string(v.size()) + " shader definitions; at most " +
                std::to_string(kMaxShaderDefinitions) + " are allowed",
            "a scene uses a surface shader per object and a few post effects; remove the rest");
    for (std::size_t i = 0; i < v.size() && i < kMaxShaderDefinitions; ++i) {
      const json& s = v[i];
      std::string sp = child(p, i);
      if (!expectObject(s, sp, "a shader definition")) continue;
      checkKeys(s, sp, toStrings({"name", "shader", "properties"}), "a shader definition");
      ShaderDef def;
      bool valid = true;
      if (const json* name = require(s, sp, "name", "the reference used by mapping")) {
        if (!name->is_string() || name->get_ref<const std::string&>().empty()) {
          error(child(sp, "name"), "expected a non-empty string, got " + describeJson(*name));
          valid = false;
        } else {
          def.name = name->get<std::string>();
          std::string namePointer = child(sp, "name");
          auto [it, inserted] = firstDefinition.emplace(def.name, namePointer);
          if (!inserted) {
            SourcePosition first = doc_.positionOf(it->second);
            error(namePointer,
                  "duplicate shader name \"" + def.name + "\" (first defined at line " +
                      std::to_string(first.line) + ")",
                  "give each shader definition its own name");
            valid = false;
          }
        }
      } else {
        valid = false;
      }
      std::size_t kindIndex = 0;
      bool kindKnown = false;
      if (const json* kind = require(s, sp, "shader", "one of basic, toon, ssaoPost, dofPost")) {
        (void)kind;
        kindKnown = readEnum(s, sp, "shader", toStrings({"basic", "toon", "ssaoPost", "dofPost"}),
                             kindIndex);
      }
      if (!kindKnown) {
        // Keep the name so mappings to it do not cascade into "undefined shader" errors.
        invalidShaderNames_.push_back(def.name);
        continue;
      }
      def.kind = static_cast<ShaderKind>(kindIndex);
      const json empty = json::object();
      const json* props = member(s, sp, "properties");
      std::string pp = child(sp, "properties");
      if (props && !expectObject(*props, pp, "\"properties\"")) props = nullptr;
      readProperties(props ? *props : empty, pp, def);
      if (valid) {
        shaders.push_back(std::move(def));
        shaderPointers_.push_back(sp);
      } else {
        invalidShaderNames_.push_back(def.name);
      }
    }
  }

  void readProperties(const json& v, const std::string& p, ShaderDef& def) {
    checkKeys(v, p, keysOf(def.kind),
              "the properties of a " + std::string(toString(def.kind)) + " shader", def.kind);
    switch (def.kind) {
      case ShaderKind::Basic: {
        BasicProperties b;
        readNumber(v, p, "smoothness", closed(0, 1), b.smoothness);
        readNumber(v, p, "metallic", closed(0, 1), b.metallic);
        Rgb8 c;
        if (readColor(v, p, "color", c)) b.color = c;
        def.properties = b;
        break;
      }
      case ShaderKind::Toon:
        def.properties = readToon(v, p);
        break;
      case ShaderKind::SsaoPost:
        def.properties = readSsao(v, p);
        break;
      case ShaderKind::DofPost:
        def.properties = readDof(v, p);
        break;
    }
  }

  ToonProperties readToon(const json& v, const std::string& p) {
    ToonProperties t;
    bool hasScale = readNumber(v, p, "scale", closed(-100, 100), t.scale);
    bool hasBias = readNumber(v, p, "bias", closed(-100, 100), t.bias);
    bool hasExponent = readNumber(v, p, "exponent", Range{0, 64, true, false}, t.exponent);
    readInt(v, p, "steps", 1, 256, t.steps);
    readColor(v, p, "color", t.color);
    readNumber(v, p, "outline_bias", Range{0, 1, false, true}, t.outline_bias);
    readNumber(v, p, "hull_size", closed(0, 1), t.hull_size, "(fraction of the object radius)");
    Rgb8 albedo;
    if (readColor(v, p, "albedo", albedo)) t.albedo = albedo;
    if (t.scale + t.bias <= 0) {
      std::string at = child(p, hasBias ? "bias" : hasScale ? "scale" : "");
      if (!hasBias && !hasScale) at = p;
      error(at,
            "scale + bias = " + formatNumber(t.scale + t.bias) +
                " must be > 0: Equation 2 divides by (scale + bias)^exponent",
            "the brightest point (n.l = 1) gets scale + bias; e.g. scale 0.5, bias 0.5");
    } else if (double norm = std::pow(t.scale + t.bias, t.exponent);
               !(norm >= 1e-30 && norm <= 1e30)) {
      // jcfc bakes norm / steps and steps / norm as floats: both must be finite and non-zero.
      error(child(p, hasExponent ? "exponent"
                     : hasBias   ? "bias"
                                 : "scale"),
            "(scale + bias)^exponent = " + formatNumber(norm) +
                " is outside [1e-30, 1e30]: Equation 2 divides by it, and a shader float "
                "cannot hold it or its inverse",
            "the brightest band is (scale + bias)^exponent: keep it near 1, e.g. scale 0.5, "
            "bias 0.5");
    } else if (t.scale <= 0 && hasScale) {
      warning(
          child(p, "scale"),
          "scale " + formatNumber(t.scale) + " <= 0: shading no longer brightens towards the light",
          "use a positive scale (the paper uses 0.5)");
    }
    return t;
  }

  SsaoProperties readSsao(const json& v, const std::string& p) {
    SsaoProperties s;
    readInt(v, p, "samples", 1, 256, s.samples);
    readNumber(v, p, "radius", Range{0, 100, true, false}, s.radius, "angstrom");
    readNumber(v, p, "intensity", closed(0, 10), s.intensity);
    bool hasBias = readNumber(v, p, "bias", atLeast(0), s.bias, "angstrom");
    readInt(v, p, "blur", 0, 16, s.blur);
    readInt(v, p, "noise_size", 1, 16, s.noise_size);
    std::size_t r = 0;
    if (readEnum(v, p, "resolution", toStrings({"full", "half"}), r))
      s.resolution = static_cast<Resolution>(r);
    if (s.bias >= s.radius)
      error(child(p, hasBias ? "bias" : "radius"),
            "bias " + formatNumber(s.bias) + " is not smaller than radius " +
                formatNumber(s.radius) + ": no sample could ever count as occluded",
            "keep bias a small fraction of radius, e.g. radius 1, bias 0.025");
    return s;
  }

  DofProperties readDof(const json& v, const std::string& p) {
    DofProperties d;
    readLayers(v, p, d.layers);
    readNumber(v, p, "near_blur", closed(0, 32), d.near_blur, "pixels");
    readNumber(v, p, "far_blur", closed(0, 32), d.far_blur, "pixels");
    std::size_t r = 0;
    if (readEnum(v, p, "resolution", toStrings({"full", "half"}), r))
      d.resolution = static_cast<Resolution>(r);
    return d;
  }

  // Accepts [a, b, c, d] and the paper's [[a, b, c, d]].
  void readLayers(const json& props, const std::string& p, std::array<double, 4>& out) {
    const json* v = member(props, p, "layers");
    if (!v) return;
    std::string lp = child(p, "layers");
    const std::string fix =
        "write four depth borders TR[0] <= TR[1] <= TR[2] <= TR[3] in [0, 1], e.g. [0, 0, 0.7, "
        "0.9]";
    const json* borders = v;
    if (v->is_array() && v->size() == 1 && (*v)[0].is_array()) {
      borders = &(*v)[0];
      lp = child(lp, 0);
    }
    if (!borders->is_array() || borders->size() != 4) {
      error(lp,
            borders->is_array()
                ? "expected 4 depth borders, got " + std::to_string(borders->size())
                : "expected an array of 4 depth borders, got " + describeJson(*borders),
            fix);
      return;
    }
    std::array<double, 4> tr{};
    bool ok = true;
    for (std::size_t i = 0; i < 4; ++i)
      ok = readNumberValue((*borders)[i], child(lp, i), closed(0, 1), tr[i]) && ok;
    if (!ok) return;
    for (std::size_t i = 1; i < 4; ++i)
      if (tr[i] < tr[i - 1]) {
        error(child(lp, i),
              "TR[" + std::to_string(i) + "] = " + formatNumber(tr[i]) + " is less than TR[" +
                  std::to_string(i - 1) + "] = " + formatNumber(tr[i - 1]) +
                  "; the borders must not decrease",
              fix);
        ok = false;
      }
    if (ok) out = tr;
  }

  void readLights(const json& v, const std::string& p, Config& config) {
    if (!expectArray(v, p, "\"lights\"")) return;
    if (v.size() > kMaxLights)
      error(child(p, kMaxLights),
            std::to_string(v.size()) + " lights; at most " + std::to_string(kMaxLights) +
                " are supported",
            "each light costs every pixel; merge or remove lights");
    for (std::size_t i = 0; i < v.size() && i < kMaxLights; ++i) {
      const json& l = v[i];
      std::string lp = child(p, i);
      if (!expectObject(l, lp, "a light")) continue;
      checkKeys(l, lp,
                toStrings({"type", "position", "color", "intensity", "shadow", "strength",
                           "shadow_map", "shadow_taps", "movable"}),
                "a light");
      Light light;
      std::size_t index = 0;
      bool ok = true;
      if (require(l, lp, "type", "point or directional")) {
        ok = readEnum(l, lp, "type", toStrings({"point", "directional"}), index) && ok;
        light.type = static_cast<LightType>(index);
      } else {
        ok = false;
      }
      if (require(l, lp, "position", "where the light is, or where it shines from")) {
        bool hasPosition = readVec3(l, lp, "position", light.position);
        ok = hasPosition && ok;
        if (hasPosition && light.type == LightType::Directional && isZero(light.position)) {
          error(child(lp, "position"), "a directional light at [0, 0, 0] has no direction",
                "position gives the direction the light comes from, e.g. [1, 1, 1]");
          ok = false;
        }
      } else {
        ok = false;
      }
      readColor(l, lp, "color", light.color);
      readNumber(l, lp, "intensity", closed(0, 100), light.intensity);
      if (readEnum(l, lp, "shadow", toStrings({"none", "hard", "soft"}), index))
        light.shadow = static_cast<ShadowType>(index);
      if (readNumber(l, lp, "strength", closed(0, 1), light.strength) &&
          light.shadow == ShadowType::None)
        warning(child(lp, "strength"), "strength has no effect on a light without shadow",
                "set \"shadow\" to \"hard\" or \"soft\", or remove \"strength\"");
      readShadowFilter(l, lp, light);
      readBool(l, lp, "movable", light.movable);
      const Vec3& q = light.position;
      if (ok && light.type == LightType::Point && light.shadow != ShadowType::None &&
          q.x * q.x + q.y * q.y + q.z * q.z <= 1.0) {
        error(child(lp, "position"),
              "a shadow-casting point light must be outside the molecule's bounding sphere "
              "(|position| > 1 radius), or its shadow map cannot see the whole molecule",
              "move the light further out, e.g. [2, 2, 2], or set \"shadow\": \"none\"");
        ok = false;
      }
      if (ok) config.lights.push_back(light);
    }
  }

  // "shadow_map" (texels per side, one of kShadowMapSizes) and "shadow_taps" (soft only).
  void readShadowFilter(const json& l, const std::string& lp, Light& light) {
    if (const json* v = member(l, lp, "shadow_map")) {
      std::string p = child(lp, "shadow_map");
      std::uint32_t size = 0;
      if (readShadowMapSize(*v, p, size)) light.shadow_map = size;
      if (light.shadow_map && light.shadow == ShadowType::None)
        warning(p, "shadow_map has no effect on a light without shadow",
                "set \"shadow\" to \"hard\" or \"soft\", or remove \"shadow_map\"");
    }
    if (readInt(l, lp, "shadow_taps", 1, kMaxShadowTaps, light.shadow_taps) &&
        light.shadow != ShadowType::Soft)
      warning(child(lp, "shadow_taps"),
              "shadow_taps only applies to a soft shadow; this light's shadow is \"" +
                  std::string(toString(light.shadow)) + "\"",
              "set \"shadow\": \"soft\", or remove \"shadow_taps\"");
  }

  bool readShadowMapSize(const json& v, const std::string& p, std::uint32_t& out) {
    std::vector<std::string> sizes;
    for (std::uint32_t n : kShadowMapSizes) sizes.push_back(std::to_string(n));
    std::string expected = "expected a shadow-map size of " + sizes.front();
    for (std::size_t i = 1; i < sizes.size(); ++i)
      expected += (i + 1 == sizes.size() ? " or " : ", ") + sizes[i];
    expected += " texels per side, got ";
    if (v.is_number_float()) {
      double d = v.get<double>();
      bool whole = std::isfinite(d) && d == std::floor(d) && std::abs(d) < 1e9;
      error(p, expected + describeJson(v),
            whole ? "write " + formatNumber(d) + " without the decimal point"
                  : "use a whole number, e.g. " + std::to_string(kDefaultSoftShadowMap));
      return false;
    }
    if (!v.is_number()) {
      error(p, expected + describeJson(v),
            v.is_string() ? "write the number without quotes" : "e.g. " + sizes[2]);
      return false;
    }
    const std::uint32_t largest = kShadowMapSizes.back();
    if (v.is_number_unsigned() ? v.get<std::uint64_t>() > largest
                               : v.get<std::int64_t>() > largest) {
      error(p,
            expected + v.dump() + ": OpenGL ES 3.0 guarantees textures of only " +
                std::to_string(largest) + " x " + std::to_string(largest),
            "use " + std::to_string(largest) + ", the largest map every ES 3.0 device takes");
      return false;
    }
    std::int64_t n = v.get<std::int64_t>();
    for (std::uint32_t size : kShadowMapSizes)
      if (n == size) {
        out = size;
        return true;
      }
    // The nearest allowed size by ratio: what a designer asking for 1000 meant.
    std::uint32_t nearest = kShadowMapSizes.front();
    for (std::uint32_t size : kShadowMapSizes)
      if (n > 0 && std::abs(std::log2(static_cast<double>(size) / static_cast<double>(n))) <
                       std::abs(std::log2(static_cast<double>(nearest) / static_cast<double>(n))))
        nearest = size;
    error(p, expected + v.dump(),
          n < kShadowMapSizes.front()
              ? "use " + sizes.front() + ", the smallest map"
              : "did you mean " + std::to_string(nearest) + "? (the sizes are powers of two from " +
                    sizes.front() + " to " + sizes.back() + ")");
    return false;
  }

  // Resolves a shader reference; reports undefined names (with a suggestion).
  ShaderDef* resolve(Config& config, const json& ref, const std::string& p) {
    if (!ref.is_string()) {
      error(p, "expected the name of a shader definition, got " + describeJson(ref));
      return nullptr;
    }
    const std::string& name = ref.get_ref<const std::string&>();
    for (auto& s : config.shaders)
      if (s.name == name) return &s;
    if (std::find(invalidShaderNames_.begin(), invalidShaderNames_.end(), name) !=
        invalidShaderNames_.end())
      return nullptr;  // already reported where it is defined
    std::vector<std::string> names;
    for (const auto& s : config.shaders) names.push_back(s.name);
    auto match = closestMatch(name, names);
    unresolvedReference_ = true;  // its target may be a definition that now looks unused
    error(p, "no shader named \"" + name + "\" in \"shaders\"",
          match           ? "did you mean \"" + *match + "\"?"
          : names.empty() ? "define it in \"shaders\""
                          : "defined shaders: " + joinQuoted(names));
    return nullptr;
  }

  void readMapping(const json& v, const std::string& p, Config& config) {
    if (!expectObject(v, p, "\"mapping\"")) return;
    std::vector<std::string> allowed(kSceneObjects.begin(), kSceneObjects.end());
    allowed.push_back("post_effects");
    checkKeys(v, p, allowed, "the mapping (scene objects of the molecule app and post_effects)");
    bool anyObject = false;
    for (std::string_view object : kSceneObjects) {
      const json* ref = member(v, p, object);
      if (!ref) continue;
      anyObject = true;
      std::string op = child(p, object);
      ShaderDef* def = resolve(config, *ref, op);
      if (!def) continue;
      def->used = true;
      if (isPostEffect(def->kind)) {
        error(op,
              "\"" + def->name + "\" is a " + std::string(toString(def->kind)) +
                  " post effect and cannot shade the " + std::string(object),
              "map a basic or toon shader here, and list post effects in \"post_effects\"");
        continue;
      }
      config.mapping.objects.push_back({std::string(object), def->name});
    }
    if (!anyObject)
      error(p, "the mapping shades no scene object, so nothing would be drawn",
            "map \"atom\" and/or \"connector\" to a shader");
    const json* effects = member(v, p, "post_effects");
    if (!effects) return;
    std::string ep = child(p, "post_effects");
    if (!expectArray(*effects, ep, "\"post_effects\"")) return;
    if (effects->size() > kMaxPostEffects)
      error(child(ep, kMaxPostEffects),
            std::to_string(effects->size()) + " post effects; at most " +
                std::to_string(kMaxPostEffects) + " can run in one frame",
            "each post effect costs several full-screen passes; shorten the chain");
    for (std::size_t i = 0; i < effects->size(); ++i) {
      std::string eip = child(ep, i);
      ShaderDef* def = resolve(config, (*effects)[i], eip);
      if (!def) continue;
      def->used = true;
      if (i >= kMaxPostEffects) continue;  // refused above; used, so not also called unused
      if (!isPostEffect(def->kind)) {
        error(eip,
              "\"" + def->name + "\" is a " + std::string(toString(def->kind)) +
                  " surface shader, not a post effect",
              "post_effects takes ssaoPost and dofPost shaders; map surface shaders to objects");
        continue;
      }
      if (std::find(config.mapping.post_effects.begin(), config.mapping.post_effects.end(),
                    def->name) != config.mapping.post_effects.end())
        warning(eip, "\"" + def->name + "\" is listed twice and will run twice",
                "remove the repetition unless you mean to apply it twice");
      config.mapping.post_effects.push_back(def->name);
    }
  }

  void warnUnused(const Config& config) {
    for (std::size_t i = 0; i < config.shaders.size(); ++i)
      if (!config.shaders[i].used)
        warning(child(shaderPointers_[i], "name"),
                "shader \"" + config.shaders[i].name +
                    "\" is defined but never used; it will not be compiled",
                "map it to an object or list it in post_effects, or remove it");
  }

  const JsonDocument& doc_;
  const std::string& file_;
  Diagnostics& diags_;
  std::vector<std::string> shaderPointers_;      // parallel to Config::shaders
  std::vector<std::string> invalidShaderNames_;  // defined but rejected
  bool unresolvedReference_ = false;
};

}  // namespace

std::optional<Config> validateConfig(const JsonDocument& document, const std::string& fileName,
                                     Diagnostics& diagnostics) {
  return ConfigReader(document, fileName, diagnostics).read();
}

LoadResult loadConfigText(std::string_view text, const std::string& fileName) {
  LoadResult result;
  JsonDocument document;
  if (parseJsonDocument(text, fileName, document, result.diagnostics)) {
    auto config = validateConfig(document, fileName, result.diagnostics);
    if (!result.diagnostics.hasErrors()) result.config = std::move(config);
  }
  result.diagnostics.sortByPosition();
  return result;
}

LoadResult loadConfigFile(const std::string& path) {
  std::string text;
  if (std::string e = fileio::readFileLimited(path, kMaxDocumentBytes, text); !e.empty()) {
    LoadResult result;
    result.diagnostics.add({Severity::Error,
                            path,
                            {1, 1},
                            "",
                            e,
                            "check the path; a JCF is a regular file of a few kilobytes"});
    return result;
  }
  return loadConfigText(text, path);
}

}  // namespace jcf

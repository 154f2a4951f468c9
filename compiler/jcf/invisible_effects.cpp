#include "jcf/invisible_effects.h"

#include <algorithm>
#include <cmath>

#include "jcf/number_text.h"

namespace jcf {
namespace {

std::string colorText(Rgb8 c) {
  return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}

bool isBlack(Rgb8 c) { return c == Rgb8{0, 0, 0}; }
double maxChannel(Rgb8 c) { return std::max({c.r, c.g, c.b}); }

// mediump's smallest normal number (2^-14): a phone's fp16 arithmetic flushes less to 0.
constexpr double kMediumpSmallestNormal = 1.0 / 16384;

class InvisibleEffectWarnings {
 public:
  InvisibleEffectWarnings(const Config& config, const JsonDocument& doc, const std::string& file,
                          Diagnostics& diags)
      : config_(config), doc_(doc), file_(file), diags_(diags) {}

  void run() {
    for (std::size_t i = 0; i < config_.shaders.size(); ++i) {
      const ShaderDef& s = config_.shaders[i];
      if (!s.used) continue;  // already "defined but never used"
      std::string p = "/shaders/" + std::to_string(i) + "/properties";
      if (const auto* t = std::get_if<ToonProperties>(&s.properties)) toon(s.name, *t, p);
      if (const auto* b = std::get_if<BasicProperties>(&s.properties)) basic(s.name, *b, p);
      if (const auto* a = std::get_if<SsaoProperties>(&s.properties)) ssao(s.name, *a, p);
      if (const auto* d = std::get_if<DofProperties>(&s.properties)) dof(s.name, *d, p);
    }
    for (std::size_t i = 0; i < config_.lights.size(); ++i)
      light(config_.lights[i], "/lights/" + std::to_string(i));
  }

 private:
  void warn(const std::string& pointer, std::string message, std::string fix) {
    diags_.add({Severity::Warning, file_, doc_.positionOf(pointer), pointer, std::move(message),
                std::move(fix)});
  }
  bool written(const std::string& pointer) const { return doc_.valuePositions.count(pointer) > 0; }

  void toon(const std::string& name, const ToonProperties& t, const std::string& p) {
    // With scale > 0 the base scale * n.l + bias reaches (scale + bias) only at n.l = 1.
    if (t.steps == 1 && t.scale > 0)
      warn(p + "/steps",
           "steps 1 quantizes the light to a single band that only a surface facing the light "
           "exactly reaches: everything else gets no light, only the ambient term",
           "use 2 or more bands (the paper's comic look uses 3 or 4)");
    if (t.albedo && isBlack(*t.albedo))
      warn(p + "/albedo",
           "albedo [0, 0, 0]: toon shading multiplies the albedo by its bands, so every object "
           "using \"" +
               name + "\" is drawn plain black, without any shading",
           "choose a colour that is not black, e.g. [200, 200, 200], or remove \"albedo\" for "
           "the element colours");
    bool outlined = t.hull_size > 0 || t.outline_bias > 0;
    if (!outlined && written(p + "/color") && !isBlack(t.color))
      warn(p + "/color",
           "outline colour " + colorText(t.color) +
               " is set, but hull_size and outline_bias are both 0: no outline is drawn",
           "set \"hull_size\" (e.g. 0.45, the paper's Education) or \"outline_bias\" (e.g. 0.3) "
           "to draw outlines in this colour, or remove \"color\"");
    if (outlined && t.color == config_.camera.bgcolor)
      warn(written(p + "/color") ? p + "/color"
           : t.hull_size > 0     ? p + "/hull_size"
                                 : p + "/outline_bias",
           "the outline colour " + colorText(t.color) +
               " is the background colour (camera bgcolor): no outline shows around the "
               "molecule's silhouette, only where one object lies in front of another",
           "give \"color\" a colour that stands out from the background, e.g. [255, 255, 255] "
           "on a dark background, [0, 0, 0] on a light one");
    if (t.outline_bias >= kOutlineBiasCoversObject)
      warn(p + "/outline_bias",
           "outline_bias " + shortestNumber(t.outline_bias) +
               " paints every pixel with n.v below it in the outline colour, about " +
               std::to_string(std::lround(100 * t.outline_bias * t.outline_bias)) +
               " % of each atom's disc: atoms show as flat discs of the outline colour with a "
               "small shaded centre",
           "use 0.25..0.5 (the paper's range) for an outline around a shaded object");
  }

  void basic(const std::string& name, const BasicProperties& b, const std::string& p) {
    // A metal's reflectance at normal incidence is its albedo; it has no diffuse term.
    if (b.color && isBlack(*b.color) && b.metallic == 1)
      warn(p + "/color",
           "color [0, 0, 0] with metallic 1 is a black metal: no diffuse light and no "
           "reflection facing the light, so every object using \"" +
               name + "\" is drawn almost black",
           "give a metal a colour that is not black, or lower \"metallic\" (a black dielectric "
           "keeps white highlights)");
  }

  void ssao(const std::string& name, const SsaoProperties& s, const std::string& p) {
    if (s.intensity == 0)
      warn(p + "/intensity",
           "intensity 0 darkens nothing: \"" + name +
               "\" leaves the picture unchanged (jcfc compiles no SSAO passes for it)",
           "use intensity 1 (the paper's SSAO) to see the occlusion, or remove \"" + name +
               "\" from post_effects");
  }

  void dof(const std::string& name, const DofProperties& d, const std::string& p) {
    const auto& tr = d.layers;
    bool hasNear = tr[1] > 0, hasFar = tr[2] < 1;  // as the frame planner decides
    const std::string unchanged = "\"" + name + "\" blurs nothing and the picture is unchanged";
    const std::string remove = "remove \"" + name + "\" from post_effects";
    if (!hasNear && !hasFar) {
      warn(p + "/layers",
           "layers [" + shortestNumber(tr[0]) + ", " + shortestNumber(tr[1]) + ", " +
               shortestNumber(tr[2]) + ", " + shortestNumber(tr[3]) +
               "] put the whole depth range in focus (TR1 = 0, TR2 = 1): " + unchanged +
               " (jcfc compiles no DoF passes for it)",
           "move TR2 below 1 for a blurred far layer (the paper uses [0, 0, 0.7, 0.9]), or " +
               remove);
      return;
    }
    bool nearBlurs = hasNear && d.near_blur >= kInvisibleBlurSigma;
    bool farBlurs = hasFar && d.far_blur >= kInvisibleBlurSigma;
    auto sharpLayer = [&](const char* key, double sigma, const std::string& layer, bool other) {
      std::string why = std::string(key) + " " + shortestNumber(sigma);
      if (sigma > 0)
        why += " (below " + shortestNumber(kInvisibleBlurSigma) +
               " pixels: too little to change an 8-bit colour)";
      // A half-resolution layer is still resampled: softer by a little, not blurred.
      bool full = d.resolution == Resolution::Full;
      std::string result = full ? " sharp" : " unblurred, only resampled at half resolution";
      std::string whole = full ? unchanged : "\"" + name + "\" has no depth-of-field blur";
      warn(p + "/" + key, why + " leaves the " + layer + result + (other ? "" : ": " + whole),
           "a sigma of a few pixels blurs visibly (the default is 4)" +
               std::string(other ? "" : ", or " + remove));
    };
    if (hasNear && !nearBlurs)
      sharpLayer("near_blur", d.near_blur,
                 "near layer (depth below TR1 = " + shortestNumber(tr[1]) + ")", farBlurs);
    if (hasFar && !farBlurs)
      sharpLayer("far_blur", d.far_blur,
                 "far layer (depth above TR2 = " + shortestNumber(tr[2]) + ")", nearBlurs);
    if (!hasNear && written(p + "/near_blur"))
      warn(p + "/near_blur", "near_blur has no effect: the layers have no near layer (TR1 = 0)",
           "raise TR0 and TR1 above 0 for a blurred near layer, e.g. [0.1, 0.2, 0.7, 0.9], or "
           "remove \"near_blur\"");
    if (!hasFar && written(p + "/far_blur"))
      warn(p + "/far_blur", "far_blur has no effect: the layers have no far layer (TR2 = 1)",
           "lower TR2 and TR3 below 1 for a blurred far layer, e.g. [0, 0, 0.7, 0.9], or "
           "remove \"far_blur\"");
  }

  void light(const Light& l, const std::string& p) {
    // A shadow only darkens its own light, so a dark light's shadow is gone too.
    std::string shadow = l.shadow == ShadowType::None
                             ? ""
                             : ", and its shadow cannot be seen (a shadow only darkens the "
                               "light that casts it)";
    if (l.intensity == 0)
      warn(p + "/intensity", "intensity 0: this light lights nothing" + shadow,
           "use intensity 1 (the default), or remove the light");
    else if (isBlack(l.color))
      warn(p + "/color", "color [0, 0, 0]: this light lights nothing" + shadow,
           "use a colour that is not black, e.g. [255, 255, 255], or remove the light");
    else if (l.intensity * maxChannel(l.color) / 255.0 < kMediumpSmallestNormal)
      warn(p + "/intensity",
           "intensity " + shortestNumber(l.intensity) +
               ": this light lights nothing: its colour times its intensity is below 2^-14 "
               "(6.1e-05), which a phone's mediump arithmetic flushes to 0" +
               shadow,
           "use intensity 1 (the default), or remove the light");
    else if (l.shadow != ShadowType::None && l.strength == 0)
      warn(p + "/strength",
           "strength 0 makes the shadow invisible: no surface gets darker (jcfc compiles no "
           "shadow map for it)",
           "use a strength above 0 (1 = no light in the shadow; the paper's Advertisement uses "
           "0.6), or set \"shadow\" to \"none\"");
  }

  const Config& config_;
  const JsonDocument& doc_;
  const std::string& file_;
  Diagnostics& diags_;
};

}  // namespace

void warnInvisibleEffects(const Config& config, const JsonDocument& document,
                          const std::string& fileName, Diagnostics& diagnostics) {
  InvisibleEffectWarnings(config, document, fileName, diagnostics).run();
}

}  // namespace jcf

// Settings that make an effect invisible are warnings with position, pointer, what the picture
// shows and a fix (issue 13); the config stays valid. Each test: config text -> exact output.
#include <gtest/gtest.h>

#include "jcf/validate.h"

namespace jcf {
namespace {

// Line 2 holds the shader, line 3 the light: columns below count from their line starts.
std::string config(const std::string& shader,
                   const std::string& light = R"({"type": "directional", "position": [1, 1, 1]})",
                   const std::string& post = "[]", const std::string& camera = "{}") {
  return "{\"mapping\": {\"atom\": \"s\", \"connector\": \"b\", \"post_effects\": " + post +
         "}, \"camera\": " + camera +
         ",\n \"shaders\": [{\"name\": \"b\", \"shader\": \"basic\"}, " + shader +
         "],\n \"lights\": [" + light + "]}\n";
}
std::string surface(const std::string& properties, const std::string& kind = "toon") {
  return config(R"({"name": "s", "shader": ")" + kind + R"(", "properties": )" + properties + "}");
}
// A post effect "e" in the chain; the atoms use the plain basic shader "b".
std::string post(const std::string& kind, const std::string& properties) {
  std::string text =
      config(R"({"name": "e", "shader": ")" + kind + R"(", "properties": )" + properties + "}",
             R"({"type": "directional", "position": [1, 1, 1]})", R"(["e"])");
  return text.replace(text.find("\"atom\": \"s\""), 11, "\"atom\": \"b\"");
}

// Every diagnostic but none expected: the config must stay valid.
std::string warningsOf(const std::string& text) {
  LoadResult r = loadConfigText(text, "t.json");
  EXPECT_TRUE(r.config.has_value()) << formatText(r.diagnostics);
  EXPECT_EQ(r.diagnostics.count(Severity::Error), 0);
  return formatText(r.diagnostics);
}

TEST(InvisibleEffects, ToonWithOneStepShowsOnlyAmbient) {
  EXPECT_EQ(warningsOf(surface(R"({"steps": 1})")),
            "t.json:2:104: warning: /shaders/1/properties/steps: steps 1 quantizes the light to a "
            "single band that only a surface facing the light exactly reaches: everything else "
            "gets no light, only the ambient term\n"
            "t.json:2:104: note: use 2 or more bands (the paper's comic look uses 3 or 4)\n");
  EXPECT_EQ(warningsOf(surface(R"({"steps": 2})")), "");
}

TEST(InvisibleEffects, BlackToonAlbedoHasNoShading) {
  EXPECT_EQ(warningsOf(surface(R"({"albedo": [0, 0, 0]})")),
            "t.json:2:105: warning: /shaders/1/properties/albedo: albedo [0, 0, 0]: toon shading "
            "multiplies the albedo by its bands, so every object using \"s\" is drawn plain "
            "black, without any shading\n"
            "t.json:2:105: note: choose a colour that is not black, e.g. [200, 200, 200], or "
            "remove \"albedo\" for the element colours\n");
  EXPECT_EQ(warningsOf(surface(R"({"albedo": [0, 0, 1]})")), "");
}

TEST(InvisibleEffects, OutlineColourWithoutAnOutline) {
  EXPECT_EQ(warningsOf(surface(R"({"color": [255, 0, 0]})")),
            "t.json:2:104: warning: /shaders/1/properties/color: outline colour [255, 0, 0] is "
            "set, but hull_size and outline_bias are both 0: no outline is drawn\n"
            "t.json:2:104: note: set \"hull_size\" (e.g. 0.45, the paper's Education) or "
            "\"outline_bias\" (e.g. 0.3) to draw outlines in this colour, or remove \"color\"\n");
  // The default black written out with both outlines off, as the paper's Future listing does,
  // asks for no outline.
  EXPECT_EQ(warningsOf(surface(R"({"color": [0, 0, 0], "hull_size": 0.0, "outline_bias": 0.0})")),
            "");
}

TEST(InvisibleEffects, OutlineInTheBackgroundColour) {
  // Black default outline on the black default background.
  EXPECT_EQ(warningsOf(surface(R"({"hull_size": 0.3})")),
            "t.json:2:108: warning: /shaders/1/properties/hull_size: the outline colour [0, 0, 0] "
            "is the background colour (camera bgcolor): no outline shows around the molecule's "
            "silhouette, only where one object lies in front of another\n"
            "t.json:2:108: note: give \"color\" a colour that stands out from the background, "
            "e.g. [255, 255, 255] on a dark background, [0, 0, 0] on a light one\n");
  std::string white = config(
      R"({"name": "s", "shader": "toon", "properties": {"outline_bias": 0.3, "color": [255, 255, 255]}})",
      R"({"type": "directional", "position": [1, 1, 1]})", "[]", R"({"bgcolor": [255, 255, 255]})");
  EXPECT_NE(warningsOf(white).find("t.json:2:125: warning: /shaders/1/properties/color: the "
                                   "outline colour [255, 255, 255] is the background colour"),
            std::string::npos)
      << warningsOf(white);
  EXPECT_EQ(warningsOf(surface(R"({"hull_size": 0.3, "color": [0, 0, 1]})")), "");
}

TEST(InvisibleEffects, OutlineBiasNearOneCoversTheAtoms) {
  EXPECT_EQ(warningsOf(surface(R"({"outline_bias": 0.95, "color": [255, 0, 0]})")),
            "t.json:2:111: warning: /shaders/1/properties/outline_bias: outline_bias 0.95 paints "
            "every pixel with n.v below it in the outline colour, about 90 % of each atom's "
            "disc: atoms show as flat discs of the outline colour with a small shaded centre\n"
            "t.json:2:111: note: use 0.25..0.5 (the paper's range) for an outline around a "
            "shaded object\n");
  EXPECT_EQ(warningsOf(surface(R"({"outline_bias": 0.89, "color": [255, 0, 0]})")), "");
}

TEST(InvisibleEffects, BlackMetalIsAlmostBlack) {
  EXPECT_EQ(warningsOf(surface(R"({"metallic": 1, "color": [0, 0, 0]})", "basic")),
            "t.json:2:120: warning: /shaders/1/properties/color: color [0, 0, 0] with metallic "
            "1 is a black metal: no diffuse light and no reflection facing the light, so every "
            "object using \"s\" is drawn almost black\n"
            "t.json:2:120: note: give a metal a colour that is not black, or lower \"metallic\" "
            "(a black dielectric keeps white highlights)\n");
  EXPECT_EQ(warningsOf(surface(R"({"metallic": 0.9, "color": [0, 0, 0]})", "basic")), "");
}

TEST(InvisibleEffects, SsaoWithIntensityZeroChangesNothing) {
  EXPECT_EQ(warningsOf(post("ssaoPost", R"({"intensity": 0})")),
            "t.json:2:112: warning: /shaders/1/properties/intensity: intensity 0 darkens nothing: "
            "\"e\" leaves the picture unchanged (jcfc compiles no SSAO passes for it)\n"
            "t.json:2:112: note: use intensity 1 (the paper's SSAO) to see the occlusion, or "
            "remove \"e\" from post_effects\n");
}

TEST(InvisibleEffects, DofWithEverythingInFocusChangesNothing) {
  EXPECT_EQ(warningsOf(post("dofPost", R"({"layers": [[0, 0, 1, 1]]})")),
            "t.json:2:108: warning: /shaders/1/properties/layers: layers [0, 0, 1, 1] put the "
            "whole depth range in focus (TR1 = 0, TR2 = 1): \"e\" blurs nothing and the picture "
            "is unchanged (jcfc compiles no DoF passes for it)\n"
            "t.json:2:108: note: move TR2 below 1 for a blurred far layer (the paper uses [0, 0, "
            "0.7, 0.9]), or remove \"e\" from post_effects\n");
}

TEST(InvisibleEffects, DofWhoseOnlyLayerIsNotBlurred) {
  EXPECT_EQ(warningsOf(post("dofPost", R"({"far_blur": 0, "resolution": "full"})")),
            "t.json:2:110: warning: /shaders/1/properties/far_blur: far_blur 0 leaves the far "
            "layer (depth above TR2 = 0.7) sharp: \"e\" blurs nothing and the picture is "
            "unchanged\n"
            "t.json:2:110: note: a sigma of a few pixels blurs visibly (the default is 4), or "
            "remove \"e\" from post_effects\n");
  // At half resolution (the default) the layer is still resampled, so the picture changes a
  // little: the message does not say "unchanged".
  EXPECT_EQ(warningsOf(post("dofPost", R"({"far_blur": 0})")),
            "t.json:2:110: warning: /shaders/1/properties/far_blur: far_blur 0 leaves the far "
            "layer (depth above TR2 = 0.7) unblurred, only resampled at half resolution: \"e\" "
            "has no depth-of-field blur\n"
            "t.json:2:110: note: a sigma of a few pixels blurs visibly (the default is 4), or "
            "remove \"e\" from post_effects\n");
}

TEST(InvisibleEffects, DofLayerWithATooSmallBlur) {
  // The far layer still blurs: only the near layer is named, and the effect is kept.
  EXPECT_EQ(warningsOf(post("dofPost", R"({"layers": [0.1, 0.2, 0.7, 0.9], "near_blur": 0.25})")),
            "t.json:2:143: warning: /shaders/1/properties/near_blur: near_blur 0.25 (below 0.28 "
            "pixels: too little to change an 8-bit colour) leaves the near layer (depth below "
            "TR1 = 0.2) unblurred, only resampled at half resolution\n"
            "t.json:2:143: note: a sigma of a few pixels blurs visibly (the default is 4)\n");
  EXPECT_EQ(warningsOf(post("dofPost", R"({"layers": [0.1, 0.2, 0.7, 0.9], "near_blur": 0.28})")),
            "");
}

TEST(InvisibleEffects, DofBlurOfAMissingLayerDoesNothing) {
  EXPECT_EQ(warningsOf(post("dofPost", R"({"near_blur": 8})")),
            "t.json:2:111: warning: /shaders/1/properties/near_blur: near_blur has no effect: the "
            "layers have no near layer (TR1 = 0)\n"
            "t.json:2:111: note: raise TR0 and TR1 above 0 for a blurred near layer, e.g. [0.1, "
            "0.2, 0.7, 0.9], or remove \"near_blur\"\n");
}

TEST(InvisibleEffects, LightWithIntensityZeroLightsNothing) {
  EXPECT_EQ(
      warningsOf(config(
          R"({"name": "s", "shader": "toon"})",
          R"({"type": "directional", "position": [1, 1, 1], "intensity": 0, "shadow": "hard"})")),
      "t.json:3:73: warning: /lights/0/intensity: intensity 0: this light lights nothing, "
      "and its shadow cannot be seen (a shadow only darkens the light that casts it)\n"
      "t.json:3:73: note: use intensity 1 (the default), or remove the light\n");
}

// Not 0, but below what mediump holds: 1e-320 was accepted in silence while 0 was warned about
// (1e-320 itself is now refused as subnormal; 1e-7 is a normal double and float).
TEST(InvisibleEffects, LightTooFaintForMediumpLightsNothing) {
  EXPECT_EQ(warningsOf(config(R"({"name": "s", "shader": "toon"})",
                              R"({"type": "point", "position": [2, 2, 2], "intensity": 1e-7})")),
            "t.json:3:67: warning: /lights/0/intensity: intensity 1e-07: this light lights "
            "nothing: its colour times its intensity is below 2^-14 (6.1e-05), which a phone's "
            "mediump arithmetic flushes to 0\n"
            "t.json:3:67: note: use intensity 1 (the default), or remove the light\n");
  EXPECT_EQ(warningsOf(config(R"({"name": "s", "shader": "toon"})",
                              R"({"type": "point", "position": [2, 2, 2], "intensity": 0.001})")),
            "");
}

TEST(InvisibleEffects, BlackLightLightsNothing) {
  EXPECT_EQ(warningsOf(config(R"({"name": "s", "shader": "toon"})",
                              R"({"type": "point", "position": [2, 2, 2], "color": [0, 0, 0]})")),
            "t.json:3:63: warning: /lights/0/color: color [0, 0, 0]: this light lights nothing\n"
            "t.json:3:63: note: use a colour that is not black, e.g. [255, 255, 255], or remove "
            "the light\n");
}

TEST(InvisibleEffects, ShadowWithStrengthZeroIsInvisible) {
  EXPECT_EQ(
      warningsOf(config(
          R"({"name": "s", "shader": "toon"})",
          R"({"type": "directional", "position": [1, 1, 1], "shadow": "soft", "strength": 0})")),
      "t.json:3:90: warning: /lights/0/strength: strength 0 makes the shadow invisible: no "
      "surface gets darker (jcfc compiles no shadow map for it)\n"
      "t.json:3:90: note: use a strength above 0 (1 = no light in the shadow; the paper's "
      "Advertisement uses 0.6), or set \"shadow\" to \"none\"\n");
}

// An unused definition is not compiled: it gets the one "never used" warning, no other.
TEST(InvisibleEffects, UnusedShadersAreNotLookedAt) {
  std::string text = config(
      R"({"name": "s", "shader": "toon"}, {"name": "x", "shader": "toon", "properties": {"steps": 1}})");
  LoadResult r = loadConfigText(text, "t.json");
  ASSERT_EQ(r.diagnostics.items().size(), 1u) << formatText(r.diagnostics);
  EXPECT_NE(r.diagnostics.items()[0].message.find("never used"), std::string::npos);
}

// The paper's four styles make no effect invisible: their only warnings are the unused
// definitions of the Education and Scientific listings.
TEST(InvisibleEffects, PaperConfigsGiveNone) {
  for (const char* name : {"advertisement", "education", "scientific", "future"}) {
    LoadResult r = loadConfigFile(std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json");
    ASSERT_TRUE(r.config) << name;
    for (const auto& d : r.diagnostics.items())
      EXPECT_NE(d.message.find("is defined but never used"), std::string::npos)
          << name << ": " << formatText(d);
  }
}

}  // namespace
}  // namespace jcf

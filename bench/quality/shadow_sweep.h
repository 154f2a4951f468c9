#pragma once
// The shadow section of quality_bench: map size x (hard, soft with N taps), each point timed
// against Scientific on llvmpipe, priced by the budget model and held against shadow rays on a
// real molecule and on the accuracy tests' small scene (docs/accuracy.md "Shadows").

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "jcf/budget/profile.h"
#include "jcf/render/renderer.h"
#include "quality_point.h"

namespace jcf::quality {

struct ShadowSweepInput {
  const render::Scene* molecule = nullptr;
  const budget::Profile* profile = nullptr;
  nlohmann::json scientific;             // the style every point edits
  render::Renderer* baseline = nullptr;  // Scientific at timeSize, the time ratio's base
  int frames = 9, errorSize = 192, timeSize = 384;
  bool quick = false;
};

struct ShadowSweep {
  std::vector<QualityPoint> points;
  std::vector<std::string> notes;  // the references' cost and the no-shadow errors, for scale
};

ShadowSweep shadowSweep(const ShadowSweepInput& in);

// The "Shadows" section of quality.md: the plot, the notes, the table, the hard and soft picks
// (indices into `points`, -1 when none fits) against the JCF's shipped defaults.
std::string shadowSection(const std::vector<QualityPoint>& points, const ShadowSweep& sweep,
                          int hardPick, int softPick, double noise, const std::string& plotError);

// The accuracy tests' scene (tests/accuracy/gpu_frame.cpp smallScene): four spheres of
// different sizes, one partly in front of another, and a two-coloured connector.
render::Scene shadowTestScene();

}  // namespace jcf::quality

#pragma once
// The measurement of bench/style_cost: every style renders the same molecule at the same size,
// frames interleaved across styles (A E F S A E F S ...) so that load on the shared machine hits
// all of them alike; each frame's passes are glFinish-bracketed (Renderer::render(scene, true)).

#include <map>
#include <string>
#include <vector>

#include "jcf/render/renderer.h"

namespace jcf::style_cost {

struct PassFigure {
  std::string pass;
  double medianMs = 0;
  double cyclesPerPixel = 0;  // budget model, mid-range profile
  double samplesPerPixel = 0;
};

struct StyleFigure {
  std::string name;
  double medianMs = 0;         // median over the frames of the sum of their passes
  double ratioToBaseline = 0;  // median over rounds of (this frame / baseline frame, same round)
  double cyclesPerPixel = 0;   // budget model, mid-range, the whole frame
  double samplesPerPixel = 0;
  bool fitsBudget = false;
  std::string overLimits;
  std::vector<PassFigure> passes;  // in plan order
};

struct StyleUnderTest {
  std::string name;
  render::Renderer* renderer = nullptr;
};

double median(std::vector<double> v);

// Renders one warm-up frame per style, then `rounds` rounds of one frame per style. Fills
// name, medianMs, ratioToBaseline and each pass's medianMs; the budget fields are the caller's.
std::vector<StyleFigure> measureInterleaved(const std::vector<StyleUnderTest>& styles,
                                            const std::string& baseline, const render::Scene& scene,
                                            int rounds);

}  // namespace jcf::style_cost

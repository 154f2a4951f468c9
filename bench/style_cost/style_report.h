#pragma once
// What bench/style_cost writes: style_cost.json (the figures) and style_cost.md (tables: each
// style's frame time, ratio to Scientific and mid-range cycles/px, per-pass times, and a
// before/after table when given the JSON of an earlier run).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "style_measure.h"

namespace jcf::style_cost {

struct RunInfo {
  std::string molecule, renderer;
  std::size_t atoms = 0, bonds = 0;
  int width = 0, height = 0, rounds = 0;
  std::string baseline;
  double seconds = 0;
};

nlohmann::json toJson(const RunInfo& run, const std::vector<StyleFigure>& styles);
// `before` is an earlier run's toJson (null: no before/after table); `beforeLabel` names it.
std::string toMarkdown(const RunInfo& run, const std::vector<StyleFigure>& styles,
                       const nlohmann::json& before, const std::string& beforeLabel);

}  // namespace jcf::style_cost

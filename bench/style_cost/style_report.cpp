#include "style_report.h"

#include <cstdio>
#include <sstream>

namespace jcf::style_cost {
namespace {

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

const nlohmann::json* styleIn(const nlohmann::json& run, const std::string& name) {
  if (!run.is_object() || !run.contains("styles")) return nullptr;
  for (const auto& s : run["styles"])
    if (s.value("name", "") == name) return &s;
  return nullptr;
}

}  // namespace

nlohmann::json toJson(const RunInfo& run, const std::vector<StyleFigure>& styles) {
  nlohmann::json out{{"molecule", run.molecule},
                     {"atoms", run.atoms},
                     {"bonds", run.bonds},
                     {"width", run.width},
                     {"height", run.height},
                     {"rounds", run.rounds},
                     {"renderer", run.renderer},
                     {"baseline", run.baseline},
                     {"budgetProfile", "mid-range"},
                     {"seconds", run.seconds},
                     {"styles", nlohmann::json::array()}};
  for (const auto& s : styles) {
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& p : s.passes)
      passes.push_back({{"pass", p.pass},
                        {"medianMs", p.medianMs},
                        {"cyclesPerPixel", p.cyclesPerPixel},
                        {"samplesPerPixel", p.samplesPerPixel}});
    out["styles"].push_back({{"name", s.name},
                             {"medianMs", s.medianMs},
                             {"ratioToBaseline", s.ratioToBaseline},
                             {"cyclesPerPixel", s.cyclesPerPixel},
                             {"samplesPerPixel", s.samplesPerPixel},
                             {"fitsBudget", s.fitsBudget},
                             {"overLimits", s.overLimits},
                             {"passes", passes}});
  }
  return out;
}

std::string toMarkdown(const RunInfo& run, const std::vector<StyleFigure>& styles,
                       const nlohmann::json& before, const std::string& beforeLabel) {
  std::ostringstream md;
  md << "# Frame cost of the paper styles (style_cost)\n\n"
     << "Written by `scripts/bench-style-cost` (`build/bin/style_cost`); discussed in "
        "[docs/runtime.md](../../docs/runtime.md) \"Frame cost of the styles\". Molecule `"
     << run.molecule << "` (" << run.atoms << " atoms, " << run.bonds << " bonds), " << run.width
     << " x " << run.height << ", " << run.renderer << ". " << run.rounds
     << " rounds of one frame per style, interleaved; a frame is the sum of its "
        "glFinish-bracketed passes; figures are medians, the ratio is the median over rounds of "
        "(style frame / "
     << run.baseline
     << " frame of the same round). Cycles/px: the budget model (`compiler/budget`) on "
        "`configs/budgets/mid-range.json`, the whole frame per output pixel. Whole run: "
     << fixed(run.seconds, 0) << " s.\n\n";
  md << "| style | frame ms | x " << run.baseline
     << " | mid-range cycles/px | samples/px | fits mid-range |\n|---|---|---|---|---|---|\n";
  for (const auto& s : styles)
    md << "| " << s.name << " | " << fixed(s.medianMs, 1) << " | " << fixed(s.ratioToBaseline, 2)
       << " | " << fixed(s.cyclesPerPixel, 1) << " | " << fixed(s.samplesPerPixel, 1) << " | "
       << (s.fitsBudget ? "yes" : "no: " + s.overLimits) << " |\n";
  if (!before.is_null()) {
    md << "\n## Before and after\n\nBefore: " << beforeLabel << " (" << before.value("renderer", "")
       << ", " << before.value("width", 0) << " x " << before.value("height", 0) << ", "
       << before.value("rounds", 0) << " rounds). After: this run.\n\n"
       << "| style | frame ms before | after | x " << run.baseline
       << " before | after | cycles/px before | after |\n|---|---|---|---|---|---|---|\n";
    for (const auto& s : styles) {
      const nlohmann::json* b = styleIn(before, s.name);
      if (!b) continue;
      md << "| " << s.name << " | " << fixed(b->value("medianMs", 0.0), 1) << " | "
         << fixed(s.medianMs, 1) << " | " << fixed(b->value("ratioToBaseline", 0.0), 2) << " | "
         << fixed(s.ratioToBaseline, 2) << " | " << fixed(b->value("cyclesPerPixel", 0.0), 1)
         << " | " << fixed(s.cyclesPerPixel, 1) << " |\n";
    }
  }
  md << "\n## Passes\n";
  for (const auto& s : styles) {
    md << "\n### " << s.name << "\n\n";
    const nlohmann::json* b = before.is_null() ? nullptr : styleIn(before, s.name);
    md << "| pass | ms | cycles/px | samples/px |" << (b ? " ms before | cycles/px before |" : "")
       << "\n|---|---|---|---|" << (b ? "---|---|" : "") << "\n";
    for (const auto& p : s.passes) {
      md << "| " << p.pass << " | " << fixed(p.medianMs, 1) << " | " << fixed(p.cyclesPerPixel, 2)
         << " | " << fixed(p.samplesPerPixel, 2) << " |";
      if (b) {
        const nlohmann::json* bp = nullptr;
        for (const auto& q : (*b)["passes"])
          if (q.value("pass", "") == p.pass) bp = &q;
        md << (bp ? " " + fixed(bp->value("medianMs", 0.0), 1) + " | " +
                        fixed(bp->value("cyclesPerPixel", 0.0), 2) + " |"
                  : " - | - |");
      }
      md << "\n";
    }
    if (b)
      for (const auto& q : (*b)["passes"]) {
        bool still = false;
        for (const auto& p : s.passes) still = still || p.pass == q.value("pass", "");
        if (!still)
          md << "| ~~" << q.value("pass", "") << "~~ (gone) | - | - | - | "
             << fixed(q.value("medianMs", 0.0), 1) << " | "
             << fixed(q.value("cyclesPerPixel", 0.0), 2) << " |\n";
      }
  }
  return md.str();
}

}  // namespace jcf::style_cost

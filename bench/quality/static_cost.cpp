#include "static_cost.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "jcf/budget/cost.h"
#include "jcf/budget/verdict.h"
#include "jcf/validate.h"

namespace jcf::quality {

pipeline::CompileOutput compileJcf(const std::string& text, const std::string& name) {
  LoadResult loaded = loadConfigText(text, name);
  if (!loaded.config) throw std::runtime_error(name + ": " + formatText(loaded.diagnostics));
  pipeline::CompileOutput out = pipeline::compileConfig(*loaded.config, text, name);
  if (!out.ok()) throw std::runtime_error(name + ": " + spirv::formatDiagnostics(out.diagnostics));
  return out;
}

StaticCost staticCost(const pipeline::CompileOutput& compiled, const std::string& effectPrefix,
                      const budget::Profile& profile) {
  std::map<std::string, budget::ProgramCost> costs;
  StaticCost out;
  std::vector<std::string> over;
  for (const auto& p : compiled.programs) {
    std::string_view vs, fs;
    for (const auto& bp : compiled.bundle.programs)
      if (bp.name == p.name) {
        vs = bp.vertexSource;
        fs = bp.fragmentSource;
      }
    budget::ProgramCost cost =
        budget::analyzeProgram(p.name, p.vertexSpirv, p.fragmentSpirv, vs, fs);
    costs[p.name] = cost;
    for (const auto& alias : p.aliases) costs[alias] = cost;
    budget::Verdict v = budget::checkProgram(cost, profile);
    for (const auto& limit : v.exceeded()) over.push_back(p.name + " " + limit);
  }
  budget::FrameCost frame = budget::frameCost(compiled.bundle, costs, profile);
  for (const auto& row : frame.rows)
    if (row.program.rfind(effectPrefix, 0) == 0) {
      out.effectCyclesPerPixel += row.cyclesPerPixel;
      out.programCycles = std::max(out.programCycles, row.programCycles);
    }
  out.frameCyclesPerPixel = frame.cyclesPerPixel;
  out.frameSamplesPerPixel = frame.samplesPerPixel;
  for (const auto& limit : budget::checkFrame("frame", frame, profile).exceeded())
    over.push_back(limit);
  out.fits = over.empty();
  out.frame = std::move(frame);
  for (const auto& o : over) out.overLimits += (out.overLimits.empty() ? "" : "; ") + o;
  return out;
}

}  // namespace jcf::quality

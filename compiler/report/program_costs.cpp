#include "report/program_costs.h"

namespace jcf::report {
namespace {

const bundle::Program* bundleProgram(const bundle::Bundle& b, const std::string& name) {
  for (const auto& p : b.programs)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

std::map<std::string, budget::ProgramCost> costsOf(const pipeline::CompileOutput& compiled) {
  std::map<std::string, budget::ProgramCost> costs;
  for (const auto& p : compiled.programs) {
    const bundle::Program* bp = bundleProgram(compiled.bundle, p.name);
    budget::ProgramCost cost = budget::analyzeProgram(p.name, p.vertexSpirv, p.fragmentSpirv,
                                                      bp ? bp->vertexSource : std::string_view{},
                                                      bp ? bp->fragmentSource : std::string_view{});
    costs[p.name] = cost;
    for (const auto& alias : p.aliases) costs[alias] = cost;
  }
  return costs;
}

}  // namespace jcf::report

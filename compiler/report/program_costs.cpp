#include "report/program_costs.h"

namespace jcf::report {
namespace {

const bundle::Program* bundleProgram(const bundle::Bundle& b, const std::string& name) {
  for (const auto& p : b.programs)
    if (p.name == name) return &p;
  return nullptr;
}

void appendSized(std::string& key, const void* data, std::size_t bytes) {
  key.append(std::to_string(bytes)).push_back(':');
  key.append(static_cast<const char*>(data), bytes);
}

}  // namespace

budget::ProgramCost CostMemo::program(const std::string& name, const spirv::Words& vertex,
                                      const spirv::Words& fragment, std::string_view vertexEssl,
                                      std::string_view fragmentEssl) {
  std::string key;
  appendSized(key, vertex.data(), vertex.size() * sizeof(std::uint32_t));
  appendSized(key, fragment.data(), fragment.size() * sizeof(std::uint32_t));
  appendSized(key, vertexEssl.data(), vertexEssl.size());
  appendSized(key, fragmentEssl.data(), fragmentEssl.size());
  budget::ProgramCost cost = programs_.get(key, [&] {
    return budget::analyzeProgram(name, vertex, fragment, vertexEssl, fragmentEssl);
  });
  cost.name = name;  // the memo's entry may be a twin's
  return cost;
}

budget::StageCost CostMemo::stage(const spirv::Words& words, budget::Stage stage) {
  std::string key(1, stage == budget::Stage::Vertex ? 'v' : 'f');
  appendSized(key, words.data(), words.size() * sizeof(std::uint32_t));
  return stages_.get(key, [&] { return budget::analyzeStage(words, stage); });
}

std::map<std::string, budget::ProgramCost> costsOf(const pipeline::CompileOutput& compiled,
                                                   CostMemo& memo) {
  std::map<std::string, budget::ProgramCost> costs;
  for (const auto& p : compiled.programs) {
    const bundle::Program* bp = bundleProgram(compiled.bundle, p.name);
    budget::ProgramCost cost = memo.program(p.name, p.vertexSpirv, p.fragmentSpirv,
                                            bp ? bp->vertexSource : std::string_view{},
                                            bp ? bp->fragmentSource : std::string_view{});
    costs[p.name] = cost;
    for (const auto& alias : p.aliases) costs[alias] = cost;
  }
  return costs;
}

}  // namespace jcf::report

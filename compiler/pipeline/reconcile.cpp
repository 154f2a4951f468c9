#include "pipeline/reconcile.h"

#include <algorithm>
#include <set>

namespace jcf::pipeline {
namespace {

bool declaresSampler(const bundle::Program& program, const std::string& sampler) {
  return std::any_of(program.samplers.begin(), program.samplers.end(),
                     [&](const bundle::SamplerBinding& s) { return s.name == sampler; });
}

void dropUnreadInputs(plan::FramePlan& plan,
                      const std::map<std::string, bundle::Program>& programs) {
  for (auto& pass : plan.passes) {
    auto program = programs.find(pass.program);
    if (program == programs.end()) continue;
    std::erase_if(pass.inputs, [&](const plan::PlanInput& in) {
      if (declaresSampler(program->second, in.sampler)) return false;
      plan.skipped.push_back("pass " + pass.name + ": specialized " + pass.program +
                             " no longer reads " + in.sampler + " (" + in.target +
                             "): the input is dropped");
      return true;
    });
  }
}

// Walks the passes backwards from the output: a pass is live when a later live pass (or the
// output) reads what it writes.
void dropDeadPasses(plan::FramePlan& plan) {
  std::set<std::string> read{plan::kOutputTarget};
  std::vector<bool> live(plan.passes.size(), false);
  for (std::size_t i = plan.passes.size(); i-- > 0;) {
    plan::PlanPass& pass = plan.passes[i];
    if (pass.kind == bundle::PassKind::Resolve) {
      // Each resolve lives on its own: a normal buffer nothing reads is not resolved.
      std::erase_if(pass.resolves, [&](const plan::PlanResolve& r) {
        if (read.count(r.destination)) return false;
        plan.skipped.push_back("resolve " + r.source + " -> " + r.destination +
                               ": nothing reads it: not resolved");
        return true;
      });
      live[i] = !pass.resolves.empty();
      for (const auto& r : pass.resolves) read.insert(r.source);
      continue;
    }
    bool writesRead =
        std::any_of(pass.colorTargets.begin(), pass.colorTargets.end(),
                    [&](const plan::PlanAttachment& a) { return read.count(a.target); });
    if (pass.depthWrite && !pass.depthTarget.empty() && read.count(pass.depthTarget))
      writesRead = true;
    if (!writesRead) continue;
    live[i] = true;
    for (const auto& in : pass.inputs) read.insert(in.target);
    if (pass.depthTest && !pass.depthTarget.empty()) read.insert(pass.depthTarget);
  }
  std::vector<plan::PlanPass> kept;
  for (std::size_t i = 0; i < plan.passes.size(); ++i) {
    if (live[i]) {
      kept.push_back(std::move(plan.passes[i]));
    } else {
      plan.skipped.push_back("pass " + plan.passes[i].name +
                             ": nothing reads what it draws any more: the pass is dropped");
    }
  }
  plan.passes = std::move(kept);
}

void dropUnusedTargets(plan::FramePlan& plan) {
  std::set<std::string> used{plan::kOutputTarget};
  for (const auto& pass : plan.passes) {
    for (const auto& a : pass.colorTargets) used.insert(a.target);
    if (!pass.depthTarget.empty()) used.insert(pass.depthTarget);
    for (const auto& in : pass.inputs) used.insert(in.target);
    for (const auto& r : pass.resolves) used.insert({r.source, r.destination});
  }
  std::erase_if(plan.targets, [&](const plan::PlanTarget& t) {
    if (used.count(t.name)) return false;
    plan.skipped.push_back("target " + t.name + ": no pass uses it any more: not allocated");
    return true;
  });
}

void dropUnusedPrograms(plan::FramePlan& plan) {
  std::set<std::string> used;
  for (const auto& pass : plan.passes)
    if (!pass.program.empty()) used.insert(pass.program);
  std::erase_if(plan.programs,
                [&](const variants::ProgramRequest& r) { return used.count(r.name) == 0; });
}

}  // namespace

void reconcilePlan(plan::FramePlan& plan, const std::map<std::string, bundle::Program>& programs) {
  dropUnreadInputs(plan, programs);
  dropDeadPasses(plan);
  dropUnusedTargets(plan);
  dropUnusedPrograms(plan);
}

}  // namespace jcf::pipeline

#include "report/fix_trials.h"

#include <set>
#include <utility>

#include "jcf/budget/verdict.h"
#include "pipeline/compile_config.h"
#include "pipeline/parallel.h"
#include "report/program_costs.h"

namespace jcf::report {

FixTrials::FixTrials(std::string configName, const budget::Profile& profile,
                     variants::ProgramBuilder& builder, CostMemo& costs)
    : configName_(std::move(configName)), profile_(profile), builder_(builder), costs_(costs) {}

FixTrials::Trial FixTrials::compile(const Candidate& candidate) {
  Trial trial;
  pipeline::CompileOutput compiled =
      pipeline::compileConfig(candidate.changed, "", configName_, builder_);
  if (compiled.ok()) {
    trial.compiled = true;
    trial.costs = costsOf(compiled, costs_);
    trial.bundle = std::move(compiled.bundle);
  }
  return trial;
}

void FixTrials::prepare(const std::vector<std::vector<Candidate>>& candidates, int jobs) {
  std::vector<const Candidate*> fresh;
  std::set<std::string> seen;
  for (const auto& list : candidates)
    for (const Candidate& c : list)
      if (!trials_.count(c.description) && seen.insert(c.description).second) fresh.push_back(&c);
  std::vector<Trial> results(fresh.size());
  pipeline::runIndexed(fresh.size(), jobs, [&](std::size_t i) { results[i] = compile(*fresh[i]); });
  for (std::size_t i = 0; i < fresh.size(); ++i)
    trials_.emplace(fresh[i]->description, std::move(results[i]));
}

const FixTrials::Trial& FixTrials::trialOf(const Candidate& candidate) {
  const auto found = trials_.find(candidate.description);
  if (found != trials_.end()) return found->second;
  return trials_.emplace(candidate.description, compile(candidate)).first->second;
}

std::optional<double> FixTrials::measure(const Candidate& candidate, const std::string& subject,
                                         const std::string& limit) {
  const Trial& trial = trialOf(candidate);
  if (!trial.compiled) return std::nullopt;
  budget::Verdict verdict;
  if (subject.empty()) {
    verdict = budget::checkFrame("frame", budget::frameCost(trial.bundle, trial.costs, profile_),
                                 profile_);
  } else {
    const auto it = trial.costs.find(subject);
    if (it == trial.costs.end()) return 0.0;  // the change removed the program altogether
    verdict = budget::checkProgram(it->second, profile_);
  }
  for (const auto& line : verdict.lines)
    if (line.limit == limit) return line.value;
  return std::nullopt;
}

}  // namespace jcf::report

#include "report/fix_trials.h"

#include <utility>

#include "jcf/budget/verdict.h"
#include "pipeline/compile_config.h"
#include "report/program_costs.h"

namespace jcf::report {

FixTrials::FixTrials(std::string configName, const budget::Profile& profile)
    : configName_(std::move(configName)), profile_(profile) {}

const FixTrials::Trial& FixTrials::trialOf(const Candidate& candidate) {
  const auto found = trials_.find(candidate.description);
  if (found != trials_.end()) return found->second;
  Trial trial;
  pipeline::CompileOutput compiled =
      pipeline::compileConfig(candidate.changed, "", configName_, builder_);
  if (compiled.ok()) {
    trial.compiled = true;
    trial.costs = costsOf(compiled);
    trial.bundle = std::move(compiled.bundle);
  }
  return trials_.emplace(candidate.description, std::move(trial)).first->second;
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

#pragma once
// Measures candidate JCF fixes by recompiling the changed config. Each candidate compiles once
// per report however many OVER lines try it, which bounds the report's work by the number of
// distinct candidates (a few per used shader and light; validation bounds both counts).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "jcf/budget/cost.h"
#include "jcf/budget/profile.h"
#include "jcf/bundle/bundle.h"
#include "report/fix_suggestions.h"
#include "report/program_costs.h"
#include "variants/program_builder.h"

namespace jcf::report {

class FixTrials {
 public:
  // Trials compile with `builder` (a trial rebuilds only the programs it changes) and are
  // costed through `costs` (a trial's unchanged programs are not analyzed again).
  FixTrials(std::string configName, const budget::Profile& profile,
            variants::ProgramBuilder& builder, CostMemo& costs);

  // Compiles every candidate not yet tried, on up to `jobs` threads, so that measure() only
  // looks results up. Optional: measure() compiles a candidate it has not seen.
  void prepare(const std::vector<std::vector<Candidate>>& candidates, int jobs);

  // The value of `limit` for program `subject` ("" = the frame) with the candidate applied;
  // 0 when the change removes the program, nullopt when the changed config does not compile or
  // has no such limit.
  std::optional<double> measure(const Candidate& candidate, const std::string& subject,
                                const std::string& limit);

 private:
  struct Trial {
    bool compiled = false;
    bundle::Bundle bundle;
    std::map<std::string, budget::ProgramCost> costs;
  };
  const Trial& trialOf(const Candidate& candidate);
  Trial compile(const Candidate& candidate);

  std::string configName_;
  const budget::Profile& profile_;
  variants::ProgramBuilder& builder_;
  CostMemo& costs_;
  std::map<std::string, Trial> trials_;  // by candidate description, unique within a report
};

}  // namespace jcf::report

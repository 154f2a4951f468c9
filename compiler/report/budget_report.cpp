#include "report/budget_report.h"

#include <cmath>
#include <limits>

#include "jcf/budget/cost.h"
#include "plan/frame_plan.h"
#include "report/fix_suggestions.h"
#include "report/fix_trials.h"
#include "report/program_costs.h"
#include "variants/program_builder.h"

namespace jcf::report {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

double longestCycles(const budget::StageCost& s, const budget::Throughput& t) {
  return s.longestPath ? budget::cycles(*s.longestPath, t) : kUnbounded;
}

const variants::ProgramRequest* requestFor(const pipeline::CompileOutput& c,
                                           const std::string& name) {
  for (const auto& r : c.plan.programs)
    if (r.name == name) return &r;
  return nullptr;
}

std::string fixMessage(const Config& config, FixTrials& trials, const std::string& subject,
                       const std::string& shader, const budget::VerdictLine& line,
                       const budget::Profile& profile) {
  std::string head = (subject.empty() ? std::string() : subject + ": ") + line.limit + " " +
                     jcf::shortestNumber(std::round(line.value * 10) / 10) + " over the " +
                     jcf::shortestNumber(line.maximum) + " of profile " + profile.name;
  std::string best;
  double bestSaving = 0;
  // A program from no shader definition (shadow maps) can only be helped by its lights.
  std::string scope = subject.empty() ? "" : (shader.empty() ? std::string(kLightsOnly) : shader);
  for (const auto& candidate : candidateFixes(config, scope)) {
    auto value = trials.measure(candidate, subject, line.limit);
    if (!value || line.value - *value <= bestSaving) continue;
    bestSaving = line.value - *value;
    best = candidate.description + " saves about " +
           jcf::shortestNumber(std::round(bestSaving * 10) / 10) + " (" + candidate.pointer + ")";
  }
  if (best.empty())
    return head + ": no single JCF change lowers it; simplify the shading or drop an effect";
  return head + ": " + best;
}

}  // namespace

bool BudgetReport::pass() const {
  if (!frameVerdict.pass()) return false;
  for (const auto& p : programs)
    if (!p.verdict.pass()) return false;
  return true;
}

BudgetReport buildReport(const Config& config, const std::string& configName,
                         const pipeline::CompileOutput& compiled, const budget::Profile& profile) {
  BudgetReport report;
  report.config = configName;
  report.profile = profile.name;
  report.throughput = profile.throughput;
  auto costs = costsOf(compiled);
  variants::ProgramBuilder builder;
  for (const auto& p : compiled.programs) {
    ProgramRow row;
    row.program = p.name;
    for (const auto& pass : compiled.bundle.passes)
      if (compiled.bundle.programs.at(pass.program).name == p.name) row.passes.push_back(pass.name);
    row.cost = costs[p.name];
    row.verdict = budget::checkProgram(row.cost, profile);
    if (row.cost.fragment.longestPath) row.arithmetic = row.cost.fragment.longestPath->arithmetic();
    if (const auto* request = requestFor(compiled, p.name)) {
      auto baseline = builder.buildUnspecialized(*request);
      if (baseline.ok()) {
        budget::StageCost fs =
            budget::analyzeStage(baseline.value.fragment, budget::Stage::Fragment);
        if (fs.longestPath) {
          row.unspecializedFragmentCycles = longestCycles(fs, profile.throughput);
          row.unspecializedArithmetic = fs.longestPath->arithmetic();
        } else {
          row.unspecializedUnbounded = true;
        }
      }
    }
    report.programs.push_back(std::move(row));
  }
  report.frame = budget::frameCost(compiled.bundle, costs, profile);
  report.frameVerdict = budget::checkFrame(configName, report.frame, profile);

  FixTrials trials(configName, profile);
  for (const auto& row : report.programs)
    for (const auto& line : row.verdict.lines)
      if (!line.pass()) {
        const auto* request = requestFor(compiled, row.program);
        report.overMessages.push_back(fixMessage(config, trials, row.program,
                                                 request ? request->jcfShader : "", line, profile));
      }
  for (const auto& line : report.frameVerdict.lines)
    if (!line.pass())
      report.overMessages.push_back(fixMessage(config, trials, "", "", line, profile));
  return report;
}

}  // namespace jcf::report

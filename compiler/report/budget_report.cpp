#include "report/budget_report.h"

#include <cmath>
#include <limits>

#include "backend/source_digest.h"
#include "jcf/budget/cost.h"
#include "pipeline/parallel.h"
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

// An OVER verdict line, the program it is about ("" = the frame) and the scope of its fixes.
struct OverLine {
  std::string subject;
  std::string scope;  // candidateFixes' shader scope
  budget::VerdictLine line;
};

std::vector<OverLine> overLines(const BudgetReport& report,
                                const pipeline::CompileOutput& compiled) {
  std::vector<OverLine> out;
  for (const auto& row : report.programs)
    for (const auto& line : row.verdict.lines)
      if (!line.pass()) {
        const auto* request = requestFor(compiled, row.program);
        const std::string shader = request ? request->jcfShader : "";
        // A program from no shader definition (shadow maps) can only be helped by its lights.
        out.push_back({row.program, shader.empty() ? std::string(kLightsOnly) : shader, line});
      }
  for (const auto& line : report.frameVerdict.lines)
    if (!line.pass()) out.push_back({"", "", line});
  return out;
}

std::string fixMessage(const OverLine& over, const std::vector<Candidate>& candidates,
                       FixTrials& trials, const budget::Profile& profile) {
  const budget::VerdictLine& line = over.line;
  std::string head = (over.subject.empty() ? std::string() : over.subject + ": ") + line.limit +
                     " " + jcf::shortestNumber(std::round(line.value * 10) / 10) + " over the " +
                     jcf::shortestNumber(line.maximum) + " of profile " + profile.name;
  std::string best;
  double bestSaving = 0;
  for (const auto& candidate : candidates) {
    auto value = trials.measure(candidate, over.subject, line.limit);
    if (!value || line.value - *value <= bestSaving) continue;
    bestSaving = line.value - *value;
    best = candidate.description + " saves about " +
           jcf::shortestNumber(std::round(bestSaving * 10) / 10) + " (" + candidate.pointer + ")";
  }
  if (best.empty())
    return head + ": no single JCF change lowers it; simplify the shading or drop an effect";
  return head + ": " + best;
}

ProgramRow rowOf(const pipeline::CompiledProgram& p, const pipeline::CompileOutput& compiled,
                 const budget::ProgramCost& cost, const budget::Profile& profile,
                 variants::ProgramBuilder& builder, CostMemo& costs) {
  ProgramRow row;
  row.program = p.name;
  for (const auto& pass : compiled.bundle.passes)
    if (pass.program < compiled.bundle.programs.size() &&
        compiled.bundle.programs[pass.program].name == p.name)
      row.passes.push_back(pass.name);
  row.cost = cost;
  for (const auto& bp : compiled.bundle.programs)
    if (bp.name == p.name)
      row.sourceDigest = backend::sourceDigest(bp.vertexSource, bp.fragmentSource);
  row.verdict = budget::checkProgram(row.cost, profile);
  if (row.cost.fragment.longestPath) row.arithmetic = row.cost.fragment.longestPath->arithmetic();
  if (const auto* request = requestFor(compiled, p.name)) {
    auto baseline = builder.buildUnspecialized(*request);
    if (baseline.ok()) {
      budget::StageCost fs = costs.stage(baseline.value.fragment, budget::Stage::Fragment);
      if (fs.longestPath) {
        row.unspecializedFragmentCycles = longestCycles(fs, profile.throughput);
        row.unspecializedArithmetic = fs.longestPath->arithmetic();
      } else {
        row.unspecializedUnbounded = true;
      }
    }
  }
  return row;
}

}  // namespace

bool BudgetReport::pass() const {
  if (!frameVerdict.pass()) return false;
  for (const auto& p : programs)
    if (!p.verdict.pass()) return false;
  return true;
}

BudgetReport buildReport(const Config& config, const std::string& configName,
                         const pipeline::CompileOutput& compiled, const budget::Profile& profile,
                         int jobs) {
  variants::ProgramBuilder builder;
  CostMemo costs;
  return buildReport(config, configName, compiled, profile, builder, costs, jobs);
}

BudgetReport buildReport(const Config& config, const std::string& configName,
                         const pipeline::CompileOutput& compiled, const budget::Profile& profile,
                         variants::ProgramBuilder& builder, CostMemo& memo, int jobs) {
  BudgetReport report;
  report.config = configName;
  report.profile = profile.name;
  report.throughput = profile.throughput;
  report.device = profile.device;
  auto costs = costsOf(compiled, memo);
  report.programs.resize(compiled.programs.size());
  pipeline::runIndexed(compiled.programs.size(), jobs, [&](std::size_t i) {
    const auto& p = compiled.programs[i];
    report.programs[i] = rowOf(p, compiled, costs.at(p.name), profile, builder, memo);
  });
  report.frame = budget::frameCost(compiled.bundle, costs, profile);
  report.frameVerdict = budget::checkFrame(configName, report.frame, profile);

  const std::vector<OverLine> over = overLines(report, compiled);
  std::vector<std::vector<Candidate>> candidates;
  for (const OverLine& o : over) candidates.push_back(candidateFixes(config, o.scope));
  FixTrials trials(configName, profile, builder, memo);
  trials.prepare(candidates, jobs);
  for (std::size_t i = 0; i < over.size(); ++i)
    report.overMessages.push_back(fixMessage(over[i], candidates[i], trials, profile));
  return report;
}

}  // namespace jcf::report

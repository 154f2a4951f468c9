#include "report/budget_report.h"

#include <cmath>
#include <limits>

#include "jcf/budget/cost.h"
#include "plan/frame_plan.h"
#include "report/fix_suggestions.h"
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

const bundle::Program* bundleProgram(const bundle::Bundle& b, const std::string& name) {
  for (const auto& p : b.programs)
    if (p.name == name) return &p;
  return nullptr;
}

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

// The value of `limit` for `subject` ("" = the frame) after a change, or nullopt.
std::optional<double> measure(const Config& changed, const std::string& configName,
                              const std::string& subject, const std::string& limit,
                              const budget::Profile& profile) {
  pipeline::CompileOutput c = pipeline::compileConfig(changed, "", configName);
  if (!c.ok()) return std::nullopt;
  auto costs = costsOf(c);
  budget::Verdict v;
  if (subject.empty()) {
    v = budget::checkFrame("frame", budget::frameCost(c.bundle, costs, profile), profile);
  } else {
    auto it = costs.find(subject);
    if (it == costs.end()) return 0.0;  // the change removed the program altogether
    v = budget::checkProgram(it->second, profile);
  }
  for (const auto& line : v.lines)
    if (line.limit == limit) return line.value;
  return std::nullopt;
}

std::string fixMessage(const Config& config, const std::string& configName,
                       const std::string& subject, const std::string& shader,
                       const budget::VerdictLine& line, const budget::Profile& profile) {
  std::string head = (subject.empty() ? std::string() : subject + ": ") + line.limit + " " +
                     jcf::shortestNumber(std::round(line.value * 10) / 10) + " over the " +
                     jcf::shortestNumber(line.maximum) + " of profile " + profile.name;
  std::string best;
  double bestSaving = 0;
  // A program from no shader definition (shadow maps) can only be helped by its lights.
  std::string scope = subject.empty() ? "" : (shader.empty() ? std::string(kLightsOnly) : shader);
  for (const auto& candidate : candidateFixes(config, scope)) {
    auto value = measure(candidate.changed, configName, subject, line.limit, profile);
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

  for (const auto& row : report.programs)
    for (const auto& line : row.verdict.lines)
      if (!line.pass()) {
        const auto* request = requestFor(compiled, row.program);
        report.overMessages.push_back(fixMessage(config, configName, row.program,
                                                 request ? request->jcfShader : "", line, profile));
      }
  for (const auto& line : report.frameVerdict.lines)
    if (!line.pass())
      report.overMessages.push_back(fixMessage(config, configName, "", "", line, profile));
  return report;
}

}  // namespace jcf::report

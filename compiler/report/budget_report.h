#pragma once
// The budget report of one compiled config against a profile: each program's cost (and the
// cost of the same shader unspecialized), the frame total per pixel, PASS/OVER verdicts, and
// for every OVER a fix in JCF terms with its measured saving.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "backend/mesa_backend.h"
#include "jcf/budget/cost.h"
#include "jcf/budget/profile.h"
#include "jcf/budget/verdict.h"
#include "jcf/model.h"
#include "pipeline/compile_config.h"
#include "report/program_costs.h"

namespace jcf::report {

struct ProgramRow {
  std::string program;
  std::vector<std::string> passes;  // the passes that draw with it
  budget::ProgramCost cost;
  budget::Verdict verdict;
  std::optional<double> unspecializedFragmentCycles;  // longest path; nullopt when unbounded
  bool unspecializedUnbounded = false;
  // Arithmetic ops (FMA + CVT + SFU) on the fragment longest path, specialized and not: the
  // saving without the load/store pipe, whose weight makes every uniform load expensive.
  double arithmetic = 0;
  std::optional<double> unspecializedArithmetic;
  std::string sourceDigest;  // backend::sourceDigest of its ESSL: the key of measured tables
  // Mesa's statistics of the same ESSL (or why there are none); unset when Mesa was not run.
  std::optional<backend::MesaProgramResult> mesa;
};

// Whether a real compiler's figures stand beside the model's, and which; the verdicts are the
// model's either way.
struct BackendSummary {
  std::string backend;             // "mesa-valhall" when Mesa ran, else ""
  std::string tool, version, gpu;  // the bifrost_compiler used, its Mesa version, --gpu
  std::string modelOnly = "no --backend given";  // why not, when backend is ""
  bool used() const { return !backend.empty(); }
};

struct BudgetReport {
  std::string config;
  std::string profile;
  budget::Throughput throughput;  // the profile's per-pipe weights
  budget::DeviceFigures device;   // the profile's clock and bandwidth (frame rates)
  std::vector<ProgramRow> programs;
  budget::FrameCost frame;
  budget::Verdict frameVerdict;
  std::vector<std::string> overMessages;  // one per OVER line, with the JCF fix
  BackendSummary backend;
  bool pass() const;
};

// Costs every program of `compiled` (and its unspecialized baseline), checks the profile, and
// for each OVER tries the JCF changes that would fix it, measuring each by recompiling. Works on
// up to `jobs` threads; the report is the same for every `jobs`. The baselines and the fix
// trials are built with `builder` (the compile's own, so that its memo and disk cache serve)
// and costed through `costs` (shared by every config of one jcfc call).
BudgetReport buildReport(const Config& config, const std::string& configName,
                         const pipeline::CompileOutput& compiled, const budget::Profile& profile,
                         variants::ProgramBuilder& builder, CostMemo& costs, int jobs = 1);
BudgetReport buildReport(const Config& config, const std::string& configName,
                         const pipeline::CompileOutput& compiled, const budget::Profile& profile,
                         int jobs = 1);

std::string renderText(const BudgetReport& report);
std::string renderMarkdown(const BudgetReport& report);
nlohmann::ordered_json renderJson(const BudgetReport& report);

}  // namespace jcf::report

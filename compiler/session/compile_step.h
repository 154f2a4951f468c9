#pragma once
// One JCF file through load -> compile -> budget, in process: what `jcfc compile` writes and
// `jcfc serve` pushes to its page. Nothing is written here; every failure is a value.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "jcf/budget/profile.h"
#include "jcf/diagnostic.h"
#include "jcf/model.h"
#include "pipeline/compile_config.h"
#include "report/budget_report.h"
#include "report/mesa_figures.h"
#include "variants/program_builder.h"

namespace jcf::session {

// What every compile of a session shares: the profile, one builder (its memo and the disk
// variant cache, so a second compile of an edited JCF rebuilds only what changed), the budget's
// cost memo (an unchanged program is not analyzed again), threads.
struct CompileContext {
  const budget::Profile& profile;
  variants::ProgramBuilder& builder;
  report::CostMemo& costs;
  int jobs = 1;
  const report::BackendChoice* backend = nullptr;  // null: model only, no --backend given
};

struct CompileStep {
  std::string text;              // the JCF as read ("" when unreadable)
  Diagnostics diagnostics;       // JCF diagnostics, an unreadable file among them (at 1:1)
  std::optional<Config> config;  // set when the JCF is valid
  std::optional<pipeline::CompileOutput> compiled;  // set when valid; check compiled->ok()
  std::optional<report::BudgetReport> report;       // set when compiled->ok()
  std::vector<std::uint8_t> bundleBytes;            // the encoded bundle; empty beyond 32 bits
  // Valid JCF, programs built, budget costed: a bundle exists (it may still be over budget).
  bool built() const { return report.has_value(); }
};

// `path` is read (at most kMaxDocumentBytes); diagnostics name it as given.
CompileStep compileFile(const std::string& path, const CompileContext& context);

}  // namespace jcf::session

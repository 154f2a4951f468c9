#pragma once
// Mesa's figures beside the model's: every program of a budget report compiled by the backend
// the jcfc call chose (docs/budget.md "Mesa's figures beside the model"). Never changes a
// verdict; a tool that fails leaves the program's figures empty with the reason.

#include "backend/mesa_backend.h"
#include "pipeline/compile_config.h"
#include "report/budget_report.h"

namespace jcf::report {

// Made once per jcfc call (cli/backend_setup.cpp) and shared by its configs.
struct BackendChoice {
  backend::MesaBackend* mesa = nullptr;  // null: model only, summary.modelOnly says why
  BackendSummary summary;
};

// Fills report.backend and, with a backend, each row's `mesa` (on up to `jobs` threads; each
// task writes its own row, so the report is the same for every `jobs`).
void addBackendFigures(BudgetReport& report, const pipeline::CompileOutput& compiled,
                       const BackendChoice& choice, int jobs = 1);

// "program P: message" for each program the tool failed on, in report order.
std::vector<std::string> backendFailures(const BudgetReport& report);

}  // namespace jcf::report

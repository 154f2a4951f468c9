#include "report/mesa_figures.h"

#include "pipeline/parallel.h"

namespace jcf::report {

void addBackendFigures(BudgetReport& report, const pipeline::CompileOutput& compiled,
                       const BackendChoice& choice, int jobs) {
  report.backend = choice.summary;
  if (!choice.mesa) return;
  pipeline::runIndexed(report.programs.size(), jobs, [&](std::size_t i) {
    ProgramRow& row = report.programs[i];
    for (const auto& p : compiled.bundle.programs)
      if (p.name == row.program) row.mesa = choice.mesa->compile(p.vertexSource, p.fragmentSource);
  });
}

std::vector<std::string> backendFailures(const BudgetReport& report) {
  std::vector<std::string> out;
  for (const auto& row : report.programs)
    if (row.mesa && !row.mesa->ok())
      out.push_back("program " + row.program + ": " + row.mesa->error);
  return out;
}

}  // namespace jcf::report

#pragma once
// `--backend mesa-valhall[=PATH]`, set up once per jcfc call: find bifrost_compiler, its Mesa
// version, the GPU the budget profile names. Whatever is missing makes the reports "model
// only" with the reason and a warning here; it never fails a compile.

#include <iosfwd>
#include <memory>

#include "backend/mesa_backend.h"
#include "cli/compile_command.h"
#include "jcf/budget/profile.h"
#include "report/mesa_figures.h"

namespace jcf::cli {

struct BackendSession {
  std::unique_ptr<backend::MesaBackend> mesa;  // shared by every config: its memo too
  report::BackendChoice choice;                // points at mesa
};

BackendSession setUpBackend(const CompileOptions& options, const budget::Profile& profile,
                            std::ostream& err);

}  // namespace jcf::cli

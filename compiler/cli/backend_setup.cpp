#include "cli/backend_setup.h"

#include <ostream>

#include "backend/tool_location.h"

namespace jcf::cli {
namespace {

std::string joined(const std::vector<std::string>& places) {
  std::string out;
  for (const auto& p : places) out += (out.empty() ? "" : ", ") + p;
  return out;
}

}  // namespace

BackendSession setUpBackend(const CompileOptions& options, const budget::Profile& profile,
                            std::ostream& err) {
  BackendSession session;
  report::BackendSummary& summary = session.choice.summary;
  if (options.backend.empty()) return session;
  auto modelOnly = [&](const std::string& why) {
    summary.modelOnly = why;
    err << "jcfc: warning: --backend " << options.backend << ": " << why << "; model only\n";
  };
  if (profile.gpu.empty()) {
    modelOnly("profile " + profile.name + " names no GPU");
    return session;
  }
  backend::ToolLocation tool = backend::locateBifrostCompiler(options.backendTool);
  if (!tool.found()) {
    modelOnly("bifrost_compiler not found at " + joined(tool.looked) +
              " (scripts/build-mesa-compilers builds it)");
    return session;
  }
  session.mesa = std::make_unique<backend::MesaBackend>(
      tool.path, profile.gpu, std::chrono::seconds(options.backendTimeoutSeconds));
  session.choice.mesa = session.mesa.get();
  summary.backend = options.backend;
  summary.tool = tool.path;
  summary.version = backend::mesaVersionOf(tool.path);
  summary.gpu = profile.gpu;
  summary.modelOnly.clear();
  return session;
}

}  // namespace jcf::cli

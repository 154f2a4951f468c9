#include "cli/compile_command.h"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "jcf/bundle/codec.h"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"

namespace jcf::cli {
namespace {

bool readText(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

// Writes next to the destination and renames, so a failed or interrupted run never leaves a
// truncated bundle behind for a build system to pick up.
bool writeAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes,
                     std::string& error) {
  std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      error = "cannot write " + temporary;
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    error = "cannot rename " + temporary + " to " + path + ": " + ec.message();
    std::filesystem::remove(temporary, ec);
    return false;
  }
  return true;
}

}  // namespace

int runCompile(const CompileOptions& options, std::ostream& out, std::ostream& err) {
  std::string text;
  if (!readText(options.config, text)) {
    err << options.config << ":1:1: error: cannot open the file\n";
    return 1;
  }
  LoadResult loaded = loadConfigText(text, options.config);
  err << formatText(loaded.diagnostics);
  if (!loaded.config) return 1;

  std::string name = std::filesystem::path(options.config).filename().string();
  pipeline::CompileOutput compiled = pipeline::compileConfig(*loaded.config, text, name);
  if (!compiled.ok()) {
    err << spirv::formatDiagnostics(compiled.diagnostics);
    err << options.config << ": error: shader specialization failed (a compiler bug: please "
        << "report it with this JCF)\n";
    return 1;
  }
  std::vector<std::uint8_t> bytes = bundle::writeBundle(compiled.bundle);
  std::string error;
  if (!writeAtomically(options.output, bytes, error)) {
    err << "jcfc: " << error << "\n";
    return 1;
  }
  const bundle::Bundle& b = compiled.bundle;
  out << options.config << " -> " << options.output << " (" << bytes.size()
      << " bytes): " << b.passes.size() << " passes, " << b.programs.size() << " programs, "
      << b.targets.size() << " targets\n";
  for (const auto& pass : b.passes) out << "  pass " << pass.name << ": " << pass.program << "\n";
  for (const auto& program : compiled.programs)
    for (const auto& alias : program.aliases)
      out << "  identical variants: " << alias << " is stored as " << program.name << "\n";
  for (const auto& skipped : compiled.plan.skipped) out << "  skipped: " << skipped << "\n";
  return 0;
}

}  // namespace jcf::cli

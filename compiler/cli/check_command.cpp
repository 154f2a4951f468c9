#include "cli/check_command.h"

#include <istream>
#include <ostream>

#include "jcf/diagnostics_json.h"
#include "jcf/json_document.h"
#include "jcf/summary.h"
#include "jcf/validate.h"

namespace jcf::cli {
namespace {

constexpr const char* kStandardInput = "<stdin>";

// FILE, or standard input for "-" (bounded as a file is: kMaxDocumentBytes).
LoadResult load(const std::string& file, std::istream& in) {
  if (file != "-") return loadConfigFile(file);
  std::string text(kMaxDocumentBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxDocumentBytes) {
    LoadResult result;
    result.diagnostics.add({Severity::Error,
                            kStandardInput,
                            {1, 1},
                            "",
                            "more than " + std::to_string(kMaxDocumentBytes) + " bytes",
                            "a JCF is a few kilobytes; give the file itself"});
    return result;
  }
  return loadConfigText(text, kStandardInput);
}

}  // namespace

int runCheck(const CheckOptions& options, std::istream& in, std::ostream& out, std::ostream& err) {
  bool allValid = true;
  nlohmann::ordered_json report{{"files", nlohmann::ordered_json::array()}};
  for (const auto& file : options.files) {
    LoadResult result = load(file, in);
    const std::string name = file == "-" ? kStandardInput : file;
    const Diagnostics& diags = result.diagnostics;
    bool valid = result.config.has_value() &&
                 !(options.warningsAsErrors && diags.count(Severity::Warning) > 0);
    allValid = allValid && valid;
    if (options.json) {
      nlohmann::ordered_json entry{
          {"file", name}, {"valid", valid}, {"diagnostics", toJson(diags)}};
      if (options.summary && result.config) entry["model"] = toJson(*result.config);
      report["files"].push_back(entry);
      continue;
    }
    // Diagnostics on stderr, as every command writes them; the verdict is the output.
    err << formatText(diags);
    int errors = diags.count(Severity::Error), warnings = diags.count(Severity::Warning);
    out << name << ": " << (valid ? "valid" : "invalid") << " (" << errors
        << (errors == 1 ? " error, " : " errors, ") << warnings
        << (warnings == 1 ? " warning)" : " warnings)") << "\n";
    if (options.summary && result.config) out << summarize(*result.config);
  }
  if (options.json)
    out << report.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  return allValid ? 0 : 1;
}

}  // namespace jcf::cli

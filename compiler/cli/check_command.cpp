#include "cli/check_command.h"

#include <ostream>

#include "jcf/diagnostics_json.h"
#include "jcf/summary.h"
#include "jcf/validate.h"

namespace jcf::cli {

int runCheck(const CheckOptions& options, std::ostream& out) {
  bool allValid = true;
  nlohmann::ordered_json report{{"files", nlohmann::ordered_json::array()}};
  for (const auto& file : options.files) {
    LoadResult result = loadConfigFile(file);
    const Diagnostics& diags = result.diagnostics;
    bool valid = result.config.has_value() &&
                 !(options.warningsAsErrors && diags.count(Severity::Warning) > 0);
    allValid = allValid && valid;
    if (options.json) {
      nlohmann::ordered_json entry{
          {"file", file}, {"valid", valid}, {"diagnostics", toJson(diags)}};
      if (options.summary && result.config) entry["model"] = toJson(*result.config);
      report["files"].push_back(entry);
      continue;
    }
    out << formatText(diags);
    int errors = diags.count(Severity::Error), warnings = diags.count(Severity::Warning);
    out << file << ": " << (valid ? "valid" : "invalid") << " (" << errors
        << (errors == 1 ? " error, " : " errors, ") << warnings
        << (warnings == 1 ? " warning)" : " warnings)") << "\n";
    if (options.summary && result.config) out << summarize(*result.config);
  }
  if (options.json)
    out << report.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  return allValid ? 0 : 1;
}

}  // namespace jcf::cli

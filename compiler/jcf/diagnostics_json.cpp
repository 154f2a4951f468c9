#include "jcf/diagnostics_json.h"

namespace jcf {

nlohmann::ordered_json toJson(const Diagnostic& d) {
  return {{"severity", d.severity == Severity::Error ? "error" : "warning"},
          {"file", d.file},
          {"line", d.position.line},
          {"column", d.position.column},
          {"pointer", d.pointer},
          {"message", d.message},
          {"fix", d.fix}};
}

nlohmann::ordered_json toJson(const Diagnostics& ds) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& d : ds.items()) out.push_back(toJson(d));
  return out;
}

}  // namespace jcf

// libFuzzer target over the whole JCF front end: JSON with positions, validation, and every
// rendering of the result. Besides "no crash, no hang, no sanitizer report" it checks the
// invariants a user relies on.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "jcf/diagnostics_json.h"
#include "jcf/summary.h"
#include "jcf/validate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  jcf::LoadResult r = jcf::loadConfigText(text, "fuzz.json");
  int lines = 1;
  for (char c : text) lines += c == '\n';
  for (const auto& d : r.diagnostics.items()) {
    // Every diagnostic points inside the file and says something.
    if (d.position.line < 1 || d.position.line > lines || d.position.column < 1) __builtin_trap();
    if (d.message.empty()) __builtin_trap();
  }
  // A config is returned exactly when there are no errors.
  if (r.config.has_value() == r.diagnostics.hasErrors()) __builtin_trap();
  std::string out = jcf::formatText(r.diagnostics);
  out += jcf::toJson(r.diagnostics).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (r.config) {
    out += jcf::summarize(*r.config);
    out += jcf::toJson(*r.config).dump();
    if (r.config->mapping.objects.empty()) __builtin_trap();  // nothing to draw is an error
  }
  return out.empty() && !r.config && r.diagnostics.items().empty() ? 1 : 0;
}

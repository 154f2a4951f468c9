#pragma once
// Machine-readable diagnostics (`jcfc check --json`), documented in docs/jcf.md.

#include <nlohmann/json.hpp>

#include "jcf/diagnostic.h"

namespace jcf {

nlohmann::ordered_json toJson(const Diagnostic& d);
nlohmann::ordered_json toJson(const Diagnostics& ds);

}  // namespace jcf

#pragma once
// Human-readable and JSON renderings of a validated Config (what `jcfc check --summary` prints).

#include <nlohmann/json.hpp>
#include <string>

#include "jcf/model.h"

namespace jcf {

// Every field with its default filled in, in a fixed key order (deterministic output).
nlohmann::ordered_json toJson(const Config& config);
std::string summarize(const Config& config);

}  // namespace jcf

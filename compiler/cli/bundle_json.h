#pragma once
// The documented JSON view of a bundle (`jcfc inspect --json`, docs/bundle.md).

#include <nlohmann/json.hpp>

#include "jcf/bundle/bundle.h"

namespace jcf::cli {

nlohmann::ordered_json toJson(const bundle::Bundle& bundle);

}  // namespace jcf::cli

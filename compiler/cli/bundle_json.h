#pragma once
// The documented JSON view of a bundle (`jcfc inspect --json`, docs/bundle.md): every field
// under its field-list name (jcf/bundle/fields.h), in file order, plus names resolved from the
// index fields for readability.

#include <nlohmann/json.hpp>

#include "jcf/bundle/bundle.h"

namespace jcf::cli {

// Enums as their lower-case spelling (the number for a value outside the enum), byte arrays as
// lower-case hex, floats as numbers. Index fields get a sibling "...Name" (e.g. "program": 2,
// "programName": "atom.school") when the index is in range; kNoIndex stays a number.
// Strings may hold any bytes: dump with error_handler_t::replace.
nlohmann::ordered_json toJson(const bundle::Bundle& bundle);

}  // namespace jcf::cli

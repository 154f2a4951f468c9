#pragma once
// JCF changes that lower the cost of an over-budget program or frame.

#include <functional>
#include <string>
#include <vector>

#include "jcf/model.h"

namespace jcf::report {

struct Candidate {
  std::string description;  // e.g. "\"ssao\" samples 32 -> 16"
  std::string pointer;      // JSON pointer of the key to change
  Config changed;           // the config with the change applied
};

// A scope that matches no shader definition: only the lights' knobs.
inline constexpr const char* kLightsOnly = "\x01lights";

// Changes that touch shader definition `shaderName` ("" = every knob of the config), plus the
// lights' shadows (they cost every surface program).
std::vector<Candidate> candidateFixes(const Config& config, const std::string& shaderName);

}  // namespace jcf::report

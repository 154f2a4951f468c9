#pragma once
// Greedy shrinking of a failing JCF to a smallest one that still fails: drop lights, post
// effects, mapped objects and shader definitions, remove optional keys (back to defaults),
// replace numbers by simpler ones (0, 1, rounded). A candidate is kept only when it is still
// valid JCF and the predicate says it still fails; shrinking stops when no single step does.

#include <functional>
#include <nlohmann/json.hpp>

namespace jcf::property {

using StillFails = std::function<bool(const nlohmann::json&)>;

struct ShrinkResult {
  nlohmann::json config;   // the smallest failing config found
  int steps = 0;           // candidates accepted
  int evaluations = 0;     // times the predicate ran
  bool exhausted = false;  // stopped at maxEvaluations rather than at a fixed point
};

// `failing` must fail; `stillFails` runs only on candidates that loadConfigText accepts.
ShrinkResult shrinkJcf(const nlohmann::json& failing, const StillFails& stillFails,
                       int maxEvaluations = 500);

// True when loadConfigText accepts the config's text (warnings allowed).
bool isValidJcf(const nlohmann::json& config);

}  // namespace jcf::property

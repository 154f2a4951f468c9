#pragma once
// Runs the property (property_check.h) over consecutive seeds and tallies the outcome; the
// first failure of each kind is shrunk (shrink.h). Shared by the gtest and the soak command.

#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "property_check.h"

namespace jcf::property {

struct RunTally;

struct RunOptions {
  std::uint64_t firstSeed = 1;  // config i is generateJcf(firstSeed + i)
  int count = 100;
  int maxShrunk = 4;               // failure kinds shrunk at most (shrinking costs many checks)
  int maxShrinkEvaluations = 300;  // checks one shrink may run
  CheckOptions check;
  std::function<void(const RunTally&)> afterEachConfig;  // progress reports; may be empty
};

struct Failure {
  std::uint64_t seed = 0;
  Stage stage = Stage::Passed;
  std::string message;
  nlohmann::json config;
  // Only for the first failure of its kind: the shrunk config, else null.
  nlohmann::json shrunk;
  int shrinkSteps = 0, shrinkEvaluations = 0;
  bool shrinkExhausted = false;  // stopped at maxShrinkEvaluations: smaller, maybe not minimal
};

struct RunTally {
  int tried = 0, passed = 0;
  std::map<std::string, int> failuresByStage;  // stageName -> count
  std::vector<Failure> failures;               // in seed order
  double checkSeconds = 0;                     // the property over all configs, shrinking excluded
  double shrinkSeconds = 0;                    // shrinking the first failures
  std::string compilerVersion;
  int failed() const { return tried - passed; }
};

// Failures are of one kind when they fail at the same stage with the same message once the
// generated definition names, the scene object names and all numbers are blanked out.
std::string failureKind(Stage stage, const std::string& message);

// Needs a current GLES 3.0 context.
RunTally runProperty(const RunOptions& options);

// The tally as the soak command writes it (bench/results/property_soak.json).
nlohmann::json tallyJson(const RunTally& tally, const RunOptions& options);

// The report of one failure: seed, stage, message, and the shrunk config when there is one.
std::string describeFailure(const Failure& failure);

}  // namespace jcf::property

#include "property_run.h"

#include <chrono>
#include <regex>
#include <set>

#include "jcf_generator.h"
#include "property_scene.h"
#include "shrink.h"

namespace jcf::property {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string failureKind(Stage stage, const std::string& message) {
  // Definition names are the generator's "<kind>_<n>" and the scene objects "atom" and
  // "connector": blanking them (and all numbers) leaves the names that tell bugs apart, such
  // as the sampler a pass binds ("uShadowMap0" and "uAo" are different planner bugs).
  static const std::regex definition(R"(\b(basic|toon|ssaoPost|dofPost)_[0-9]+\b)");
  static const std::regex object(R"('(atom|connector)\b)");
  static const std::regex digits(R"([0-9]+)");
  std::string shape = std::regex_replace(message, definition, "<shader>");
  shape = std::regex_replace(shape, object, "'<object>");
  shape = std::regex_replace(shape, digits, "N");
  return std::string(stageName(stage)) + ": " + shape;
}

RunTally runProperty(const RunOptions& options) {
  RunTally tally;
  const render::Scene scene = ethanolScene();
  std::set<std::string> shrunkKinds;
  for (int i = 0; i < options.count; ++i) {
    const std::uint64_t seed = options.firstSeed + static_cast<std::uint64_t>(i);
    const nlohmann::json config = generateJcf(seed);
    auto start = std::chrono::steady_clock::now();
    CheckOutcome outcome = checkJcf(config, scene, options.check);
    tally.checkSeconds += secondsSince(start);
    ++tally.tried;
    if (tally.compilerVersion.empty()) tally.compilerVersion = outcome.compilerVersion;
    if (outcome.passed()) {
      ++tally.passed;
      if (options.afterEachConfig) options.afterEachConfig(tally);
      continue;
    }
    ++tally.failuresByStage[std::string(stageName(outcome.stage))];
    Failure failure{seed, outcome.stage, outcome.message, config, nullptr, 0, 0, false};
    std::string kind = failureKind(outcome.stage, outcome.message);
    // A generator bug is reported as generated: shrinking it would only hide which seed it was.
    if (outcome.stage != Stage::Validate && !shrunkKinds.count(kind) &&
        static_cast<int>(shrunkKinds.size()) < options.maxShrunk) {
      shrunkKinds.insert(kind);
      CheckOptions upToFailure = options.check;
      upToFailure.lastStage = outcome.stage;
      auto shrinkStart = std::chrono::steady_clock::now();
      ShrinkResult shrunk = shrinkJcf(
          config,
          [&](const nlohmann::json& candidate) {
            CheckOutcome o = checkJcf(candidate, scene, upToFailure);
            return !o.passed() && failureKind(o.stage, o.message) == kind;
          },
          options.maxShrinkEvaluations);
      tally.shrinkSeconds += secondsSince(shrinkStart);
      failure.shrunk = std::move(shrunk.config);
      failure.shrinkSteps = shrunk.steps;
      failure.shrinkEvaluations = shrunk.evaluations;
      failure.shrinkExhausted = shrunk.exhausted;
    }
    tally.failures.push_back(std::move(failure));
    if (options.afterEachConfig) options.afterEachConfig(tally);
  }
  return tally;
}

nlohmann::json tallyJson(const RunTally& tally, const RunOptions& options) {
  nlohmann::json byStage = nlohmann::json::object();
  for (const auto& [stage, count] : tally.failuresByStage) byStage[stage] = count;
  nlohmann::json shrunk = nlohmann::json::array();
  nlohmann::json failedSeeds = nlohmann::json::array();
  for (const auto& f : tally.failures) {
    failedSeeds.push_back(f.seed);
    if (f.shrunk.is_null()) continue;
    shrunk.push_back({{"seed", f.seed},
                      {"stage", stageName(f.stage)},
                      {"message", f.message},
                      {"kind", failureKind(f.stage, f.message)},
                      {"shrink_steps", f.shrinkSteps},
                      {"shrink_evaluations", f.shrinkEvaluations},
                      {"shrink_exhausted", f.shrinkExhausted},
                      {"shrunk_config", f.shrunk}});
  }
  return {{"jcfc_version", tally.compilerVersion},
          {"first_seed", options.firstSeed},
          {"configs_tried", tally.tried},
          {"passed", tally.passed},
          {"failed", tally.failed()},
          {"failures_by_stage", byStage},
          {"failed_seeds", failedSeeds},
          {"shrunk_first_failures", shrunk},
          {"check_seconds", tally.checkSeconds},
          {"shrink_seconds", tally.shrinkSeconds},
          {"wall_seconds", tally.checkSeconds + tally.shrinkSeconds},
          {"seconds_per_config", tally.tried ? tally.checkSeconds / tally.tried : 0.0},
          {"image_size", {options.check.width, options.check.height}}};
}

std::string describeFailure(const Failure& f) {
  std::string s = "seed " + std::to_string(f.seed) + " fails at " +
                  std::string(stageName(f.stage)) + ": " + f.message;
  if (!f.shrunk.is_null())
    s += "\nshrunk in " + std::to_string(f.shrinkSteps) + " steps (" +
         std::to_string(f.shrinkEvaluations) + " checks" +
         (f.shrinkExhausted ? ", stopped at the limit before a fixed point" : "") + ") to:\n" +
         f.shrunk.dump(2);
  return s;
}

}  // namespace jcf::property

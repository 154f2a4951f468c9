#include "report/msaa_choice.h"

#include "jcf/budget/verdict.h"

namespace jcf::report {
namespace {

bool frameFits(const pipeline::CompileOutput& compiled, const budget::Profile& profile,
               CostMemo& costs) {
  const budget::FrameCost frame =
      budget::frameCost(compiled.bundle, costsOf(compiled, costs), profile);
  return budget::checkFrame("", frame, profile).pass();
}

}  // namespace

MsaaChoice compileWithDefaultMsaa(Config config, std::string_view sourceText,
                                  const std::string& sourceName, const budget::Profile& profile,
                                  variants::ProgramBuilder& builder, CostMemo& costs, int jobs) {
  MsaaChoice choice;
  if (config.camera.msaa > 0) {
    choice.samples = config.camera.msaa;
    choice.compiled = pipeline::compileConfig(config, sourceText, sourceName, builder, jobs);
    return choice;
  }
  const int preferred = static_cast<int>(profile.frame.msaa);
  for (int samples = preferred;; samples /= 2) {
    config.camera.msaa = samples;
    choice.samples = samples;
    choice.compiled = pipeline::compileConfig(config, sourceText, sourceName, builder, jobs);
    if (!choice.compiled.ok() || samples <= 1 || frameFits(choice.compiled, profile, costs)) break;
  }
  if (choice.samples < preferred)
    choice.note = "camera msaa " + std::to_string(choice.samples) + ": more samples (profile " +
                  profile.name + " prefers " + std::to_string(preferred) +
                  ") would put the frame over budget with their resolve; set \"msaa\" in the "
                  "camera to choose";
  return choice;
}

}  // namespace jcf::report

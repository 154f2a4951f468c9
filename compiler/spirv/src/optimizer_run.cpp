#include "optimizer_run.hpp"

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>
#include <string>

#include "spirv_header.hpp"

namespace jcf::spirv::detail {
namespace {

constexpr spv_target_env kTargetEnv = SPV_ENV_OPENGL_4_5;

spvtools::MessageConsumer collector(std::string_view what, std::vector<Diagnostic>& out) {
  return [what = std::string(what), &out](spv_message_level_t level, const char* /*source*/,
                                          const spv_position_t& position, const char* message) {
    Diagnostic d = spirvError(what + ": " + (message != nullptr ? message : ""));
    d.severity = level <= SPV_MSG_ERROR ? Severity::Error : Severity::Warning;
    if (level > SPV_MSG_WARNING) return;  // drop info/debug chatter
    if (position.index > 0) d.message += " (word " + std::to_string(position.index) + ")";
    out.push_back(std::move(d));
  };
}

}  // namespace

bool runPasses(Words& words, const std::function<void(spvtools::Optimizer&)>& registerPasses,
               std::string_view what, std::vector<Diagnostic>& out) {
  if (!checkModuleHeader(words, what, out)) return false;
  spvtools::Optimizer optimizer(kTargetEnv);
  const size_t before = out.size();
  optimizer.SetMessageConsumer(collector(what, out));
  registerPasses(optimizer);
  spvtools::OptimizerOptions options;
  options.set_run_validator(true);
  Words result;
  const bool ok = optimizer.Run(words.data(), words.size(), &result, options);
  bool newErrors = false;
  for (size_t i = before; i < out.size(); ++i) newErrors |= out[i].severity == Severity::Error;
  if (!ok || newErrors || result.empty()) {
    if (!newErrors) out.push_back(spirvError(std::string(what) + ": optimizer failed"));
    return false;
  }
  words = std::move(result);
  return true;
}

bool validateModule(const Words& words, std::string_view what, std::vector<Diagnostic>& out) {
  if (!checkModuleHeader(words, what, out)) return false;
  spvtools::SpirvTools tools(kTargetEnv);
  const size_t before = out.size();
  tools.SetMessageConsumer(collector(what, out));
  const bool ok = tools.Validate(words);
  if (!ok && out.size() == before) {
    out.push_back(spirvError(std::string(what) + ": SPIR-V validation failed"));
  }
  return ok;
}

}  // namespace jcf::spirv::detail

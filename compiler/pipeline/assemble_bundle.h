#pragma once
// Assembling the bundle from the reconciled plan and the built programs: names become the
// bundle's indices, each uniform gets the meaning the planner declared for it, identical
// variants are stored once, and only the lights the runtime must know about are written.

#include <map>
#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"
#include "jcf/spirv/types.hpp"
#include "plan/frame_plan.h"
#include "variants/program_builder.h"

namespace jcf::pipeline {

struct CompiledProgram {
  std::string name;
  spirv::Words vertexSpirv, fragmentSpirv;  // final specialized SPIR-V (for the budget)
  std::vector<std::string> aliases;         // identical variants stored once under `name`
};

struct AssembledBundle {
  bundle::Bundle bundle;
  std::vector<CompiledProgram> programs;  // in bundle order
  std::vector<spirv::Diagnostic> diagnostics;
};

// `built` holds a program for every request of `plan` (by request name).
AssembledBundle assembleBundle(const Config& config, const plan::FramePlan& plan,
                               std::map<std::string, variants::BuiltProgram> built);

}  // namespace jcf::pipeline

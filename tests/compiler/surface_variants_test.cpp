#include <gtest/gtest.h>

#include <iostream>

#include "jcf/validate.h"
#include "plan/frame_plan.h"
#include "variants/program_builder.h"

namespace jcf {
namespace {

const std::string kConfigs = std::string(JCF_SOURCE_DIR) + "/configs/";

TEST(SurfaceVariants, DumpEducation) {
  LoadResult r = loadConfigFile(kConfigs + "education.json");
  ASSERT_TRUE(r.config);
  plan::FramePlan plan = plan::planFrame(*r.config);
  variants::ProgramBuilder builder;
  for (const auto& request : plan.programs) {
    auto built = builder.build(request);
    EXPECT_TRUE(built.ok()) << request.name << "\n" << spirv::formatDiagnostics(built.diagnostics);
    std::cout << "==== " << request.name << "\n"
              << built.value.program.vertexSource << "\n----\n"
              << built.value.program.fragmentSource << "\n";
  }
}

}  // namespace
}  // namespace jcf

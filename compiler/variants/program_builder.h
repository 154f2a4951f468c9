#pragma once
// Builds one specialized program: both stages compiled and specialized (each memoized by its
// inputs, and whole programs also kept in the disk cache when there is one), specialized with
// the JCF's constants, the vertex stage pruned to what the fragment stage
// still reads, the interfaces checked against each other, then emitted as GLSL ES 3.00,
// re-checked by glslang as ESSL 300, and reflected for the bundle.

#include <functional>
#include <map>
#include <string>
#include <tuple>

#include "cache/variant_cache.h"
#include "jcf/bundle/bundle.h"
#include "jcf/spirv/types.hpp"
#include "variants/memo.h"
#include "variants/program_request.h"

namespace jcf::variants {

struct BuiltProgram {
  bundle::Program program;
  spirv::Words vertexSpirv;  // final, specialized
  spirv::Words fragmentSpirv;
  bool fromCache = false;  // read from the disk cache rather than compiled in this process
};

struct StagePair {
  spirv::Words vertex, fragment;
};

class ProgramBuilder {
 public:
  // With a disk cache, programs, specialized stages and unspecialized stages are read from it
  // when present and stored in it once built (only results without any diagnostic). `disk`
  // outlives the builder.
  explicit ProgramBuilder(cache::VariantCache* disk = nullptr) : disk_(disk) {}

  spirv::Result<BuiltProgram> build(const ProgramRequest& request);
  // The same program without specialization: every spec constant of the uber-shaders becomes
  // a uniform (so its branches stay dynamic), then the same optimizer runs. Generated tables
  // (SSAO kernel, Gaussian taps) stay as they are. The budget report's baseline.
  spirv::Result<StagePair> buildUnspecialized(const ProgramRequest& request);

 private:
  using StageKey = std::tuple<int, std::string, spirv::Defines>;
  using SpecializedKey =
      std::tuple<int, std::string, spirv::Defines, std::map<std::uint32_t, spirv::SpecValue>>;
  using ProgramKey = std::tuple<std::string, std::string, spirv::Defines, Constants>;
  spirv::Result<BuiltProgram> buildOnce(const ProgramRequest& request);
  spirv::Result<BuiltProgram> buildThroughDisk(const ProgramRequest& request);
  spirv::SpirvResult compiled(spirv::Stage stage, const std::string& path,
                              const spirv::Defines& defines);
  spirv::SpirvResult specialized(spirv::Stage stage, const std::string& path,
                                 const spirv::Defines& defines, const spirv::Words& words,
                                 const Constants& constants);
  spirv::SpirvResult unspecialized(spirv::Stage stage, const std::string& path,
                                   const spirv::Defines& defines);
  // `compute`'s result, read from the disk cache under `key` when there, stored when not.
  spirv::SpirvResult wordsThroughDisk(const std::string& key,
                                      const std::function<spirv::SpirvResult()>& compute);
  // Every stage result is memoized by its inputs (thread-safe: one builder serves every thread
  // of a parallel compile), so programs that differ only in their names
  // (a repeated post effect, a fix trial's unchanged programs) are specialized once per builder.
  Memo<StageKey, spirv::SpirvResult> compiled_;
  Memo<SpecializedKey, spirv::SpirvResult> specialized_;
  Memo<StageKey, spirv::SpirvResult> unspecialized_;
  // Whole programs by what their code depends on (not the name, variant key or uniform values).
  Memo<ProgramKey, spirv::Result<BuiltProgram>> built_;
  cache::VariantCache* disk_;
};

}  // namespace jcf::variants

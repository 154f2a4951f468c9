#pragma once
// Static cost of one shader stage, computed from its final (specialized, optimized) SPIR-V
// words. The SPIR-V is parsed here, no SPIRV-Tools types appear in this header. Every
// counting rule is documented in docs/budget.md.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "jcf/spirv/types.hpp"

namespace jcf::budget {

using spirv::Stage;

// Operation counts per pipe, per scalar component (a vec3 add counts 3 fma).
struct PipeCounts {
  double fma = 0;        // arithmetic: add, mul, fma, compare, select, min/max, ...
  double cvt = 0;        // conversions and bitcasts
  double sfu = 0;        // special functions: exp2, log2, rsq, sqrt, sin, cos, rcp
  double texture = 0;    // OpImageSample*, OpImageFetch, OpImageGather
  double loadStore = 0;  // memory loads and stores the hardware cannot preload
  double varying = 0;    // interpolated varying channels, 16-bit units (fp32 counts 2)

  PipeCounts& operator+=(const PipeCounts& o);
  PipeCounts operator*(double f) const;
  double arithmetic() const { return fma + cvt + sfu; }
};

// Per-pipe throughput (operations per cycle); from a Profile.
struct Throughput {
  double fma = 64, cvt = 64, sfu = 16, texture = 4, loadStore = 1, varying = 16;
  // Bifrost issues FMA, CVT and SFU work into one arithmetic pipe (tuples): their cycles add
  // up, and the sum is reported as the "fma" (arithmetic) pipe.
  bool sharedArithmetic = false;
};

// max over pipes of count / throughput; `boundPipe` names the maximum.
double cycles(const PipeCounts& c, const Throughput& t);
std::string boundPipe(const PipeCounts& c, const Throughput& t);

struct Resources {
  std::uint32_t uniformVectors = 0;       // default-block uniforms, ES vector rules
  std::uint32_t uniformBlocks = 0;        // Block-decorated Uniform variables
  std::uint32_t maxUniformBlockSize = 0;  // bytes, std140 offsets + member sizes
  std::uint32_t varyingVectors = 0;       // vertex: user outputs; fragment: user inputs
  std::uint32_t samplers = 0;             // sampler variables (arrays count their length)
  std::uint32_t drawBuffers = 0;          // fragment: user outputs (locations)
};

struct StageCost {
  Stage stage = Stage::Fragment;
  PipeCounts total;                       // every instruction once (Mali's "total")
  PipeCounts shortestPath;                // per pipe minimum over CFG paths
  std::optional<PipeCounts> longestPath;  // nullopt: a loop with non-constant trip count
  std::uint32_t branches = 0;             // OpBranchConditional + OpSwitch
  std::uint32_t loops = 0;                // OpLoopMerge
  std::uint32_t unboundedLoops = 0;       // loops whose trip count is not a constant
  std::uint32_t functionCalls = 0;        // OpFunctionCall (callee cost added at the call)
  std::uint32_t textureSamples = 0;       // static count (same as total.texture)
  std::uint32_t varyingLoads = 0;         // vector loads from Input (fragment: varyings)
  std::uint32_t varyingComponents = 0;
  std::uint32_t uniformLoads = 0;  // vector loads from Uniform / UniformConstant data
  double arithmeticOps = 0;        // total fma + cvt + sfu
  double mediumpOps = 0;           // of those, results decorated RelaxedPrecision
  double mediumpShare() const { return arithmeticOps > 0 ? mediumpOps / arithmeticOps : 0.0; }
  Resources resources;
  std::vector<std::string> precisionWarnings;  // mediump on depth / position data
  std::size_t spirvBytes = 0;
  std::size_t esslBytes = 0;
  std::string error;  // non-empty when the words could not be parsed
};

// Analyzes the entry point of |words| (one stage). |essl| is the emitted text (size only).
StageCost analyzeStage(const std::vector<std::uint32_t>& words, Stage stage,
                       std::string_view essl = {});

struct ProgramCost {
  std::string name;
  StageCost vertex, fragment;
};

ProgramCost analyzeProgram(std::string name, const std::vector<std::uint32_t>& vertexWords,
                           const std::vector<std::uint32_t>& fragmentWords,
                           std::string_view vertexEssl = {}, std::string_view fragmentEssl = {});

}  // namespace jcf::budget

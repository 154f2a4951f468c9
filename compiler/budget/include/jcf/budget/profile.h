#pragma once
// A GPU-class budget profile (configs/budgets/*.json). Format and the rationale of each
// number: docs/budget.md.

#include <cstdint>
#include <string>
#include <variant>

#include "jcf/budget/cost.h"

namespace jcf::budget {

struct StageLimits {
  double fragmentCycles = 0;  // one program, longest path, per pixel
  double vertexCycles = 0;    // one program, longest path, per vertex
  std::uint32_t vertexUniformVectors = 256;
  std::uint32_t fragmentUniformVectors = 224;
  std::uint32_t varyingVectors = 15;
  std::uint32_t samplers = 16;
  std::uint32_t drawBuffers = 4;
  std::uint32_t uniformBlockSize = 16384;
};

struct FrameLimits {
  double fragmentCyclesPerPixel = 0;                            // summed over all passes of a plan
  double textureSamplesPerPixel = 0;                            // summed over all passes of a plan
  std::uint32_t referenceWidth = 1920, referenceHeight = 1080;  // output resolution
  double surfaceOverdraw = 1.5;  // fragments per output pixel of one surface / hull draw
  // Multisample anti-aliasing for a JCF whose camera sets no "msaa": samples per pixel.
  std::uint32_t msaa = 1;
  // The frame rate the cycle budgets are derived for, and the bandwidth verdict's floor.
  double minimumFps = 15;
};

// The GPU's clock and the system's DRAM bandwidth: what turns cycles and bytes per frame into
// frame rates (docs/budget.md "Memory traffic").
struct DeviceFigures {
  double cores = 1;
  double clockMHz = 0;
  double bandwidthGBps = 0;     // 1e9 bytes per second, the whole system's
  std::string bandwidthSource;  // where the figure comes from
  double cycleRate() const { return cores * clockMHz * 1e6; }
  double bandwidth() const { return bandwidthGBps * 1e9; }
};

struct Profile {
  std::string name;
  std::string gpuClass;
  // The GPU the profile stands for, as Mesa's bifrost_compiler --gpu names it ("Mali-G57");
  // empty for a profile that stands for no one GPU. --backend mesa-valhall compiles for it.
  std::string gpu;
  Throughput throughput;
  StageLimits stage;
  FrameLimits frame;
  DeviceFigures device;
  bool precisionWarningsAreErrors = false;
};

struct ProfileResult {
  std::variant<Profile, std::string> value;  // the profile or an error message
  bool ok() const { return value.index() == 0; }
  const Profile& profile() const { return std::get<0>(value); }
  const std::string& error() const { return std::get<1>(value); }
};

// Parses profile JSON text; |name| only appears in error messages.
ProfileResult parseProfile(std::string_view text, const std::string& name = "<profile>");
ProfileResult loadProfile(const std::string& path);

}  // namespace jcf::budget

#pragma once
// The model's figures held against a real backend compiler's (Mesa's bifrost_compiler): per
// pipe cycles of one stage, and how well a set of programs agree (docs/budget.md, "Held
// against Mesa's Mali compiler"). Shared by the cross-check bench and the calibration test.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "jcf/budget/cost.h"

namespace jcf::budget {

// Cycles per pipe of one stage (a static count: every instruction once).
struct StageCycles {
  double fma = 0, cvt = 0, sfu = 0, varying = 0, texture = 0, loadStore = 0;

  double bound() const;           // the largest pipe
  std::string boundPipe() const;  // its name ("fma", ...); "none" when every pipe is 0
  // Names of every pipe within |tolerance| cycles of the largest (a backend's ties).
  std::vector<std::string> boundPipes(double tolerance = 1e-6) const;
  double pipe(std::size_t i) const;
};

inline constexpr std::array<const char*, 6> kPipeNames{"fma",     "cvt",     "sfu",
                                                       "varying", "texture", "load/store"};

// The model's per-pipe cycles of |counts| at |throughput|.
StageCycles modelCycles(const PipeCounts& counts, const Throughput& throughput);

struct ProgramPair {
  std::string name;  // config and program, for the worst-case listing
  StageCycles model, backend;
};

struct PipeError {
  double meanAbsolutePercent = 0;  // over programs where the backend's pipe is >= minCycles
  double meanAbsoluteCycles = 0;   // over every program
  std::size_t counted = 0;         // programs in the percentage
};

struct Agreement {
  std::size_t programs = 0;
  double spearman = 0;                  // rank correlation of the bound cycles
  double boundMeanAbsolutePercent = 0;  // |model - backend| / backend of the bound cycles
  double boundPipeAgreement = 0;        // share whose model bound is a backend bound pipe
  double meanRatio = 0;                 // mean of model / backend bound cycles
  std::array<PipeError, 6> pipes{};     // in kPipeNames order
};

// |minCycles|: a pipe under this many backend cycles is left out of its percentage (a ratio of
// two near-zero figures says nothing).
Agreement compare(const std::vector<ProgramPair>& pairs, double minCycles = 1.0 / 16);

// Spearman's rank correlation (average ranks for ties); 0 for fewer than 2 values.
double spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace jcf::budget

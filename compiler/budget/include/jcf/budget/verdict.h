#pragma once
// Budget verdicts: one program against a profile's per-stage limits, and a frame plan (all
// passes of a bundle) against its per-frame limits.

#include <map>
#include <string>
#include <vector>

#include "jcf/budget/cost.h"
#include "jcf/budget/profile.h"
#include "jcf/budget/traffic.h"
#include "jcf/bundle/bundle.h"

namespace jcf::budget {

struct VerdictLine {
  std::string limit;   // e.g. "fragment cycles"
  double value = 0;    // measured (infinity when unbounded)
  double maximum = 0;  // the profile's limit
  bool pass() const { return value <= maximum; }
  double over() const { return pass() ? 0.0 : value - maximum; }
  std::string text() const;  // "PASS fragment cycles 3.2 <= 12" / "OVER ... (+4.1)"
};

struct Verdict {
  std::string subject;  // program or plan name
  std::vector<VerdictLine> lines;
  std::vector<std::string> warnings;
  bool pass() const;
  std::vector<std::string> exceeded() const;  // limit names of OVER lines
  std::string text() const;                   // one line per limit
};

Verdict checkProgram(const ProgramCost& cost, const Profile& profile);

struct FramePassRow {
  std::string pass, program;
  bundle::PassKind kind = bundle::PassKind::Surface;
  double scale = 0;            // fragments per output pixel
  double programCycles = 0;    // fragment longest path (infinity when unbounded)
  double cyclesPerPixel = 0;   // programCycles * scale
  double samplesPerPixel = 0;  // longest-path texture samples * scale
  Bytes bytes;                 // DRAM traffic at the reference resolution (traffic.h)
};

// Frames per second the profile's GPU could reach: by its cycles, by its DRAM bandwidth, and
// the lower of the two (the estimate). Infinity where a figure is zero (nothing to do).
struct FrameRate {
  double alu = 0, bandwidth = 0;
  double estimate() const { return alu < bandwidth ? alu : bandwidth; }
};

struct FrameCost {
  std::vector<FramePassRow> rows;
  double cyclesPerPixel = 0;
  double samplesPerPixel = 0;
  std::vector<std::string> missingPrograms;  // passes whose program had no cost
  FrameTraffic traffic;
  FrameRate fps;
};

// |costs| is keyed by program name (aliases included by the caller, or see costsByName).
FrameCost frameCost(const bundle::Bundle& bundle, const std::map<std::string, ProgramCost>& costs,
                    const Profile& profile);

FrameRate frameRate(const FrameCost& frame, const Profile& profile);

Verdict checkFrame(const std::string& subject, const FrameCost& frame, const Profile& profile);

}  // namespace jcf::budget

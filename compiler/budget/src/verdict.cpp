#include "jcf/budget/verdict.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace jcf::budget {

namespace {

std::string num(double v) {
  if (std::isinf(v)) return "unbounded";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

double longestCycles(const StageCost& s, const Throughput& t) {
  return s.longestPath ? cycles(*s.longestPath, t) : std::numeric_limits<double>::infinity();
}

}  // namespace

std::string VerdictLine::text() const {
  if (pass()) return "PASS " + limit + " " + num(value) + " <= " + num(maximum);
  return "OVER " + limit + " " + num(value) + " > " + num(maximum) + " (over by " + num(over()) +
         ")";
}

bool Verdict::pass() const {
  for (const auto& l : lines)
    if (!l.pass()) return false;
  return true;
}

std::vector<std::string> Verdict::exceeded() const {
  std::vector<std::string> out;
  for (const auto& l : lines)
    if (!l.pass()) out.push_back(l.limit);
  return out;
}

std::string Verdict::text() const {
  std::string s = subject + ": " + (pass() ? "PASS" : "OVER") + "\n";
  for (const auto& l : lines) s += "  " + l.text() + "\n";
  for (const auto& w : warnings) s += "  WARN " + w + "\n";
  return s;
}

Verdict checkProgram(const ProgramCost& cost, const Profile& profile) {
  Verdict v;
  v.subject = cost.name;
  const auto& t = profile.throughput;
  const auto& l = profile.stage;
  const auto& vs = cost.vertex;
  const auto& fs = cost.fragment;
  auto add = [&](std::string name, double value, double max) {
    v.lines.push_back(VerdictLine{std::move(name), value, max});
  };
  add("fragment cycles", longestCycles(fs, t), l.fragmentCycles);
  add("vertex cycles", longestCycles(vs, t), l.vertexCycles);
  add("vertex uniform vectors", vs.resources.uniformVectors, l.vertexUniformVectors);
  add("fragment uniform vectors", fs.resources.uniformVectors, l.fragmentUniformVectors);
  add("varying vectors", std::max(vs.resources.varyingVectors, fs.resources.varyingVectors),
      l.varyingVectors);
  add("vertex samplers", vs.resources.samplers, l.samplers);
  add("fragment samplers", fs.resources.samplers, l.samplers);
  add("draw buffers", fs.resources.drawBuffers, l.drawBuffers);
  add("uniform block size",
      std::max(vs.resources.maxUniformBlockSize, fs.resources.maxUniformBlockSize),
      l.uniformBlockSize);
  for (const StageCost* s : {&vs, &fs}) {
    const char* stage = s == &vs ? "vertex" : "fragment";
    if (!s->error.empty()) add(std::string(stage) + " SPIR-V parse (" + s->error + ")", 1, 0);
    for (const auto& w : s->precisionWarnings) v.warnings.push_back(std::string(stage) + ": " + w);
  }
  if (profile.precisionWarningsAreErrors)
    add("precision warnings", static_cast<double>(v.warnings.size()), 0);
  return v;
}

namespace {

// A blit resolve reads every sample of each multisampled target once and writes one pixel:
// priced as a full-screen pass fetching `samples` texels per pixel per target (the texture
// unit's work; Mali and Adreno drivers run blits as such shader passes).
template <class Scale>
FramePassRow resolveCost(const bundle::Bundle& bundle, const bundle::Pass& p, const Scale& scale,
                         const Throughput& throughput) {
  FramePassRow row;
  row.pass = p.name;
  row.kind = p.kind;
  row.scale = 1.0;
  for (const auto& r : p.resolves) {
    if (r.source >= bundle.targets.size()) continue;
    const double fetched = bundle.targets[r.source].samples * scale(r.source);
    row.samplesPerPixel += fetched;
    row.cyclesPerPixel += fetched / throughput.texture;
  }
  row.programCycles = row.cyclesPerPixel;
  return row;
}

}  // namespace

FrameRate frameRate(const FrameCost& frame, const Profile& profile) {
  const double inf = std::numeric_limits<double>::infinity();
  const double cyclesPerFrame = frame.cyclesPerPixel * profile.frame.referenceWidth *
                                static_cast<double>(profile.frame.referenceHeight);
  const double bytes = frame.traffic.bytesPerFrame();
  return {cyclesPerFrame > 0 ? profile.device.cycleRate() / cyclesPerFrame : inf,
          bytes > 0 ? profile.device.bandwidth() / bytes : inf};
}

FrameCost frameCost(const bundle::Bundle& bundle, const std::map<std::string, ProgramCost>& costs,
                    const Profile& profile) {
  FrameCost fc;
  const double outputPixels =
      static_cast<double>(profile.frame.referenceWidth) * profile.frame.referenceHeight;
  auto targetScale = [&](std::uint32_t index) -> double {
    if (index >= bundle.targets.size()) return 1.0;
    const bundle::Target& t = bundle.targets[index];
    if (t.fixedSize > 0) return static_cast<double>(t.fixedSize) * t.fixedSize / outputPixels;
    const double d = t.sizeDivisor > 0 ? t.sizeDivisor : 1;
    return 1.0 / (d * d);
  };
  fc.traffic = frameTraffic(bundle, profile);
  for (std::size_t i = 0; i < bundle.passes.size(); ++i) {
    const bundle::Pass& p = bundle.passes[i];
    if (p.kind == bundle::PassKind::Resolve) {
      fc.rows.push_back(resolveCost(bundle, p, targetScale, profile.throughput));
      fc.rows.back().bytes = fc.traffic.passes.at(i);
      fc.cyclesPerPixel += fc.rows.back().cyclesPerPixel;
      fc.samplesPerPixel += fc.rows.back().samplesPerPixel;
      continue;
    }
    FramePassRow row;
    row.pass = p.name;
    row.program = p.program < bundle.programs.size() ? bundle.programs[p.program].name : "";
    row.kind = p.kind;
    row.bytes = fc.traffic.passes.at(i);
    const std::uint32_t target =
        !p.colorTargets.empty() ? p.colorTargets.front().target : p.depthTarget;
    switch (p.kind) {
      case bundle::PassKind::Fullscreen:
        row.scale = targetScale(target);
        break;
      case bundle::PassKind::Shadow:
        row.scale = targetScale(target) * profile.frame.surfaceOverdraw;
        break;
      case bundle::PassKind::Surface:
      case bundle::PassKind::Hull:
        row.scale = targetScale(target) * profile.frame.surfaceOverdraw;
        break;
      case bundle::PassKind::Resolve:  // priced by resolveCost above
        break;
    }
    auto c = costs.find(row.program);
    if (c == costs.end()) {
      fc.missingPrograms.push_back(p.name + " (" + row.program + ")");
    } else {
      const StageCost& fs = c->second.fragment;
      row.programCycles = longestCycles(fs, profile.throughput);
      const double samples =
          fs.longestPath ? fs.longestPath->texture : std::numeric_limits<double>::infinity();
      row.cyclesPerPixel = row.programCycles * row.scale;
      row.samplesPerPixel = samples * row.scale;
    }
    fc.cyclesPerPixel += row.cyclesPerPixel;
    fc.samplesPerPixel += row.samplesPerPixel;
    fc.rows.push_back(row);
  }
  fc.fps = frameRate(fc, profile);
  return fc;
}

Verdict checkFrame(const std::string& subject, const FrameCost& frame, const Profile& profile) {
  Verdict v;
  v.subject = subject;
  v.lines.push_back(VerdictLine{"frame fragment cycles per pixel", frame.cyclesPerPixel,
                                profile.frame.fragmentCyclesPerPixel});
  v.lines.push_back(VerdictLine{"frame texture samples per pixel", frame.samplesPerPixel,
                                profile.frame.textureSamplesPerPixel});
  // At the frame rate the cycle budgets are derived for, the frame's bytes must fit the
  // system's DRAM bandwidth.
  v.lines.push_back(VerdictLine{"frame DRAM traffic (MB)", frame.traffic.bytesPerFrame() / 1e6,
                                profile.device.bandwidth() / profile.frame.minimumFps / 1e6});
  for (const auto& m : frame.missingPrograms)
    v.lines.push_back(VerdictLine{"program cost missing: " + m, 1, 0});
  return v;
}

}  // namespace jcf::budget

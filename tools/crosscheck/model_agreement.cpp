#include "model_agreement.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace jcf::budget {

double StageCycles::pipe(std::size_t i) const {
  const std::array<double, 6> v{fma, cvt, sfu, varying, texture, loadStore};
  return v.at(i);
}

double StageCycles::bound() const {
  double best = 0;
  for (std::size_t i = 0; i < kPipeNames.size(); ++i) best = std::max(best, pipe(i));
  return best;
}

std::string StageCycles::boundPipe() const {
  const double best = bound();
  if (best <= 0) return "none";
  for (std::size_t i = 0; i < kPipeNames.size(); ++i)
    if (pipe(i) == best) return kPipeNames[i];
  return "none";
}

std::vector<std::string> StageCycles::boundPipes(double tolerance) const {
  std::vector<std::string> names;
  const double best = bound();
  if (best <= 0) return {"none"};
  for (std::size_t i = 0; i < kPipeNames.size(); ++i)
    if (pipe(i) >= best - tolerance) names.push_back(kPipeNames[i]);
  return names;
}

StageCycles modelCycles(const PipeCounts& c, const Throughput& t) {
  if (t.sharedArithmetic)
    return StageCycles{.fma = c.fma / t.fma + c.cvt / t.cvt + c.sfu / t.sfu,
                       .varying = c.varying / t.varying,
                       .texture = c.texture / t.texture,
                       .loadStore = c.loadStore / t.loadStore};
  return StageCycles{c.fma / t.fma,         c.cvt / t.cvt,         c.sfu / t.sfu,
                     c.varying / t.varying, c.texture / t.texture, c.loadStore / t.loadStore};
}

namespace {

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) { return v[x] < v[y]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double average = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = average;
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

}  // namespace

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) return 0;
  return pearson(ranks(a), ranks(b));
}

Agreement compare(const std::vector<ProgramPair>& pairs, double minCycles) {
  Agreement g;
  g.programs = pairs.size();
  if (pairs.empty()) return g;
  std::vector<double> model, backend;
  double boundError = 0, ratio = 0;
  std::size_t agree = 0, boundCounted = 0;
  for (const ProgramPair& p : pairs) {
    model.push_back(p.model.bound());
    backend.push_back(p.backend.bound());
    if (p.backend.bound() > 0) {
      boundError += std::abs(p.model.bound() - p.backend.bound()) / p.backend.bound();
      ratio += p.model.bound() / p.backend.bound();
      ++boundCounted;
    }
    const auto ties = p.backend.boundPipes();
    if (std::find(ties.begin(), ties.end(), p.model.boundPipe()) != ties.end()) ++agree;
    for (std::size_t i = 0; i < kPipeNames.size(); ++i) {
      PipeError& e = g.pipes[i];
      const double m = p.model.pipe(i), b = p.backend.pipe(i);
      e.meanAbsoluteCycles += std::abs(m - b);
      if (b >= minCycles) {
        e.meanAbsolutePercent += std::abs(m - b) / b;
        ++e.counted;
      }
    }
  }
  const double n = static_cast<double>(pairs.size());
  g.spearman = spearman(model, backend);
  const double counted = static_cast<double>(boundCounted);
  g.boundMeanAbsolutePercent = boundCounted ? 100 * boundError / counted : 0;
  g.meanRatio = boundCounted ? ratio / counted : 0;
  g.boundPipeAgreement = 100 * static_cast<double>(agree) / n;
  for (PipeError& e : g.pipes) {
    e.meanAbsoluteCycles /= n;
    e.meanAbsolutePercent =
        e.counted ? 100 * e.meanAbsolutePercent / static_cast<double>(e.counted) : 0;
  }
  return g;
}

}  // namespace jcf::budget

#include "style_measure.h"

#include <algorithm>
#include <stdexcept>

namespace jcf::style_cost {
namespace {

// One frame: the sum of its passes, and each pass's time by name.
double frame(render::Renderer& r, const render::Scene& scene,
             std::map<std::string, std::vector<double>>& passMs) {
  if (std::string error = r.render(scene, true); !error.empty()) throw std::runtime_error(error);
  double ms = 0;
  for (const auto& t : r.timings()) {
    ms += t.milliseconds;
    passMs[t.pass].push_back(t.milliseconds);
  }
  return ms;
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<StyleFigure> measureInterleaved(const std::vector<StyleUnderTest>& styles,
                                            const std::string& baseline, const render::Scene& scene,
                                            int rounds) {
  std::size_t base = styles.size();
  for (std::size_t i = 0; i < styles.size(); ++i)
    if (styles[i].name == baseline) base = i;
  if (base == styles.size()) throw std::runtime_error("no style named " + baseline);
  // Warm-up: llvmpipe compiles a program's code on its first draw.
  std::map<std::string, std::vector<double>> discard;
  for (const auto& s : styles) frame(*s.renderer, scene, discard);
  std::vector<std::vector<double>> ms(styles.size());
  std::vector<std::map<std::string, std::vector<double>>> passMs(styles.size());
  for (int round = 0; round < rounds; ++round)
    for (std::size_t i = 0; i < styles.size(); ++i)
      ms[i].push_back(frame(*styles[i].renderer, scene, passMs[i]));
  std::vector<StyleFigure> out;
  for (std::size_t i = 0; i < styles.size(); ++i) {
    StyleFigure f;
    f.name = styles[i].name;
    f.medianMs = median(ms[i]);
    // Each frame against the baseline's frame of the same round: the load of the shared machine
    // changes slowly against a round, and the median drops the rounds a burst hit.
    std::vector<double> ratios;
    for (int round = 0; round < rounds; ++round)
      ratios.push_back(ms[i][static_cast<std::size_t>(round)] /
                       ms[base][static_cast<std::size_t>(round)]);
    f.ratioToBaseline = median(ratios);
    for (const auto& t : styles[i].renderer->timings())
      f.passes.push_back({t.pass, median(passMs[i][t.pass]), 0, 0});
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace jcf::style_cost

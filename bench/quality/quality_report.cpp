#include "quality_report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace jcf::quality {
namespace {

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

}  // namespace

void markFront(std::vector<QualityPoint>& points, const std::string& effect,
               const std::function<bool(const QualityPoint&, const QualityPoint&)>& comparable) {
  for (auto& p : points) {
    if (p.effect != effect) continue;
    p.onFront = true;
    for (const auto& q : points) {
      if (q.effect != effect || &q == &p || !comparable(p, q)) continue;
      bool noWorse = q.timeRatio <= p.timeRatio && q.error.rmse <= p.error.rmse;
      bool better = q.timeRatio < p.timeRatio || q.error.rmse < p.error.rmse;
      if (noWorse && better) {
        p.onFront = false;
        break;
      }
    }
  }
}

int chooseDefault(std::vector<QualityPoint>& points, const std::string& effect, double noise,
                  const std::function<bool(const QualityPoint&)>& eligible) {
  auto admitted = [&](const QualityPoint& p) {
    return p.effect == effect && p.fitsBudget && eligible(p);
  };
  double least = 1e300;
  for (const auto& p : points)
    if (admitted(p)) least = std::min(least, p.error.rmse);
  int best = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!admitted(p) || p.error.rmse > least + noise) continue;
    if (best < 0 ||
        p.effectCyclesPerPixel < points[static_cast<std::size_t>(best)].effectCyclesPerPixel)
      best = static_cast<int>(i);
  }
  if (best >= 0) points[static_cast<std::size_t>(best)].chosen = true;
  return best;
}

void writeJson(const std::string& path, const std::vector<QualityPoint>& points,
               const std::string& effect, const std::string& about) {
  nlohmann::json out{{"about", about}, {"points", nlohmann::json::array()}};
  for (const auto& p : points) {
    if (p.effect != effect) continue;
    nlohmann::json j{{"label", p.label},
                     {"resolution", p.resolution},
                     {"time_ratio_to_scientific", p.timeRatio},
                     {"median_frame_ms", p.frameMs},
                     {"median_scientific_frame_ms", p.baselineMs},
                     {"static_cost",
                      {{"effect_cycles_per_pixel", p.effectCyclesPerPixel},
                       {"frame_cycles_per_pixel", p.frameCyclesPerPixel},
                       {"dearest_program_fragment_cycles", p.programCycles},
                       {"fits_mid_range", p.fitsBudget},
                       {"over", p.overLimits}}},
                     {"error",
                      {{"rmse", p.error.rmse},
                       {"max", p.error.maxError},
                       {"share_over_tolerance", p.error.shareOver},
                       {"tolerance", p.tolerance},
                       {"pixels", p.error.pixels}}},
                     {"pareto_front", p.onFront},
                     {"mid_range_pick", p.chosen}};
    if (effect == "ssao") {
      j["samples"] = p.samples;
      j["blur"] = p.blur;
    } else if (effect == "dof") {
      j["sigma"] = p.sigma;
      j["layers"] = p.layers;
      if (p.hasBand)
        j["near_silhouette_band"] = {{"rmse", p.bandError.rmse},
                                     {"max", p.bandError.maxError},
                                     {"share_over_tolerance", p.bandError.shareOver},
                                     {"pixels", p.bandError.pixels}};
    } else if (effect == "shadow") {
      j["shadow"] = p.shadow;
      j["shadow_map"] = p.mapSize;
      if (p.shadow == "soft") j["shadow_taps"] = p.taps;
      j["static_cost"]["frame_texture_samples_per_pixel"] = p.frameSamplesPerPixel;
      j["error"]["unit"] = "1/255 display steps, every channel of every pixel";
      j["test_scene_error"] = {{"rmse", p.secondError.rmse},
                               {"max", p.secondError.maxError},
                               {"share_over_tolerance", p.secondError.shareOver},
                               {"pixels", p.secondError.pixels}};
    }
    out["points"].push_back(j);
  }
  std::ofstream(path) << out.dump(2) << "\n";
}

std::string writePlot(const std::string& dir, const std::vector<QualityPoint>& points,
                      const std::string& effect, const std::string& title,
                      const std::string& errorLabel) {
  std::string base = dir + "/quality_" + effect;
  std::map<std::string, std::string> series;  // series name -> data block
  std::vector<const QualityPoint*> front;
  for (const auto& p : points) {
    if (p.effect != effect) continue;
    series[p.series] +=
        fixed(p.timeRatio, 4) + " " + fixed(p.error.rmse, 5) + " \"" +
        (!p.tag.empty()                                     ? p.tag
         : p.effect != "ssao"                               ? fixed(p.sigma, 0)
         : p.series.find("blur 2/6/8") != std::string::npos ? "B" + std::to_string(p.blur)
                                                            : std::to_string(p.samples)) +
        "\"\n";
    if (p.onFront) front.push_back(&p);
  }
  // One step line per front (shadows: one per type); a single blank line breaks a gnuplot line.
  std::sort(front.begin(), front.end(), [](const QualityPoint* a, const QualityPoint* b) {
    return a->shadow != b->shadow ? a->shadow < b->shadow : a->timeRatio < b->timeRatio;
  });
  std::ofstream dat(base + ".dat");
  std::vector<std::string> names;
  for (const auto& [name, block] : series) {
    dat << "# " << name << "\n" << block << "\n\n";
    names.push_back(name);
  }
  dat << "# front\n";
  for (std::size_t i = 0; i < front.size(); ++i) {
    if (i > 0 && front[i]->shadow != front[i - 1]->shadow) dat << "\n";
    dat << fixed(front[i]->timeRatio, 4) << " " << fixed(front[i]->error.rmse, 5) << "\n";
  }
  dat << "\n\n# chosen\n";
  for (const auto& p : points)
    if (p.effect == effect && p.chosen)
      dat << fixed(p.timeRatio, 4) << " " << fixed(p.error.rmse, 5) << "\n";
  dat.close();
  std::ofstream gp(base + ".gp");
  gp << "set terminal pngcairo size 900,600 noenhanced\n"
     << "set output '" << base << ".png'\n"
     << "set title '" << title << "'\n"
     << "set xlabel 'frame time / Scientific frame time (llvmpipe, median of interleaved pairs)'\n"
     << "set ylabel '" << errorLabel << "'\n"
     << "set grid\nset key top right box opaque\n"
     << "plot ";
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
  for (std::size_t i = 0; i < names.size(); ++i)
    gp << "'" << base << ".dat' index " << i << " using 1:2 with linespoints pt 7 lc rgb '"
       << colours[i % 6] << "' title '" << names[i] << "', '' index " << i
       << " using 1:2:3 with labels offset 0.8,0.6 notitle, ";
  gp << "'' index " << names.size()
     << " using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front', "
     << "'' index " << names.size() + 1
     << " using 1:2 with points pt 6 ps 3 lw 2 lc rgb 'red' title 'pick for mid-range'\n";
  gp.close();
  std::string command = "gnuplot '" + base + ".gp' 2>&1";
  if (std::system(command.c_str()) != 0)
    return "gnuplot failed or is missing (scripts/install-deps installs gnuplot-nox); data in " +
           base + ".dat";
  return "";
}

std::string markdownTable(const std::vector<QualityPoint>& points, const std::string& effect) {
  if (effect == "shadow") return shadowTable(points);
  std::ostringstream md;
  // DoF adds the near silhouette band's RMSE (blank for layers without a near layer).
  bool band = effect == "dof";
  md << "| point | time ratio | effect cycles/px | frame cycles/px | fits mid-range | RMSE | max | "
        "share > tol | "
     << (band ? "near band RMSE | " : "") << "front |\n|---|---|---|---|---|---|---|---|---|"
     << (band ? "---|" : "") << "\n";
  for (const auto& p : points) {
    if (p.effect != effect) continue;
    md << "| " << (p.chosen ? "**" + p.label + "** (pick)" : p.label) << " | "
       << fixed(p.timeRatio, 2) << " | " << fixed(p.effectCyclesPerPixel, 1) << " | "
       << fixed(p.frameCyclesPerPixel, 1) << " | " << (p.fitsBudget ? "yes" : "no: " + p.overLimits)
       << " | " << fixed(p.error.rmse, 4) << " | " << fixed(p.error.maxError, 3) << " | "
       << fixed(p.error.shareOver, 3) << " | "
       << (band ? (p.hasBand ? fixed(p.bandError.rmse, 4) : std::string()) + " | " : "")
       << (p.onFront ? "yes" : "") << " |\n";
  }
  return md.str();
}

std::string shadowTable(const std::vector<QualityPoint>& points) {
  std::ostringstream md;
  md << "| point | time ratio | shadow cycles/px | frame cycles/px | frame texture samples/px | "
        "fits mid-range | RMSE molecule | max | share > tol | RMSE test scene | max | front |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : points) {
    if (p.effect != "shadow") continue;
    md << "| " << (p.chosen ? "**" + p.label + "** (pick)" : p.label) << " | "
       << fixed(p.timeRatio, 2) << " | " << fixed(p.effectCyclesPerPixel, 2) << " | "
       << fixed(p.frameCyclesPerPixel, 1) << " | " << fixed(p.frameSamplesPerPixel, 1) << " | "
       << (p.fitsBudget ? "yes" : "no: " + p.overLimits) << " | " << fixed(p.error.rmse, 3) << " | "
       << fixed(p.error.maxError, 0) << " | " << fixed(p.error.shareOver, 4) << " | "
       << fixed(p.secondError.rmse, 3) << " | " << fixed(p.secondError.maxError, 0) << " | "
       << (p.onFront ? "yes" : "") << " |\n";
  }
  return md.str();
}

}  // namespace jcf::quality

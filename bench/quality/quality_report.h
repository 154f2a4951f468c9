#pragma once
// What quality_bench writes: the Pareto front and the chosen default per effect, the JSON
// figures, gnuplot plots (error against time, front marked) and the Markdown summary.

#include <functional>
#include <string>
#include <vector>

#include "quality_point.h"

namespace jcf::quality {

// Marks the points of `effect` that no other point of it beats in both time ratio and RMSE;
// `comparable` limits the rivals (points held against different references).
void markFront(
    std::vector<QualityPoint>& points, const std::string& effect,
    const std::function<bool(const QualityPoint&, const QualityPoint&)>& comparable =
        [](const QualityPoint&, const QualityPoint&) { return true; });
// The default among the points of `effect` that `eligible` admits and that fit the budget: the
// statically cheapest point whose RMSE is within `noise` of the least RMSE that fits (RMSE
// differences below the noise are not a reason to pay more). Marks it; -1 when none fits.
int chooseDefault(std::vector<QualityPoint>& points, const std::string& effect, double noise,
                  const std::function<bool(const QualityPoint&)>& eligible);

void writeJson(const std::string& path, const std::vector<QualityPoint>& points,
               const std::string& effect, const std::string& about);
// Writes DIR/quality_EFFECT.dat and .gp and runs gnuplot for DIR/quality_EFFECT.png; returns ""
// or why there is no plot.
std::string writePlot(const std::string& dir, const std::vector<QualityPoint>& points,
                      const std::string& effect, const std::string& title,
                      const std::string& errorLabel);
// A Markdown table of `effect`'s points.
std::string markdownTable(const std::vector<QualityPoint>& points, const std::string& effect);
// The shadow points' table: texture samples and the second scene's error as well.
std::string shadowTable(const std::vector<QualityPoint>& points);

}  // namespace jcf::quality

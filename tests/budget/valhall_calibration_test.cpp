// The cost model held against Mesa's Valhall compiler (bifrost_compiler for Mali-G78) on every
// program of the paper configs and of 200 random configs. Mesa's figures are committed in
// data/mesa_valhall.json (written by bench/mesa_crosscheck.sh), so this needs no Mesa build;
// the model's are computed here from the same programs, matched by their sources' digest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "crosscheck_programs.h"
#include "jcf/budget/profile.h"
#include "model_agreement.h"
#include "under_asan.h"

namespace jcf::budget {
namespace {

struct Pairs {
  std::vector<ProgramPair> fragment, vertex;              // Mali-G78 at Valhall's peaks
  std::vector<ProgramPair> lowEndFragment, lowEndVertex;  // Mali-G52 at the low-end profile's
  std::vector<std::string> unmatched;
};

Throughput lowEndThroughput() {
  const auto p = loadProfile(std::string(JCF_SOURCE_DIR) + "/configs/budgets/low-end.json");
  EXPECT_TRUE(p.ok());
  return p.ok() ? p.profile().throughput : Throughput{};
}

// Under the sanitizers compiling every committed random config took 185 s; every 8th still
// runs the whole model and pairing code, and the agreement figures are the release run's.
#ifdef JCF_UNDER_ASAN
constexpr std::size_t kRandomConfigStride = 8;
#else
constexpr std::size_t kRandomConfigStride = 1;
#endif

Pairs pairUp() {
  const std::string source = JCF_SOURCE_DIR;
  const auto mesa = crosscheck::readMesaTable(source + "/tests/budget/data/mesa_valhall.json");
  auto configs = crosscheck::paperConfigs(source);
  std::size_t index = 0;
  for (auto& c : crosscheck::committedRandomConfigs(source))
    if (index++ % kRandomConfigStride == 0) configs.push_back(std::move(c));
  std::vector<std::string> errors;
  const auto programs = crosscheck::distinctPrograms(configs, errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  Pairs pairs;
  const Throughput lowEnd = lowEndThroughput();
  for (const auto& p : programs) {
    const auto m = mesa.find(p.digest);
    if (m == mesa.end()) {
      pairs.unmatched.push_back(p.config + " " + p.name);
      continue;
    }
    const crosscheck::MesaRow& mesaRow = m->second;
    pairs.fragment.push_back(
        {mesaRow.label, crosscheck::modelFragment(p), mesaRow.valhall.fragment});
    pairs.vertex.push_back({mesaRow.label, crosscheck::modelVertex(p), mesaRow.valhall.vertex()});
    if (mesaRow.bifrost) {
      pairs.lowEndFragment.push_back(
          {mesaRow.label, crosscheck::modelFragment(p, lowEnd), mesaRow.bifrost->fragment});
      pairs.lowEndVertex.push_back(
          {mesaRow.label, crosscheck::modelVertex(p, lowEnd), mesaRow.bifrost->vertex()});
    }
  }
  return pairs;
}

// JCF_CALIBRATION_DUMP=FILE writes every fragment pair, pipe by pipe, for a look at residuals.
void dump(const std::vector<ProgramPair>& pairs) {
  const char* path = std::getenv("JCF_CALIBRATION_DUMP");
  if (path == nullptr) return;
  std::ofstream out(path);
  for (const ProgramPair& p : pairs) {
    out << p.name;
    for (std::size_t i = 0; i < kPipeNames.size(); ++i)
      out << '\t' << p.model.pipe(i) << '\t' << p.backend.pipe(i);
    out << '\n';
  }
}

void print(const char* what, const Agreement& g, std::vector<ProgramPair> pairs) {
  std::printf(
      "%s: %zu programs, Spearman %.3f, bound cycles %.1f%% mean error (model/Mesa %.2f), "
      "bound pipe agrees on %.1f%%\n",
      what, g.programs, g.spearman, g.boundMeanAbsolutePercent, g.meanRatio, g.boundPipeAgreement);
  for (std::size_t i = 0; i < kPipeNames.size(); ++i)
    std::printf("  %-10s %6.1f%% mean error over %zu programs, %.3f cycles mean absolute\n",
                kPipeNames[i], g.pipes[i].meanAbsolutePercent, g.pipes[i].counted,
                g.pipes[i].meanAbsoluteCycles);
  auto error = [](const ProgramPair& p) {
    return p.backend.bound() > 0 ? std::abs(p.model.bound() / p.backend.bound() - 1) : 0.0;
  };
  std::sort(pairs.begin(), pairs.end(),
            [&](const auto& a, const auto& b) { return error(a) > error(b); });
  for (std::size_t i = 0; i < std::min<std::size_t>(5, pairs.size()); ++i)
    std::printf("  worst: %-40s model %.3f (%s) Mesa %.3f (%s)\n", pairs[i].name.c_str(),
                pairs[i].model.bound(), pairs[i].model.boundPipe().c_str(),
                pairs[i].backend.bound(), pairs[i].backend.boundPipe().c_str());
}

TEST(ValhallCalibration, ModelFollowsMesaOnEveryCrossCheckProgram) {
  const Pairs pairs = pairUp();
  EXPECT_TRUE(pairs.unmatched.empty())
      << pairs.unmatched.size() << " programs have no Mesa figures, first "
      << (pairs.unmatched.empty() ? "" : pairs.unmatched.front())
      << ": the emitted GLSL changed; regenerate the table with bench/mesa_crosscheck.sh";
  ASSERT_GT(pairs.fragment.size() * kRandomConfigStride, 300u);
  const Agreement fragment = compare(pairs.fragment);
  const Agreement vertex = compare(pairs.vertex);
  dump(pairs.fragment);
  print("fragment", fragment, pairs.fragment);
  print("vertex (position + varying shaders)", vertex, pairs.vertex);
  // The low-end profile stands for Mali-G52, a Bifrost GPU: one arithmetic pipe, its
  // throughput fitted by bench/mesa_crosscheck.sh. Same programs, so the same test.
  ASSERT_EQ(pairs.lowEndFragment.size(), pairs.fragment.size());
  const Agreement lowEnd = compare(pairs.lowEndFragment);
  const Agreement lowEndVertex = compare(pairs.lowEndVertex);
  print("Mali-G52 fragment, low-end profile", lowEnd, pairs.lowEndFragment);
  print("Mali-G52 vertex, low-end profile", lowEndVertex, pairs.lowEndVertex);
  if (kRandomConfigStride != 1) return;  // a sample: too few programs for the statistics
  // The goals of docs/budget.md, "Held against Mesa's Mali compiler".
  EXPECT_GE(fragment.spearman, 0.95);
  EXPECT_LE(fragment.boundMeanAbsolutePercent, 20.0);
  EXPECT_GE(fragment.boundPipeAgreement, 90.0);
  EXPECT_GE(vertex.spearman, 0.95);
  EXPECT_LE(vertex.boundMeanAbsolutePercent, 20.0);
  EXPECT_GE(vertex.boundPipeAgreement, 90.0);

  EXPECT_GE(lowEnd.spearman, 0.95);
  EXPECT_LE(lowEnd.boundMeanAbsolutePercent, 20.0);
  EXPECT_GE(lowEnd.boundPipeAgreement, 90.0);
  EXPECT_LE(lowEndVertex.boundMeanAbsolutePercent, 20.0);
}

TEST(ValhallCalibration, SpearmanOfKnownRanks) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 1, 2}, {5, 5, 9}), 1.0);
}

TEST(ValhallCalibration, BoundPipeTiesCountAsAgreement) {
  const StageCycles mesa{.fma = 2, .varying = 2};
  const Agreement g = compare({{"tie", StageCycles{.varying = 2.5}, mesa}});
  EXPECT_DOUBLE_EQ(g.boundPipeAgreement, 100.0);
  EXPECT_NEAR(g.boundMeanAbsolutePercent, 25.0, 1e-9);
}

}  // namespace
}  // namespace jcf::budget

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
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "jcf/budget/crosscheck.h"
#include "jcf/bundle/checksum.h"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"

namespace jcf::budget {
namespace {

using nlohmann::json;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string sourceDigest(const std::string& vertex, const std::string& fragment) {
  const std::string both = vertex + '\0' + fragment;
  const auto d = bundle::sha256(
      {reinterpret_cast<const std::uint8_t*>(both.data()), static_cast<std::size_t>(both.size())});
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (std::uint8_t b : d) {
    s += hex[b >> 4];
    s += hex[b & 15];
  }
  return s;
}

StageCycles figuresOf(const json& j) {
  return StageCycles{j.at("fma").get<double>(),     j.at("cvt").get<double>(),
                     j.at("sfu").get<double>(),     j.at("varying").get<double>(),
                     j.at("texture").get<double>(), j.at("loadStore").get<double>()};
}

struct MesaProgram {
  std::string label;
  StageCycles fragment, vertex;  // vertex: the position and varying shaders summed
};

std::map<std::string, MesaProgram> loadMesaTable() {
  const json table =
      json::parse(readText(std::string(JCF_SOURCE_DIR) + "/tests/budget/data/mesa_valhall.json"));
  std::map<std::string, MesaProgram> byDigest;
  for (const json& p : table.at("programs")) {
    MesaProgram m;
    m.label = p.at("config").get<std::string>() + " " + p.at("program").get<std::string>();
    m.fragment = figuresOf(p.at("fragment"));
    const StageCycles pos = figuresOf(p.at("position")), var = figuresOf(p.at("varying"));
    m.vertex = StageCycles{pos.fma + var.fma,         pos.cvt + var.cvt,
                           pos.sfu + var.sfu,         pos.varying + var.varying,
                           pos.texture + var.texture, pos.loadStore + var.loadStore};
    byDigest[p.at("digest").get<std::string>()] = m;
  }
  return byDigest;
}

// (name, JCF text) of the paper configs and the committed random ones.
std::vector<std::pair<std::string, std::string>> crossCheckConfigs() {
  std::vector<std::pair<std::string, std::string>> configs;
  for (const char* name : {"advertisement", "education", "future", "scientific"})
    configs.emplace_back(std::string(name) + ".json",
                         readText(std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json"));
  const json random = json::parse(
      readText(std::string(JCF_SOURCE_DIR) + "/tests/budget/data/crosscheck_configs.json"));
  for (const json& c : random.at("configs"))
    configs.emplace_back(c.at("name").get<std::string>(), c.at("config").dump());
  return configs;
}

struct Pairs {
  std::vector<ProgramPair> fragment, vertex;
  std::vector<std::string> unmatched;
};

Pairs pairUp() {
  const auto mesa = loadMesaTable();
  Pairs pairs;
  std::map<std::string, bool> seen;
  variants::ProgramBuilder builder;
  for (const auto& [name, text] : crossCheckConfigs()) {
    LoadResult loaded = loadConfigText(text, name);
    EXPECT_TRUE(loaded.config.has_value()) << name;
    if (!loaded.config) continue;
    const auto out = pipeline::compileConfig(*loaded.config, text, name, builder, 2);
    EXPECT_TRUE(out.ok()) << name;
    for (const auto& p : out.programs) {
      const auto bp = std::find_if(out.bundle.programs.begin(), out.bundle.programs.end(),
                                   [&](const auto& b) { return b.name == p.name; });
      if (bp == out.bundle.programs.end()) continue;
      const std::string digest = sourceDigest(bp->vertexSource, bp->fragmentSource);
      if (seen[digest]) continue;
      seen[digest] = true;
      const auto m = mesa.find(digest);
      if (m == mesa.end()) {
        pairs.unmatched.push_back(name + " " + p.name);
        continue;
      }
      const ProgramCost cost = analyzeProgram(p.name, p.vertexSpirv, p.fragmentSpirv);
      const Throughput valhall;  // Mali-G78's per-cycle peaks, as Mesa's statistics use
      pairs.fragment.push_back(
          {m->second.label, modelCycles(cost.fragment.total, valhall), m->second.fragment});
      pairs.vertex.push_back(
          {m->second.label, modelCycles(cost.vertex.total, valhall), m->second.vertex});
    }
  }
  return pairs;
}

// JCF_CALIBRATION_DUMP=FILE writes every pair, pipe by pipe, for a look at the residuals.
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
  ASSERT_GT(pairs.fragment.size(), 300u);
  const Agreement fragment = compare(pairs.fragment);
  const Agreement vertex = compare(pairs.vertex);
  dump(pairs.fragment);
  print("fragment", fragment, pairs.fragment);
  print("vertex (position + varying shaders)", vertex, pairs.vertex);
  // The goals of docs/budget.md, "Held against Mesa's Mali compiler".
  EXPECT_GE(fragment.spearman, 0.95);
  EXPECT_LE(fragment.boundMeanAbsolutePercent, 20.0);
  EXPECT_GE(fragment.boundPipeAgreement, 90.0);
  EXPECT_GE(vertex.spearman, 0.95);
  EXPECT_LE(vertex.boundMeanAbsolutePercent, 20.0);
  EXPECT_GE(vertex.boundPipeAgreement, 90.0);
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

// Where one program's compile goes, stage by stage, for the heaviest program of each paper
// config (the fragment stage of its first program with the most constants), run side by side:
// glslang (GLSL -> SPIR-V), specialization + optimization (SPIRV-Tools), emission
// (SPIRV-Cross -> GLSL ES 3.00), the ESSL 300 re-check (glslang again), reflection, the budget
// model, and the whole config: plan + every program + bundle, and the bundle write alone.
// The figure that matters is each stage's share of the whole, not absolute times.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "jcf/budget/cost.h"
#include "jcf/bundle/codec.h"
#include "jcf/spirv/check_essl.hpp"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/emit.hpp"
#include "jcf/spirv/inspect.hpp"
#include "jcf/spirv/reflect.hpp"
#include "jcf/spirv/specialize.hpp"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"
#include "plan/frame_plan.h"
#include "shaders/embedded_shaders.h"

namespace {

using namespace jcf;

const char* kNames[] = {"advertisement", "education", "scientific", "future"};

std::string readConfig(const char* name) {
  std::ifstream in(std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Fixture {
  Config config;
  variants::ProgramRequest request;
  spirv::Words unspecialized, specialized;
  std::map<std::uint32_t, spirv::SpecValue> values;
  std::string essl;
};

// The config's program with the most constants: the one specialization changes most.
Fixture fixtureFor(int index) {
  Fixture f;
  f.config = *loadConfigText(readConfig(kNames[index]), kNames[index]).config;
  const plan::FramePlan plan = plan::planFrame(f.config);
  f.request = plan.programs.front();
  for (const auto& r : plan.programs)
    if (r.constants.size() > f.request.constants.size()) f.request = r;
  const auto source = shaders::findShaderSource(f.request.fragmentShader);
  f.unspecialized = spirv::compileToSpirv(spirv::Stage::Fragment, *source, f.request.fragmentShader,
                                          f.request.defines)
                        .value;
  for (const auto& info : spirv::listSpecConstants(f.unspecialized))
    if (auto it = f.request.constants.find(info.name); it != f.request.constants.end())
      f.values.emplace(info.specId, it->second);
  f.specialized = spirv::specialize(f.unspecialized, f.values).value;
  f.essl = spirv::emitEssl300(f.specialized, spirv::Stage::Fragment).value;
  return f;
}

const Fixture& fixture(int index) {
  static std::map<int, Fixture> cache;
  auto it = cache.find(index);
  if (it == cache.end()) it = cache.emplace(index, fixtureFor(index)).first;
  return it->second;
}

void label(benchmark::State& state) {
  state.SetLabel(std::string(kNames[state.range(0)]) + " " +
                 fixture(static_cast<int>(state.range(0))).request.name + ".frag");
}

void BM_Glslang(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  const auto source = shaders::findShaderSource(f.request.fragmentShader);
  for (auto _ : state)
    benchmark::DoNotOptimize(spirv::compileToSpirv(spirv::Stage::Fragment, *source,
                                                   f.request.fragmentShader, f.request.defines));
  label(state);
}

void BM_SpecializeAndOptimize(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(spirv::specialize(f.unspecialized, f.values));
  label(state);
}

void BM_EmitEssl300(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(spirv::emitEssl300(f.specialized, spirv::Stage::Fragment));
  label(state);
}

void BM_CheckEssl300(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(spirv::checkEssl300(spirv::Stage::Fragment, f.essl, "bench.frag"));
  label(state);
}

void BM_Reflect(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(spirv::reflect(f.specialized));
  label(state);
}

void BM_BudgetModel(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(budget::analyzeStage(f.specialized, budget::Stage::Fragment));
  label(state);
}

void BM_WholeConfig(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::compileConfig(f.config, "", "bench"));
  state.SetLabel(kNames[state.range(0)]);
}

void BM_BundleWrite(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  const bundle::Bundle b = pipeline::compileConfig(f.config, "", "bench").bundle;
  for (auto _ : state) benchmark::DoNotOptimize(bundle::writeBundle(b));
  state.SetLabel(kNames[state.range(0)]);
}

}  // namespace

BENCHMARK(BM_Glslang)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpecializeAndOptimize)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmitEssl300)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckEssl300)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reflect)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BudgetModel)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeConfig)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BundleWrite)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

// Cost of the JCF front end per config, as a build system pays it: parse with positions,
// then validate. The plain nlohmann parse of the same text runs side by side, so the figure
// that matters is the ratio (what source positions and validation add), not absolute time.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "jcf/validate.h"

namespace {

std::string readConfig(const char* name) {
  std::ifstream in(std::string(JCF_SOURCE_DIR) + "/configs/" + name + ".json");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kNames[] = {"advertisement", "education", "scientific", "future"};

void BM_PlainParse(benchmark::State& state) {
  std::string text = readConfig(kNames[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(nlohmann::json::parse(text));
  state.SetLabel(kNames[state.range(0)]);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_LoadAndValidate(benchmark::State& state) {
  std::string text = readConfig(kNames[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(jcf::loadConfigText(text, "bench.json"));
  state.SetLabel(kNames[state.range(0)]);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

BENCHMARK(BM_PlainParse)->DenseRange(0, 3);
BENCHMARK(BM_LoadAndValidate)->DenseRange(0, 3);

}  // namespace

BENCHMARK_MAIN();

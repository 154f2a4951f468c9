// Bond perception cost per atom on ordinary and hostile inputs, side by side in one run: the
// figure that matters is that nanoseconds per atom stay flat as the atom count grows (linear
// cost) and that the worst input under the density cap costs a bounded multiple of an ordinary
// one. Inputs: carbon on a 1.5 A cubic lattice (every axis neighbour bonds, like a real organic
// density), caesium on a 2 A lattice (about 80 candidates per atom, capped at 12), caesium 1.25 A
// apart (64 atoms in each 4.95 A grid cell, exactly the cap: 0.5 atoms per cubic angstrom, 2.5
// times diamond; the most work any accepted input can ask for), and coincident copies (refused at
// once).
#include <benchmark/benchmark.h>

#include <cmath>

#include "jcf/molecule/molecule.hpp"

namespace {

using jcf::molecule::Atom;

std::vector<Atom> lattice(std::uint8_t element, std::int64_t count, float spacing) {
  const auto side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(count))));
  std::vector<Atom> atoms;
  atoms.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < side && static_cast<std::int64_t>(atoms.size()) < count; ++i)
    for (int j = 0; j < side && static_cast<std::int64_t>(atoms.size()) < count; ++j)
      for (int k = 0; k < side && static_cast<std::int64_t>(atoms.size()) < count; ++k)
        atoms.push_back({element, spacing * static_cast<float>(i), spacing * static_cast<float>(j),
                         spacing * static_cast<float>(k)});
  return atoms;
}

void perceive(benchmark::State& state, const std::vector<Atom>& atoms) {
  std::size_t bonds = 0;
  bool refused = false;
  for (auto _ : state) {
    const jcf::molecule::PerceivedBonds p = jcf::molecule::perceiveBonds(atoms);
    bonds = p.bonds.size();
    refused = !p.error.empty();
    benchmark::DoNotOptimize(bonds);
  }
  state.counters["atoms"] = static_cast<double>(atoms.size());
  state.counters["bonds"] = static_cast<double>(bonds);
  state.counters["refused"] = refused ? 1.0 : 0.0;
  state.counters["ns_per_atom"] = benchmark::Counter(
      static_cast<double>(atoms.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_OrganicDensity(benchmark::State& state) {
  perceive(state, lattice(6, state.range(0), 1.5f));
}
void BM_CaesiumCapped(benchmark::State& state) {
  perceive(state, lattice(55, state.range(0), 2.0f));
}
void BM_CaesiumAtDensityCap(benchmark::State& state) {
  perceive(state, lattice(55, state.range(0), 1.25f));
}
void BM_CoincidentCopies(benchmark::State& state) {
  perceive(state, std::vector<Atom>(static_cast<std::size_t>(state.range(0)), Atom{6, 1, 2, 3}));
}

}  // namespace

BENCHMARK(BM_OrganicDensity)
    ->RangeMultiplier(10)
    ->Range(1000, 1'000'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CaesiumCapped)
    ->RangeMultiplier(10)
    ->Range(1000, 100'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CaesiumAtDensityCap)
    ->RangeMultiplier(10)
    ->Range(1000, 100'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CoincidentCopies)
    ->RangeMultiplier(10)
    ->Range(1000, 1'000'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

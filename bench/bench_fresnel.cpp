// Cost of one Fresnel evaluation, against std::sin + std::cos of the same argument
// (BM_SinCos) so figures can be quoted as ratios measured in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "ccpilot/geometry/fresnel.hpp"

namespace {

/// Fixed, shuffled arguments in [lo, hi]: scattered like a planner's calls, so branches
/// between the approximation's ranges are not learnt from a regular sweep.
std::vector<double> arguments(double lo, double hi) {
  constexpr std::size_t kCount = 4096;  // power of two: index by masking
  std::mt19937_64 rng(20110828);
  std::uniform_real_distribution<double> uniform(lo, hi);
  std::vector<double> xs(kCount);
  for (double& x : xs) x = uniform(rng);
  return xs;
}

const std::vector<double>& zeroToTen() {
  static const std::vector<double> xs = arguments(0.0, 10.0);
  return xs;
}

const std::vector<double>& tenToThousand() {
  static const std::vector<double> xs = arguments(10.0, 1000.0);
  return xs;
}

void runFresnel(benchmark::State& state, const std::vector<double>& xs) {
  std::size_t i = 0;
  for (auto _ : state) {
    const ccpilot::geometry::FresnelCS cs = ccpilot::geometry::fresnel(xs[i]);
    benchmark::DoNotOptimize(cs);
    i = (i + 1) & (xs.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Fresnel(benchmark::State& state) { runFresnel(state, zeroToTen()); }

void BM_FresnelLarge(benchmark::State& state) { runFresnel(state, tenToThousand()); }

void BM_SinCos(benchmark::State& state) {
  const std::vector<double>& xs = zeroToTen();
  std::size_t i = 0;
  for (auto _ : state) {
    const double s = std::sin(xs[i]);
    const double c = std::cos(xs[i]);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
    i = (i + 1) & (xs.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_Fresnel);
BENCHMARK(BM_FresnelLarge);
BENCHMARK(BM_SinCos);

// Coverage planning (issue 13): the stadium case (8 x 15, under 1 s wanted) and a 50 x 50 grid with 10 % obstacles
// (under 60 s wanted), each algorithm with its defaults. One iteration each: the plans are deterministic.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "skyweave/planning/instances.hpp"
#include "skyweave/planning/planner.hpp"

namespace {

using namespace skyweave::planning;

void plan(benchmark::State& state, const Grid& grid, Cell start) {
  PlanOptions o;
  o.algorithm = static_cast<Algorithm>(state.range(0));
  double energy = 0.0;
  for (auto _ : state) {
    const Plan p = plan_path(grid, grid.index(start), o);
    energy = p.metrics.energy_j;
    benchmark::DoNotOptimize(p.walk.data());  // (a double through DoNotOptimize came back as garbage here)
  }
  char label[96];
  std::snprintf(label, sizeof label, "%s %d cells %.3f J", to_string(o.algorithm), grid.free_count(), energy);
  state.SetLabel(label);
}

void BM_PlanStadium(benchmark::State& state) { plan(state, stadium_grid(), kStadiumStart); }
void BM_PlanGrid50x50(benchmark::State& state) {
  plan(state, random_grid(50, 50, 10.0, 0.10, 1, {0, 0}), {0, 0});
}

constexpr int64_t kDls = static_cast<int64_t>(Algorithm::Dls);
constexpr int64_t kLkhd = static_cast<int64_t>(Algorithm::Lkhd);
constexpr int64_t kBous = static_cast<int64_t>(Algorithm::Boustrophedon);

BENCHMARK(BM_PlanStadium)->Arg(kDls)->Arg(kLkhd)->Arg(kBous)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanGrid50x50)->Arg(kDls)->Arg(kLkhd)->Arg(kBous)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

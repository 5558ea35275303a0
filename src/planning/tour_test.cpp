#include <gtest/gtest.h>

#include <algorithm>

#include "skyweave/core/rng.hpp"
#include "skyweave/planning/instances.hpp"
#include "skyweave/planning/metrics.hpp"
#include "skyweave/planning/tour.hpp"

namespace skyweave::planning {
namespace {

// The grid's free cells in a random order that keeps the first (the start) first.
std::vector<int> shuffled_free_cells(const Grid& g, Rng& rng) {
  std::vector<int> order = g.free_cells();
  for (size_t i = order.size() - 1; i > 1; --i) std::swap(order[i], order[1 + rng.below(i)]);
  return order;
}

// The local search trusts runs_energy_j's junction differences to be exact energy changes: check that on random
// rearrangements (reversals, moved segments, double bridges) of random orders on grids with obstacles.
TEST(PlanningTour, JunctionDifferencesAreExactEnergyChanges) {
  const EnergyModel model;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Grid g = random_grid(6, 7, 5.0, 0.2, seed, {0, 0});
    Connections conn(g, model);
    Rng rng = RngStreams(seed).derive("test/tour");
    const std::vector<int> order = shuffled_free_cells(g, rng);
    const int n = static_cast<int>(order.size());
    for (int trial = 0; trial < 50; ++trial) {
      // cut into 2..5 runs, shuffle all but the first, reverse some
      std::vector<int> cuts{0};
      const int pieces = 2 + static_cast<int>(rng.below(4));
      for (int k = 1; k < pieces; ++k) cuts.push_back(1 + static_cast<int>(rng.below(static_cast<uint64_t>(n - 1))));
      cuts.push_back(n);
      std::sort(cuts.begin(), cuts.end());
      cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
      std::vector<OrderRun> runs;
      for (size_t k = 0; k + 1 < cuts.size(); ++k) runs.push_back({cuts[k], cuts[k + 1] - 1, false});
      std::vector<OrderRun> moved = runs;
      for (size_t k = moved.size() - 1; k > 1; --k) std::swap(moved[k], moved[1 + rng.below(k)]);
      for (size_t k = 1; k < moved.size(); ++k) moved[k].reversed = rng.bernoulli(0.5);
      const double delta = runs_energy_j(conn, order, moved, true) - runs_energy_j(conn, order, runs, true);
      const double lower = runs_energy_j(conn, order, moved, false) - runs_energy_j(conn, order, runs, true);
      const std::vector<int> after = apply_runs(order, moved);
      const double truth = order_energy_j(conn, after) - order_energy_j(conn, order);
      ASSERT_NEAR(delta, truth, 1e-9) << "seed " << seed << " trial " << trial;
      ASSERT_LE(lower, truth + 1e-9);
    }
  }
}

// The multi-drone route search prices candidate routes as runs of two routes laid end to end (RunPricer):
// whole energies must equal order_energy_j of the rearranged order, runs dropped, repeated or reversed.
TEST(PlanningTour, RunPricerGivesWholeEnergiesOfRearrangements) {
  const EnergyModel model;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Grid g = random_grid(6, 7, 5.0, 0.2, seed, {0, 0});
    Connections conn(g, model);
    if (g.free_count() < 3) continue;  // the start walled in
    Rng rng = RngStreams(seed).derive("test/run-pricer");
    const std::vector<int> order = shuffled_free_cells(g, rng);
    const RunPricer pricer(conn, order);
    const int n = static_cast<int>(order.size());
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<OrderRun> runs{{0, 0, false}};  // the start, then 1..4 pieces of the rest, then the start again
      const int pieces = 1 + static_cast<int>(rng.below(4));
      for (int k = 0; k < pieces; ++k) {
        const int b = 1 + static_cast<int>(rng.below(static_cast<uint64_t>(n - 1)));
        const int e = b + static_cast<int>(rng.below(static_cast<uint64_t>(std::min(n - b, 9))));
        runs.push_back({b, e, rng.bernoulli(0.5)});
      }
      runs.push_back({0, 0, false});
      std::vector<int> after = apply_runs(order, runs);
      if (std::adjacent_find(after.begin(), after.end()) != after.end()) continue;  // a cell twice in a row
      ASSERT_NEAR(pricer.energy_j(runs.data(), static_cast<int>(runs.size())), order_energy_j(conn, after), 1e-9)
          << "seed " << seed << " trial " << trial;
    }
  }
}

TEST(PlanningTour, WalkMetricsAgreeWithTheOrderEnergy) {
  const Grid g = stadium_grid();
  const EnergyModel model;
  Connections conn(g, model);
  Rng rng = RngStreams(3).derive("test/tour");
  const std::vector<int> order = shuffled_free_cells(g, rng);
  const std::vector<int> walk = expand_walk(conn, order);
  const PathMetrics m = walk_metrics(g, model, walk, g.free_count());
  EXPECT_NEAR(m.energy_j, order_energy_j(conn, order), 1e-9);
  EXPECT_EQ(m.cells_covered, g.free_count());
  EXPECT_NEAR(m.energy_j, model.a_j_per_m * m.length_m + model.b_j_per_deg * m.turning_deg, 1e-9);
  // a straight row: no turns, (cols - 1) cells of length
  Grid open(1, 5, 10.0);
  Connections c2(open, model);
  const PathMetrics row = walk_metrics(open, model, expand_walk(c2, {0, 1, 2, 3, 4}), 5);
  EXPECT_EQ(row.turns, 0);
  EXPECT_DOUBLE_EQ(row.length_m, 40.0);
  // there and back along the row: one U-turn
  const PathMetrics back = walk_metrics(open, model, expand_walk(c2, {0, 4, 0}), 5);
  EXPECT_EQ(back.turns, 1);
  EXPECT_DOUBLE_EQ(back.turning_deg, 180.0);
  EXPECT_DOUBLE_EQ(back.length_m, 80.0);
}

TEST(PlanningTour, ConnectionsGoAroundObstaclesAndAreSymmetric) {
  Grid g(3, 5, 10.0);
  for (int r = 0; r < 2; ++r) g.block({r, 2});
  Connections conn(g, EnergyModel{});
  const std::vector<int> there = conn.cells(g.index({0, 0}), g.index({0, 4}));
  std::vector<int> back = conn.cells(g.index({0, 4}), g.index({0, 0}));
  std::reverse(back.begin(), back.end());
  EXPECT_EQ(there, back);
  for (int c : there) EXPECT_TRUE(g.is_free(c));
  EXPECT_EQ(conn.leave_dir(g.index({0, 4}), g.index({0, 0})), (conn.arrive_dir(g.index({0, 0}), g.index({0, 4})) + 4) % 8);
  EXPECT_GE(conn.get(g.index({0, 0}), g.index({0, 4})).energy_j,
            conn.energy_lower_bound(g.index({0, 0}), g.index({0, 4})));
}

}  // namespace
}  // namespace skyweave::planning

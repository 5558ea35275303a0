// LKH-D against the exact optimum of the same model (every visiting order of the free cells from the start, the
// obstacle-aware connections, turns at visited cells) on small grids with obstacles, found by exhaustive dynamic
// programming over (cells visited, last cell, arriving direction) - Held and Karp's recursion (J. SIAM 10, 1962)
// with the heading added because a turn depends on three consecutive cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "skyweave/planning/instances.hpp"
#include "skyweave/planning/planner.hpp"
#include "skyweave/planning/tour.hpp"

namespace skyweave::planning {
namespace {

// The exact optimum of every subset of the cells besides the start at once: optimum[mask] over the cells
// `others[i]` whose bit i is set (Held-Karp's table holds every subset's best path).
std::vector<double> subset_optima_j(Connections& conn, int start, bool ret) {
  const Grid& g = conn.grid();
  std::vector<int> others;
  for (int c : g.free_cells())
    if (c != start) others.push_back(c);
  const int m = static_cast<int>(others.size());
  const double b = conn.model().b_j_per_deg;
  // pairwise tables over [start, others...]
  std::vector<int> node{start};
  node.insert(node.end(), others.begin(), others.end());
  const int n = m + 1;
  std::vector<double> cost(static_cast<size_t>(n * n));
  std::vector<int> leave(cost.size()), arrive(cost.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) {
        const size_t k = static_cast<size_t>(i * n + j);
        cost[k] = conn.get(node[static_cast<size_t>(i)], node[static_cast<size_t>(j)]).energy_j;
        leave[k] = conn.leave_dir(node[static_cast<size_t>(i)], node[static_cast<size_t>(j)]);
        arrive[k] = conn.arrive_dir(node[static_cast<size_t>(i)], node[static_cast<size_t>(j)]);
      }
  const double inf = std::numeric_limits<double>::infinity();
  const size_t full = (size_t{1} << m);
  // dp[(mask * m + last) * 8 + dir]: cheapest start -> ... -> others[last] visiting mask, arriving in dir
  std::vector<double> dp(full * static_cast<size_t>(m) * 8, inf);
  const auto at = [&](size_t mask, int last, int dir) -> double& {
    return dp[(mask * static_cast<size_t>(m) + static_cast<size_t>(last)) * 8 + static_cast<size_t>(dir)];
  };
  for (int j = 0; j < m; ++j) {
    const size_t k = static_cast<size_t>(j + 1);
    at(size_t{1} << j, j, arrive[k]) = std::min(at(size_t{1} << j, j, arrive[k]), cost[k]);
  }
  for (size_t mask = 1; mask < full; ++mask)
    for (int last = 0; last < m; ++last) {
      if (!(mask >> last & 1)) continue;
      for (int dir = 0; dir < 8; ++dir) {
        const double here = at(mask, last, dir);
        if (here == inf) continue;
        for (int j = 0; j < m; ++j) {
          if (mask >> j & 1) continue;
          const size_t k = static_cast<size_t>((last + 1) * n + j + 1);
          double& next = at(mask | size_t{1} << j, j, arrive[k]);
          next = std::min(next, here + cost[k] + b * deflection_deg(dir, leave[k]));
        }
      }
    }
  std::vector<double> optimum(full, inf);
  optimum[0] = 0.0;
  for (size_t mask = 1; mask < full; ++mask)
    for (int last = 0; last < m; ++last)
      for (int dir = 0; dir < 8; ++dir) {
        const double here = at(mask, last, dir);
        if (here == inf) continue;
        const size_t k = static_cast<size_t>((last + 1) * n);
        optimum[mask] = std::min(optimum[mask], ret ? here + cost[k] + b * deflection_deg(dir, leave[k]) : here);
      }
  return optimum;
}

double exact_optimum_j(Connections& conn, int start, bool ret) { return subset_optima_j(conn, start, ret).back(); }

// The exact min-max split among `drones` drones (UB-ANC Planner's problem, ICRA 2017): over every partition of the
// cells into non-empty shares, the smallest largest share optimum; dynamic programming over submasks.
double exact_min_max_j(const std::vector<double>& optimum, int drones) {
  std::vector<double> best = optimum;  // best[mask]: one drone
  for (int k = 2; k <= drones; ++k) {
    std::vector<double> next(optimum.size(), std::numeric_limits<double>::infinity());
    for (size_t mask = 1; mask < optimum.size(); ++mask)
      for (size_t share = mask; share > 0; share = (share - 1) & mask)  // this drone's share of mask
        if (share != mask) next[mask] = std::min(next[mask], std::max(optimum[share], best[mask ^ share]));
    best = std::move(next);
  }
  return best.back();
}

TEST(PlannerOptimum, LkhdIsWithinTwoPercentOfTheExactOptimumOnSmallGrids) {
  int instances = 0;
  double worst = 0.0;
  for (uint64_t seed = 1; instances < 24; ++seed) {
    const int rows = 3 + static_cast<int>(seed % 3), cols = 3 + static_cast<int>((seed / 3) % 4);  // up to 5 x 6
    const Cell start{static_cast<int>(seed % rows), static_cast<int>((seed * 5) % cols)};
    const Grid g = random_grid(rows, cols, 10.0, rows * cols > 20 ? 0.45 : 0.2, seed, start);
    if (g.free_count() < 6 || g.free_count() > 15) continue;
    ++instances;
    for (bool ret : {true, false}) {
      Connections conn(g, EnergyModel{});
      const double optimum = exact_optimum_j(conn, g.index(start), ret);
      PlanOptions o;
      o.return_to_start = ret;
      const Plan p = plan_path(g, g.index(start), o);
      EXPECT_GE(p.metrics.energy_j, optimum - 1e-9) << "seed " << seed;  // the optimum really is a lower bound
      EXPECT_LE(p.metrics.energy_j, 1.02 * optimum)
          << "seed " << seed << " " << rows << "x" << cols << " free " << g.free_count() << (ret ? " return" : " open");
      worst = std::max(worst, p.metrics.energy_j / optimum - 1.0);
    }
  }
  std::printf("%d instances x {return, open}: LKH-D worst gap to optimum %.3f %%\n", instances, 100.0 * worst);
}

// plan_drones against the exact min-max optimum of the same model on small grids with obstacles (9-13 cells
// besides the start), 2 and 3 drones returning to the start.
TEST(PlannerOptimum, DroneSplitIsWithinFivePercentOfTheExactMinMaxOnSmallGrids) {
  int instances = 0;
  double worst = 0.0;
  for (uint64_t seed = 1; instances < 6; ++seed) {
    const int rows = 3 + static_cast<int>(seed % 2), cols = 4 + static_cast<int>((seed / 2) % 2);
    const Cell start{0, cols - 1};
    const Grid g = random_grid(rows, cols, 10.0, 0.15, seed, start);
    if (g.free_count() < 10 || g.free_count() > 14) continue;
    ++instances;
    Connections conn(g, EnergyModel{});
    const std::vector<double> optimum = subset_optima_j(conn, g.index(start), true);
    for (int drones = 2; drones <= 3; ++drones) {
      const double exact = exact_min_max_j(optimum, drones);
      PlanOptions o;
      o.seed = seed;
      double largest = 0.0;
      for (const Plan& p : plan_drones(g, g.index(start), drones, o)) largest = std::max(largest, p.metrics.energy_j);
      EXPECT_GE(largest, exact - 1e-9) << "seed " << seed;  // the exact split really is a lower bound
      EXPECT_LE(largest, 1.05 * exact) << "seed " << seed << " " << rows << "x" << cols << " free "
                                       << g.free_count() << " drones " << drones;
      worst = std::max(worst, largest / exact - 1.0);
    }
  }
  std::printf("%d instances x {2, 3} drones: plan_drones worst gap to the exact min-max %.3f %%\n", instances,
              100.0 * worst);
}

}  // namespace
}  // namespace skyweave::planning

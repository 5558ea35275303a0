#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "skyweave/core/settings.hpp"
#include "skyweave/planning/instances.hpp"
#include "skyweave/planning/planner.hpp"

namespace skyweave::planning {
namespace {

constexpr Algorithm kAll[] = {Algorithm::Dls, Algorithm::Lkhd, Algorithm::Boustrophedon};

// every free cell in the walk, consecutive walk cells allowed neighbours (no step over or past an obstacle)
void expect_valid(const Grid& g, const Plan& p, int start, bool ret, const std::string& what) {
  ASSERT_FALSE(p.walk.empty()) << what;
  EXPECT_EQ(p.walk.front(), start) << what;
  if (ret) {
    EXPECT_EQ(p.walk.back(), start) << what;
  }
  for (size_t i = 0; i + 1 < p.walk.size(); ++i) {
    bool neighbour = false;
    for (int d = 0; d < kDirCount; ++d) neighbour |= g.step(p.walk[i], d) == p.walk[i + 1];
    ASSERT_TRUE(neighbour) << what << ": step " << g.describe(p.walk[i]) << " -> " << g.describe(p.walk[i + 1]);
  }
  const std::set<int> seen(p.walk.begin(), p.walk.end());
  for (int c : g.free_cells()) EXPECT_TRUE(seen.count(c)) << what << ": " << g.describe(c) << " not covered";
  EXPECT_EQ(p.metrics.cells_covered, g.free_count()) << what;
}

TEST(Planner, EveryAlgorithmCoversEveryFreeCellWithoutCrossingObstacles) {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const int rows = 3 + static_cast<int>(seed % 6), cols = 4 + static_cast<int>((seed * 7) % 9);
    const Cell start{static_cast<int>(seed % 3), 0};
    const Grid g = random_grid(rows, cols, 10.0, 0.2, seed, start);
    for (Algorithm a : kAll)
      for (bool ret : {true, false}) {
        PlanOptions o;
        o.algorithm = a;
        o.return_to_start = ret;
        o.lkhd.restarts = 1;
        o.lkhd.kicks_per_cell = 0;
        o.lkhd.min_kicks = 0;
        const Plan p = plan_path(g, g.index(start), o);
        expect_valid(g, p, g.index(start), ret,
                     std::string(to_string(a)) + " seed " + std::to_string(seed) + (ret ? " return" : " open"));
      }
  }
}

TEST(Planner, SameSeedSamePlanOtherSeedMayDiffer) {
  const Grid g = random_grid(9, 11, 10.0, 0.15, 5, {0, 0});
  PlanOptions o;
  o.lkhd.restarts = 4;
  const Plan a = plan_path(g, 0, o), b = plan_path(g, 0, o);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.metrics.energy_j, b.metrics.energy_j);
  o.algorithm = Algorithm::Dls;
  EXPECT_EQ(plan_path(g, 0, o).order, plan_path(g, 0, o).order);
}

TEST(Planner, BadStartsAndEnclosedCellsAreConfigErrors) {
  Grid g(3, 3, 10.0);
  g.block({1, 1});
  PlanOptions o;
  EXPECT_THROW(plan_path(g, g.index({1, 1}), o), ConfigError);
  EXPECT_THROW(plan_path(g, 42, o), ConfigError);
  Grid walled(3, 3, 10.0);
  walled.block({0, 1});
  walled.block({1, 1});
  walled.block({1, 0});
  try {
    plan_path(walled, 0, o);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be reached"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_algorithm("lkh", "--algorithm"), ConfigError);
}

// The paper's case (IJMAV 2019, Table 3): LKH-D needs about 22 % less energy than DLS in emulation.
TEST(Planner, StadiumLkhdBeatsDlsByTwentyPercentAndMatchesTheBestOfTwentySeeds) {
  const Grid g = stadium_grid();
  const int start = g.index(kStadiumStart);
  PlanOptions o;
  o.algorithm = Algorithm::Dls;
  const Plan dls = plan_path(g, start, o);
  o.algorithm = Algorithm::Lkhd;
  const Plan lkhd = plan_path(g, start, o);
  expect_valid(g, dls, start, true, "dls");
  expect_valid(g, lkhd, start, true, "lkhd");
  EXPECT_LE(lkhd.metrics.energy_j, 0.80 * dls.metrics.energy_j)
      << "lkhd " << lkhd.metrics.energy_j << " dls " << dls.metrics.energy_j;
  double best = lkhd.metrics.energy_j;
  o.lkhd.restarts = 1;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    o.seed = seed * 1000 + 7;
    best = std::min(best, plan_path(g, start, o).metrics.energy_j);
  }
  EXPECT_LE(lkhd.metrics.energy_j, 1.01 * best) << "lkhd " << lkhd.metrics.energy_j << " best " << best;
  std::printf("stadium: dls %.3f J (%d turns), lkhd %.3f J (%d turns), best of 20 seeds %.3f J\n",
              dls.metrics.energy_j, dls.metrics.turns, lkhd.metrics.energy_j, lkhd.metrics.turns, best);
}

// Checks a K-drone split: every free cell besides the start in exactly one share, every walk from the start (and
// back there when returning) made of allowed steps. Returns the largest share's energy.
double expect_valid_split(const Grid& g, int start, const std::vector<Plan>& plans, bool ret, const std::string& what) {
  std::vector<int> owner(static_cast<size_t>(g.size()), 0);
  double largest = 0.0;
  for (const Plan& p : plans) {
    for (int c : std::set<int>(p.order.begin(), p.order.end()))
      if (c != start) ++owner[static_cast<size_t>(c)];
    for (size_t i = 0; i + 1 < p.walk.size(); ++i) EXPECT_NE(g.direction(p.walk[i], p.walk[i + 1]), kNoDir) << what;
    EXPECT_EQ(p.walk.front(), start) << what;
    if (ret) {
      EXPECT_EQ(p.walk.back(), start) << what;
    }
    largest = std::max(largest, p.metrics.energy_j);
  }
  for (int c : g.free_cells())
    if (c != start) {
      EXPECT_EQ(owner[static_cast<size_t>(c)], 1) << what << ": " << g.describe(c);
    }
  return largest;
}

// The largest drone's energy over a third of the single-drone plan's, for a valid split.
double three_drone_excess(const Grid& g, int start) {
  PlanOptions o;
  const Plan single = plan_path(g, start, o);
  const std::vector<Plan> plans = plan_drones(g, start, 3, o);
  EXPECT_EQ(plans.size(), 3u);
  const double largest = expect_valid_split(g, start, plans, true, "3 drones");
  std::printf("3 drones: largest %.3f J, single / 3 = %.3f J\n", largest, single.metrics.energy_j / 3.0);
  return largest / (single.metrics.energy_j / 3.0) - 1.0;
}

// Issue 13's target: the largest drone's predicted energy within 15 % of a third of the single-drone plan's.
// Measured 47.021 J against 43.491 J (+8.1 %) with seed 1; the split of the single plan alone gave +24.6 %.
TEST(Planner, ThreeDronesShareTheStadiumOnceEachAndWithinFifteenPercentOfAThird) {
  const Grid g = stadium_grid();
  EXPECT_LE(three_drone_excess(g, g.index(kStadiumStart)), 0.15);
}

// On random grids with obstacles, K = 2..3 drones, with and without return: every free cell in exactly one
// share, every walk made of allowed steps from the start, and the same seed gives the same split.
TEST(Planner, DroneSplitsCoverEveryCellOnceOnRandomGrids) {
  for (uint64_t seed = 1; seed <= 2; ++seed) {
    const Grid g = random_grid(4 + static_cast<int>(seed % 3), 5 + static_cast<int>(seed % 4), 10.0, 0.15, seed, {0, 0});
    for (int drones = 2; drones <= 3 && drones < g.free_count(); ++drones)
      for (bool ret : {true, false}) {
        PlanOptions o;
        o.return_to_start = ret;
        o.seed = seed;
        o.lkhd.restarts = 1;
        o.lkhd.min_kicks = 20;
        const std::vector<Plan> plans = plan_drones(g, 0, drones, o);
        const std::string what = "seed " + std::to_string(seed) + " drones " + std::to_string(drones) +
                                 (ret ? " return" : " open");
        ASSERT_EQ(plans.size(), static_cast<size_t>(drones)) << what;
        expect_valid_split(g, 0, plans, ret, what);
        if (seed == 1 && drones == 3 && ret) {
          const std::vector<Plan> again = plan_drones(g, 0, drones, o);
          for (size_t k = 0; k < plans.size(); ++k) EXPECT_EQ(again[k].order, plans[k].order) << what;
        }
      }
  }
}

}  // namespace
}  // namespace skyweave::planning

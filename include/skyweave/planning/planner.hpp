#pragma once
// Coverage planning (issue 13): a visiting order of every free cell from a start cell, by one of three
// algorithms, optionally returning to the start; and the split of the cells among several drones.
// Deterministic: the same grid, options and seed give the same plan.
#include <cstdint>
#include <string>
#include <vector>

#include "skyweave/planning/connections.hpp"
#include "skyweave/planning/metrics.hpp"

namespace skyweave::planning {

enum class Algorithm { Dls, Lkhd, Boustrophedon };
/// "dls" | "lkhd" | "boustrophedon"; ConfigError naming `field` otherwise.
Algorithm parse_algorithm(const std::string& text, const std::string& field);
const char* to_string(Algorithm a);

struct DlsOptions {
  int depth = 5;  // look-ahead depth in steps (Barrientos et al., J. Field Robotics 28(5), 2011)
};

struct LkhdOptions {
  int restarts = 3;            // independent starts; restart r draws from stream "planning/lkhd" index r
  int kicks_per_cell = 1;      // double-bridge kicks per restart, per cell, after the first local optimum...
  int min_kicks = 200;         // ...but at least this many (small areas are cheap to search thoroughly)
  int extra_candidates = 8;    // non-adjacent cells (nearest first) besides the 8 neighbours in each cell's candidate list
};

struct PlanOptions {
  Algorithm algorithm = Algorithm::Lkhd;
  bool return_to_start = true;
  uint64_t seed = 1;
  EnergyModel model;
  DlsOptions dls;
  LkhdOptions lkhd;
};

struct Plan {
  std::vector<int> order;    // every cell of the share once, order[0] = start (and the start again last on return)
  std::vector<int> walk;     // the order with connections expanded
  PathMetrics metrics;
};

/// Plans a path over `cells` (a subset of the grid's free cells that includes `start`; all of them when empty).
/// ConfigError when the start is not a free cell or some cell cannot be reached from it.
Plan plan_path(const Grid& grid, int start, const PlanOptions& options, std::vector<int> cells = {});

/// The three algorithms on a shared connection cache; each returns the order (start first, start again last when
/// returning). `cells` includes `start`.
std::vector<int> plan_dls(Connections& conn, int start, const std::vector<int>& cells, bool return_to_start,
                          const DlsOptions& options);
std::vector<int> plan_boustrophedon(Connections& conn, int start, const std::vector<int>& cells, bool return_to_start);
std::vector<int> plan_lkhd(Connections& conn, int start, const std::vector<int>& cells, bool return_to_start,
                           const LkhdOptions& options, uint64_t seed);
/// LKH-D's local search and kicks (options.restarts unused) from a given order: start first, start again last when
/// returning, every other cell once. Never returns a costlier order than it was given.
std::vector<int> improve_lkhd(Connections& conn, std::vector<int> order, bool return_to_start,
                              const LkhdOptions& options, uint64_t seed);

/// The multi-drone problem of UB-ANC Planner (Modares et al., ICRA 2017): split the free cells among `drones`
/// drones, all starting at `start`, so that the largest per-drone energy is small, then plan each drone's path.
std::vector<Plan> plan_drones(const Grid& grid, int start, int drones, const PlanOptions& options);

}  // namespace skyweave::planning

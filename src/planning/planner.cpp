#include "skyweave/planning/planner.hpp"

#include <algorithm>

#include "skyweave/core/assert.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::planning {

Algorithm parse_algorithm(const std::string& text, const std::string& field) {
  if (text == "dls") return Algorithm::Dls;
  if (text == "lkhd") return Algorithm::Lkhd;
  if (text == "boustrophedon") return Algorithm::Boustrophedon;
  throw ConfigError(field + ": unknown algorithm '" + text + "'; expected one of: dls, lkhd, boustrophedon");
}

const char* to_string(Algorithm a) {
  switch (a) {
    case Algorithm::Dls: return "dls";
    case Algorithm::Lkhd: return "lkhd";
    case Algorithm::Boustrophedon: return "boustrophedon";
  }
  return "?";
}

std::vector<int> plan_order(Connections& conn, int start, const std::vector<int>& cells, const PlanOptions& o) {
  switch (o.algorithm) {
    case Algorithm::Dls: return plan_dls(conn, start, cells, o.return_to_start, o.dls);
    case Algorithm::Lkhd: return plan_lkhd(conn, start, cells, o.return_to_start, o.lkhd, o.seed);
    case Algorithm::Boustrophedon: return plan_boustrophedon(conn, start, cells, o.return_to_start);
  }
  return {};
}

Plan plan_path(const Grid& grid, int start, const PlanOptions& options, std::vector<int> cells) {
  if (start < 0 || start >= grid.size() || !grid.is_free(start))
    throw ConfigError("start cell " + (start < 0 || start >= grid.size() ? std::string("outside the grid")
                                                                          : grid.describe(start) + " is an obstacle"));
  if (cells.empty()) cells = grid.free_cells();
  SKYWEAVE_ASSERT(std::find(cells.begin(), cells.end(), start) != cells.end(), "the share must hold the start");
  const std::vector<uint8_t> reach = reachable_from(grid, start);
  for (int c : cells)
    if (!reach[static_cast<size_t>(c)])
      throw ConfigError("free cell " + grid.describe(c) + " cannot be reached from the start " +
                        grid.describe(start) + " (obstacles enclose it)");
  Connections conn(grid, options.model);
  Plan plan;
  plan.order = plan_order(conn, start, cells, options);
  plan.walk = expand_walk(conn, plan.order);
  plan.metrics = walk_metrics(grid, options.model, plan.walk, static_cast<int>(cells.size()));
  return plan;
}

}  // namespace skyweave::planning

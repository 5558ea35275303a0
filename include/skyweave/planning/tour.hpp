#pragma once
// A visiting order of cells and its energy: sum over consecutive cells of the connection's energy, plus b times
// the deflection angle at every interior visited cell (between the arriving and the leaving step). The first cell
// is the start; there is no turn at either end (take-off and landing).
#include <vector>

#include "skyweave/planning/connections.hpp"

namespace skyweave::planning {

/// A contiguous piece [begin, end] of an order, flown forwards or backwards; a move rearranges an order's runs.
struct OrderRun {
  int begin = 0;
  int end = 0;
  bool reversed = false;
};

double order_energy_j(Connections& conn, const std::vector<int>& order);

/// The energy of the junctions of `runs` laid end to end: the connections between runs, the turns at each run's
/// two end cells, and everything inside runs of at most four cells; the rest of a run's inside is left out, since
/// no rearrangement of runs changes it. The difference between two arrangements of the same runs is therefore the
/// exact change of order_energy_j. With `exact` false, connections not yet computed count their lower bound and
/// their turns zero, so the result is a lower bound (a cheap test that a move cannot improve).
double runs_energy_j(Connections& conn, const std::vector<int>& order, const OrderRun* runs, int count, bool exact);
inline double runs_energy_j(Connections& conn, const std::vector<int>& order, const std::vector<OrderRun>& runs,
                            bool exact) {
  return runs_energy_j(conn, order, runs.data(), static_cast<int>(runs.size()), exact);
}

/// The order with its runs laid end to end.
std::vector<int> apply_runs(const std::vector<int>& order, const std::vector<OrderRun>& runs);

}  // namespace skyweave::planning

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

/// Whole energies of arrangements of one order's runs (any run flown either way round, a run may repeat): the
/// junctions by runs_energy_j plus the insides it leaves out, from prefix sums over the order; O(runs) a price.
/// order_energy_j(conn, apply_runs(order, runs)) is what it returns.
class RunPricer {
 public:
  RunPricer(Connections& conn, std::vector<int> order);
  const std::vector<int>& order() const { return order_; }
  double energy_j(const OrderRun* runs, int count) const;

 private:
  Connections& conn_;
  std::vector<int> order_;
  std::vector<double> edge_prefix_;  // edge_prefix_[k]: connections k' -> k' + 1 for k' < k
  std::vector<double> turn_prefix_;  // turn_prefix_[k]: turns at positions 1 <= k' < k (neighbours k' - 1, k' + 1)
};

/// The order with its runs laid end to end.
std::vector<int> apply_runs(const std::vector<int>& order, const std::vector<OrderRun>& runs);

}  // namespace skyweave::planning

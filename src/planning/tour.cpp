#include "skyweave/planning/tour.hpp"

#include "skyweave/core/assert.hpp"

namespace skyweave::planning {
namespace {

constexpr int kGap = -1;  // stands for the untouched inside of a long run

// Neighbouring cells (the common case) are priced without the cache: one step, no intermediate turn.
int direct_dir(const Grid& grid, int from, int to) { return grid.direction(from, to); }

int arrive(Connections& conn, int from, int to) {
  const int d = direct_dir(conn.grid(), from, to);
  return d != kNoDir ? d : conn.arrive_dir(from, to);
}

int leave(Connections& conn, int from, int to) {
  const int d = direct_dir(conn.grid(), from, to);
  return d != kNoDir ? d : conn.leave_dir(from, to);
}

bool known(Connections& conn, int a, int b) {
  return direct_dir(conn.grid(), a, b) != kNoDir || conn.cached(a, b);
}

double turn_j(Connections& conn, int prev, int at, int next, bool exact) {
  if (!exact && (!known(conn, prev, at) || !known(conn, at, next))) return 0.0;
  return conn.model().b_j_per_deg * deflection_deg(arrive(conn, prev, at), leave(conn, at, next));
}

double edge_j(Connections& conn, int a, int b, bool exact) {
  const int d = direct_dir(conn.grid(), a, b);
  if (d != kNoDir) return conn.model().a_j_per_m * conn.grid().step_m(d);
  if (!exact && !conn.cached(a, b)) return conn.energy_lower_bound(a, b);
  return conn.get(a, b).energy_j;
}

}  // namespace

double order_energy_j(Connections& conn, const std::vector<int>& order) {
  double e = 0.0;
  for (size_t i = 0; i + 1 < order.size(); ++i) e += conn.get(order[i], order[i + 1]).energy_j;
  for (size_t i = 1; i + 1 < order.size(); ++i) e += turn_j(conn, order[i - 1], order[i], order[i + 1], true);
  return e;
}

double runs_energy_j(Connections& conn, const std::vector<int>& order, const OrderRun* runs, int count, bool exact) {
  int cells[64];
  int n = 0;
  for (int i = 0; i < count; ++i) {
    const OrderRun& r = runs[i];
    const int len = r.end - r.begin + 1;
    SKYWEAVE_ASSERT(len >= 1 && n + 5 <= 64, "bad run");
    const auto at = [&](int k) { return order[static_cast<size_t>(r.reversed ? r.end - k : r.begin + k)]; };
    if (len <= 4) {
      for (int k = 0; k < len; ++k) cells[n++] = at(k);
    } else {
      cells[n++] = at(0);
      cells[n++] = at(1);
      cells[n++] = kGap;
      cells[n++] = at(len - 2);
      cells[n++] = at(len - 1);
    }
  }
  double e = 0.0;
  for (int i = 0; i + 1 < n; ++i)
    if (cells[i] != kGap && cells[i + 1] != kGap) e += edge_j(conn, cells[i], cells[i + 1], exact);
  for (int i = 1; i + 1 < n; ++i)
    if (cells[i - 1] != kGap && cells[i] != kGap && cells[i + 1] != kGap)
      e += turn_j(conn, cells[i - 1], cells[i], cells[i + 1], exact);
  return e;
}

RunPricer::RunPricer(Connections& conn, std::vector<int> order)
    : conn_(conn), order_(std::move(order)), edge_prefix_(order_.size() + 1, 0.0), turn_prefix_(order_.size() + 1, 0.0) {
  const size_t n = order_.size();
  for (size_t k = 0; k < n; ++k) {
    const bool edge = k + 1 < n && order_[k] != order_[k + 1];
    const bool turn = k >= 1 && k + 1 < n && order_[k - 1] != order_[k] && order_[k] != order_[k + 1];
    edge_prefix_[k + 1] = edge_prefix_[k] + (edge ? edge_j(conn_, order_[k], order_[k + 1], true) : 0.0);
    turn_prefix_[k + 1] = turn_prefix_[k] + (turn ? turn_j(conn_, order_[k - 1], order_[k], order_[k + 1], true) : 0.0);
  }
}

double RunPricer::energy_j(const OrderRun* runs, int count) const {
  double e = runs_energy_j(conn_, order_, runs, count, true);
  for (int i = 0; i < count; ++i) {
    const auto b = static_cast<size_t>(runs[i].begin), end = static_cast<size_t>(runs[i].end);
    if (end - b + 1 <= 4) continue;
    // runs_energy_j leaves out the connections b + 1 -> ... -> end - 1 and the turns at b + 1 .. end - 1
    e += edge_prefix_[end - 1] - edge_prefix_[b + 1] + turn_prefix_[end] - turn_prefix_[b + 1];
  }
  return e;
}

std::vector<int> apply_runs(const std::vector<int>& order, const std::vector<OrderRun>& runs) {
  std::vector<int> out;
  out.reserve(order.size());
  for (const OrderRun& r : runs) {
    if (r.reversed)
      for (int k = r.end; k >= r.begin; --k) out.push_back(order[static_cast<size_t>(k)]);
    else
      for (int k = r.begin; k <= r.end; ++k) out.push_back(order[static_cast<size_t>(k)]);
  }
  return out;
}

}  // namespace skyweave::planning

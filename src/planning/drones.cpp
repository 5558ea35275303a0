// The multi-drone split of UB-ANC Planner (Modares, Ghanei, Mastronarde, Dantu, "UB-ANC Planner: energy efficient
// coverage path planning with multiple drones", ICRA 2017): minimise the largest energy any drone needs. Here the
// cells are split along a visiting order into K contiguous pieces, each flown from the common start (and back
// when the plan returns); the split points minimise the largest piece's energy exactly (dynamic programming over
// split points), then each piece is planned again by the chosen algorithm. The orders tried: the single-drone
// plan both ways round, the open-path plan, the boustrophedon sweep, and bearing sectors around the start; the
// split with the smallest largest energy after re-planning is kept, and its shares are then balanced by moving
// boundary cells from the most expensive drone to a neighbouring share (Balancer below). (The ICRA paper's split
// is an integer program; this is a heuristic.)
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "skyweave/core/assert.hpp"
#include "skyweave/planning/planner.hpp"
#include "skyweave/planning/tour.hpp"

namespace skyweave::planning {
namespace {

double turn_j(Connections& conn, int a, int b, int c) {
  return order_energy_j(conn, {a, b, c}) - conn.get(a, b).energy_j - conn.get(b, c).energy_j;
}

// Energy of [start, order[i..j], start when returning] for 1 <= i <= j, from prefix sums of the order's inside.
class PieceEnergy {
 public:
  PieceEnergy(Connections& conn, const std::vector<int>& order, bool ret) : conn_(conn), order_(order), ret_(ret) {
    const size_t n = order.size();
    edge_prefix_.assign(n, 0.0);  // edge_prefix_[k] = edges order[1..k]
    turn_prefix_.assign(n, 0.0);  // turn_prefix_[k] = turns at order[2..k] (each with both neighbours inside)
    for (size_t k = 2; k < n; ++k) {
      edge_prefix_[k] = edge_prefix_[k - 1] + conn.get(order[k - 1], order[k]).energy_j;
      turn_prefix_[k] = turn_prefix_[k - 1] + (k + 1 < n ? turn_j(conn, order[k - 1], order[k], order[k + 1]) : 0.0);
    }
  }

  double operator()(int i, int j) {
    const auto at = [&](int k) { return order_[static_cast<size_t>(k)]; };
    const int s = at(0);
    double e = conn_.get(s, at(i)).energy_j + edge_prefix_[static_cast<size_t>(j)] - edge_prefix_[static_cast<size_t>(i)];
    if (j - 1 > i) e += turn_prefix_[static_cast<size_t>(j - 1)] - turn_prefix_[static_cast<size_t>(i)];
    if (j > i) e += turn_j(conn_, s, at(i), at(i + 1));
    if (ret_) {
      e += conn_.get(at(j), s).energy_j + turn_j(conn_, j > i ? at(j - 1) : s, at(j), s);
    }
    return e;
  }

 private:
  Connections& conn_;
  const std::vector<int>& order_;
  bool ret_;
  std::vector<double> edge_prefix_, turn_prefix_;
};

// Split points of n cells (1..n) into `drones` contiguous pieces minimising the largest piece_cost(i, j) (cells
// i..j, 1-based), by dynamic programming: best[k][j] = the smallest largest cost of k pieces covering 1..j.
// Returns the first cell of each piece.
template <typename Cost>
std::vector<int> min_max_cuts(int n, int drones, Cost&& piece_cost) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> best(static_cast<size_t>(drones + 1), std::vector<double>(static_cast<size_t>(n + 1), inf));
  std::vector<std::vector<int>> cut(best.size(), std::vector<int>(static_cast<size_t>(n + 1), 0));
  best[0][0] = 0.0;
  for (int k = 1; k <= drones; ++k)
    for (int j = k; j <= n; ++j) {
      if (k == drones && j != n) continue;
      for (int i = k; i <= j; ++i) {
        const double prev = best[static_cast<size_t>(k - 1)][static_cast<size_t>(i - 1)];
        double& here = best[static_cast<size_t>(k)][static_cast<size_t>(j)];
        if (prev == inf || prev >= here) continue;
        const double v = std::max(prev, piece_cost(i, j));
        if (v < here) {
          here = v;
          cut[static_cast<size_t>(k)][static_cast<size_t>(j)] = i;
        }
      }
    }
  std::vector<int> firsts(static_cast<size_t>(drones));
  for (int k = drones, j = n; k >= 1; --k) {
    firsts[static_cast<size_t>(k - 1)] = cut[static_cast<size_t>(k)][static_cast<size_t>(j)];
    j = firsts[static_cast<size_t>(k - 1)] - 1;
  }
  return firsts;
}

// The pieces order[firsts[k]..firsts[k+1]-1] (order[0] is the start and belongs to none).
std::vector<std::vector<int>> pieces_of(const std::vector<int>& order, const std::vector<int>& firsts) {
  std::vector<std::vector<int>> pieces;
  for (size_t k = 0; k < firsts.size(); ++k) {
    const int end = k + 1 < firsts.size() ? firsts[k + 1] : static_cast<int>(order.size());
    pieces.emplace_back(order.begin() + firsts[k], order.begin() + end);
  }
  return pieces;
}

// Pieces of a visiting order (order[0] = start), priced as flown in that order.
std::vector<std::vector<int>> split(Connections& conn, const std::vector<int>& order, int drones, bool ret) {
  PieceEnergy piece(conn, order, ret);
  return pieces_of(order, min_max_cuts(static_cast<int>(order.size()) - 1, drones, piece));
}

constexpr size_t kMaxSectorCells = 300;

// Sectors around the start: the cells by bearing from the start (then distance), cut into K contiguous sectors
// so that the largest sector's boustrophedon energy is smallest. A sector holds the cells near the start on its
// way out, so a drone flies little that it does not cover.
std::vector<std::vector<int>> sector_split(Connections& conn, int start, const std::vector<int>& all, int drones,
                                           bool ret) {
  const Grid& g = conn.grid();
  const Cell s = g.cell(start);
  std::vector<std::tuple<double, double, int>> by_bearing;
  for (int c : all) {
    if (c == start) continue;
    const Cell rc = g.cell(c);
    const double north = s.row - rc.row, east = rc.col - s.col;
    by_bearing.emplace_back(std::atan2(east, north), std::hypot(north, east), c);
  }
  std::sort(by_bearing.begin(), by_bearing.end());
  // the widest empty gap of bearings is where the circle is cut open
  size_t cut_at = 0;
  double widest = -1.0;
  for (size_t i = 0; i < by_bearing.size(); ++i) {
    const double here = std::get<0>(by_bearing[i]);
    const double before = i == 0 ? std::get<0>(by_bearing.back()) - 2 * M_PI : std::get<0>(by_bearing[i - 1]);
    if (here - before > widest) {
      widest = here - before;
      cut_at = i;
    }
  }
  std::rotate(by_bearing.begin(), by_bearing.begin() + static_cast<long>(cut_at), by_bearing.end());
  std::vector<int> order{start};
  for (const auto& t : by_bearing) order.push_back(std::get<2>(t));
  const auto piece_energy = [&](int i, int j) {  // cells order[i..j], priced by their boustrophedon plan
    std::vector<int> cells{start};
    cells.insert(cells.end(), order.begin() + i, order.begin() + j + 1);
    return order_energy_j(conn, plan_boustrophedon(conn, start, cells, ret));
  };
  return pieces_of(order, min_max_cuts(static_cast<int>(order.size()) - 1, drones, piece_energy));
}

// Min-max balancing by boundary-cell transfers (UB-ANC Planner, ICRA 2017, balances the drones' energies; this is
// a local search in that spirit): while the most expensive drone can give one of its cells to a neighbouring
// drone's share so that both re-planned shares cost less than it did, give the cell that lowers the larger of the
// two most. Shares are priced by a quick plan (LKH-D's local search from the boustrophedon order, no kicks), which
// tracks the full plan closely at a fraction of its time.
class Balancer {
 public:
  Balancer(Connections& conn, int start, bool ret, const PlanOptions& options)
      : conn_(conn), start_(start), ret_(ret), quick_(options.lkhd), seed_(options.seed) {
    quick_.restarts = 1;
    quick_.kicks_per_cell = 0;
    quick_.min_kicks = 0;
  }

  double price(const std::vector<int>& share) {  // share holds the start first
    if (share.size() <= 1) return 0.0;
    return order_energy_j(conn_, plan_lkhd(conn_, start_, share, ret_, quick_, seed_));
  }

  /// Improves `shares` (each without the start) in place.
  void balance(std::vector<std::vector<int>>& shares, int max_moves) {
    const Grid& g = conn_.grid();
    std::vector<int> owner(static_cast<size_t>(g.size()), -1);
    for (size_t k = 0; k < shares.size(); ++k)
      for (int c : shares[k]) owner[static_cast<size_t>(c)] = static_cast<int>(k);
    std::vector<double> energy;
    for (const auto& s : shares) energy.push_back(price(with_start(s)));
    for (int move = 0; move < max_moves; ++move) {
      const size_t worst = static_cast<size_t>(std::max_element(energy.begin(), energy.end()) - energy.begin());
      if (shares[worst].size() <= 1) return;
      double best = energy[worst] * (1.0 - 1e-9);
      int best_cell = -1, best_to = -1;
      double best_from_e = 0, best_to_e = 0;
      for (int c : shares[worst]) {
        std::vector<int> tried;  // each neighbouring share once per cell
        for (int d = 0; d < kDirCount; ++d) {
          const int n = g.step(c, d);
          const int to = n < 0 ? -1 : owner[static_cast<size_t>(n)];
          if (to < 0 || static_cast<size_t>(to) == worst || std::count(tried.begin(), tried.end(), to)) continue;
          tried.push_back(to);
          const double to_e = price(with_start(shares[static_cast<size_t>(to)], c));
          if (to_e >= best) continue;
          const double from_e = price(with_start(without(shares[worst], c)));
          if (std::max(from_e, to_e) < best) {
            best = std::max(from_e, to_e);
            best_cell = c;
            best_to = to;
            best_from_e = from_e;
            best_to_e = to_e;
          }
        }
      }
      if (best_cell < 0) return;
      shares[worst] = without(shares[worst], best_cell);
      shares[static_cast<size_t>(best_to)].push_back(best_cell);
      owner[static_cast<size_t>(best_cell)] = best_to;
      energy[worst] = best_from_e;
      energy[static_cast<size_t>(best_to)] = best_to_e;
    }
  }

 private:
  std::vector<int> with_start(const std::vector<int>& share, int extra = -1) const {
    std::vector<int> cells{start_};
    cells.insert(cells.end(), share.begin(), share.end());
    if (extra >= 0) cells.push_back(extra);
    std::sort(cells.begin() + 1, cells.end());  // the same share prices the same whatever its history
    return cells;
  }
  static std::vector<int> without(const std::vector<int>& share, int cell) {
    std::vector<int> out;
    for (int c : share)
      if (c != cell) out.push_back(c);
    return out;
  }

  Connections& conn_;
  int start_;
  bool ret_;
  LkhdOptions quick_;
  uint64_t seed_;
};

constexpr int kMaxBalanceMoves = 200;

// Each share (the start added in front) planned with the full options; `largest` gets the largest plan's energy.
std::vector<Plan> plan_shares(const Grid& grid, int start, const PlanOptions& options,
                              std::vector<std::vector<int>> shares, double& largest) {
  std::vector<Plan> plans;
  largest = 0.0;
  for (auto& share : shares) {
    share.insert(share.begin(), start);
    plans.push_back(plan_path(grid, start, options, share));
    largest = std::max(largest, plans.back().metrics.energy_j);
  }
  return plans;
}

}  // namespace

std::vector<Plan> plan_drones(const Grid& grid, int start, int drones, const PlanOptions& options) {
  SKYWEAVE_ASSERT(drones >= 1, "at least one drone");
  const Plan single = plan_path(grid, start, options);
  if (drones == 1) return {single};
  const std::vector<int> all = grid.free_cells();
  SKYWEAVE_ASSERT(static_cast<int>(all.size()) - 1 >= drones, "fewer cells than drones (checked by the caller)");
  Connections conn(grid, options.model);
  // candidate splits: along the single-drone plan (both ways round), the open-path plan and the boustrophedon
  // sweep, and into sectors
  PlanOptions open_path = options;
  open_path.return_to_start = false;
  std::vector<int> reversed = single.order;
  if (reversed.size() > all.size()) reversed.pop_back();
  std::reverse(reversed.begin() + 1, reversed.end());
  std::vector<std::vector<std::vector<int>>> splits;
  for (auto order : {single.order, reversed, plan_path(grid, start, open_path).order,
                     plan_boustrophedon(conn, start, all, false)}) {
    if (order.size() > all.size()) order.pop_back();
    splits.push_back(split(conn, order, drones, options.return_to_start));
  }
  // sectors price O(cells^2) pieces by a plan each: only on small areas
  if (all.size() <= kMaxSectorCells) splits.push_back(sector_split(conn, start, all, drones, options.return_to_start));
  std::vector<Plan> best;
  double best_max = std::numeric_limits<double>::infinity();
  for (auto& pieces : splits) {
    double largest = 0.0;
    std::vector<Plan> plans = plan_shares(grid, start, options, std::move(pieces), largest);
    if (largest < best_max) {
      best_max = largest;
      best = std::move(plans);
    }
  }
  // then balance the best split's shares by boundary transfers and plan them again; keep that when it is better
  std::vector<std::vector<int>> shares;
  for (const Plan& p : best) {
    std::vector<int> share;
    for (int c : p.order)
      if (c != start && std::find(share.begin(), share.end(), c) == share.end()) share.push_back(c);
    shares.push_back(share);
  }
  Balancer(conn, start, options.return_to_start, options).balance(shares, kMaxBalanceMoves);
  double balanced_max = 0.0;
  std::vector<Plan> balanced = plan_shares(grid, start, options, std::move(shares), balanced_max);
  return balanced_max < best_max ? balanced : best;
}

}  // namespace skyweave::planning

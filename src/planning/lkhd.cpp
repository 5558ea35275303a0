// LKH-D: Lin-Kernighan-style local search over the visiting order with turn-aware costs (the UB-ANC Emulator
// paper, IJMAV 2019, section "Minimum energy path planning": Lin-Kernighan extended with turning costs; Lin and
// Kernighan, Operations Research 21, 1973; Helsgaun's LKH, EJOR 126, 2000). A turn depends on three consecutive
// cells, so the cost is not a sum over edges; but reversing a segment keeps every interior deflection angle, so a
// move changes only the connections and turns at the cells it touches, and its gain is evaluated there (tour.hpp).
// Moves: 2-opt (segment reversal) and Or-opt (a segment of 1..3 cells moved elsewhere, either way round), each
// creating a connection from a cell to one of its candidates (its 8 neighbours and the nearest other cells), with
// don't-look bits; a lower bound rejects most moves before a long connection is computed. Restart 0 starts from
// the boustrophedon order, restart r > 0 from a randomised nearest-neighbour order drawn from stream
// ("planning/lkhd", r); each local optimum is then perturbed by double-bridge kicks (a 4-opt move LK cannot undo
// by itself), keeping the better order. The best of all restarts wins.
#include <algorithm>
#include <deque>

#include "skyweave/core/assert.hpp"
#include "skyweave/core/rng.hpp"
#include "skyweave/planning/planner.hpp"
#include "skyweave/planning/tour.hpp"

namespace skyweave::planning {
namespace {

constexpr double kEps = 1e-9;

std::vector<std::vector<int>> candidate_lists(const Grid& grid, const std::vector<int>& cells, int extra) {
  std::vector<uint8_t> member(static_cast<size_t>(grid.size()), 0);
  for (int c : cells) member[static_cast<size_t>(c)] = 1;
  std::vector<std::vector<int>> out(static_cast<size_t>(grid.size()));
  for (int c : cells) {
    auto& list = out[static_cast<size_t>(c)];
    for (int d = 0; d < kDirCount; ++d) {
      const int n = grid.step(c, d);
      if (n >= 0 && member[static_cast<size_t>(n)]) list.push_back(n);
    }
    std::vector<std::pair<double, int>> far;
    const Cell rc = grid.cell(c);
    for (int radius = 2; radius <= 4 && static_cast<int>(far.size()) < extra; ++radius) {
      for (int r = rc.row - radius; r <= rc.row + radius; ++r)
        for (int k = rc.col - radius; k <= rc.col + radius; ++k) {
          const Cell o{r, k};
          if (!grid.inside(o) || std::max(std::abs(r - rc.row), std::abs(k - rc.col)) != radius) continue;
          const int oi = grid.index(o);
          if (member[static_cast<size_t>(oi)] && std::find(list.begin(), list.end(), oi) == list.end())
            far.emplace_back(grid.distance_m(c, oi), oi);
        }
    }
    std::sort(far.begin(), far.end());
    for (size_t i = 0; i < far.size() && static_cast<int>(i) < extra; ++i) list.push_back(far[i].second);
  }
  return out;
}

class LocalSearch {
 public:
  LocalSearch(Connections& conn, const std::vector<std::vector<int>>& candidates, bool fixed_end)
      : conn_(conn), candidates_(candidates), fixed_end_(fixed_end), pos_(static_cast<size_t>(conn.grid().size()), -1),
        queued_(pos_.size(), 0) {}

  void set_order(std::vector<int> order) {
    order_ = std::move(order);
    reindex();
    energy_ = order_energy_j(conn_, order_);
  }
  const std::vector<int>& order() const { return order_; }
  double energy() const { return energy_; }

  /// Improves until no candidate move at an active cell gains; activates every cell first when `all`.
  void optimise(bool all) {
    if (all)
      for (size_t i = 1; i < order_.size(); ++i) activate(order_[i]);
    while (!queue_.empty()) {
      const int cell = queue_.front();
      queue_.pop_front();
      queued_[static_cast<size_t>(cell)] = 0;
      if (improve_at(pos_[static_cast<size_t>(cell)])) activate(cell);
    }
  }

  /// A double-bridge kick: segments B and C of A B C D swapped, lengths up to `max_len` from a random cell.
  void kick(Rng& rng) {
    const int lo = 1, hi = last_movable();
    const int span = hi - lo + 1;
    if (span < 4) return;
    const int max_len = std::max(1, std::min(8, span / 3));
    const int i = lo + static_cast<int>(rng.below(static_cast<uint64_t>(span - 1)));
    const int j = std::min(hi, i + 1 + static_cast<int>(rng.below(static_cast<uint64_t>(max_len))));
    const int k = std::min(hi + 1, j + 1 + static_cast<int>(rng.below(static_cast<uint64_t>(max_len))));
    if (!(i < j && j < k)) return;
    const int n = static_cast<int>(order_.size());
    std::vector<OrderRun> runs{{0, i - 1, false}, {j, k - 1, false}, {i, j - 1, false}};
    if (k <= n - 1) runs.push_back({k, n - 1, false});
    apply(runs);
  }

 private:
  int last_movable() const { return static_cast<int>(order_.size()) - (fixed_end_ ? 2 : 1); }

  void activate(int cell) {
    if (cell == order_.front() && pos_[static_cast<size_t>(cell)] == 0) return;
    if (!queued_[static_cast<size_t>(cell)]) {
      queued_[static_cast<size_t>(cell)] = 1;
      queue_.push_back(cell);
    }
  }

  void reindex() {
    const size_t n = order_.size();
    for (size_t i = 0; i < n; ++i) pos_[static_cast<size_t>(order_[i])] = static_cast<int>(i);
    if (fixed_end_) pos_[static_cast<size_t>(order_.front())] = 0;  // the start, not its copy at the end
    edge_j_.assign(n, 0.0);
    turn_j_.assign(n, 0.0);
    for (size_t i = 0; i + 1 < n; ++i) {
      const int k = static_cast<int>(i);
      edge_j_[i] = runs_energy_j(conn_, order_, {{k, k + 1, false}}, true);
      if (i >= 1)
        turn_j_[i] = runs_energy_j(conn_, order_, {{k - 1, k + 1, false}}, true) - edge_j_[i - 1] - edge_j_[i];
    }
  }

  /// A lower bound on the change `runs` makes, from the stored energies at the cuts: every cut loses its
  /// connection and the turns at its two cells; every new junction gains at least its connection's lower bound.
  double quick_bound(const OrderRun* runs, int count) const {
    double removed = 0.0, added = 0.0;
    for (int i = 0; i < count; ++i)
      if (const OrderRun& r = runs[i]; r.end + 1 < static_cast<int>(order_.size())) {
        removed += edge_j_[static_cast<size_t>(r.end)] + turn_j_[static_cast<size_t>(r.end)] +
                   turn_j_[static_cast<size_t>(r.end + 1)];
      }
    for (int k = 0; k + 1 < count; ++k) {
      const OrderRun &a = runs[k], &b = runs[k + 1];
      const int from = order_[static_cast<size_t>(a.reversed ? a.begin : a.end)];
      const int to = order_[static_cast<size_t>(b.reversed ? b.end : b.begin)];
      const int d = conn_.grid().direction(from, to);
      added += d != kNoDir ? conn_.model().a_j_per_m * conn_.grid().step_m(d) : conn_.energy_lower_bound(from, to);
    }
    return added - removed;
  }

  void apply(std::vector<OrderRun> runs) {
    const double before = runs_energy_j(conn_, order_, sorted(runs), true);
    energy_ += runs_energy_j(conn_, order_, runs, true) - before;
    std::vector<int> touched;
    for (const OrderRun& r : runs) {
      touched.push_back(order_[static_cast<size_t>(r.begin)]);
      touched.push_back(order_[static_cast<size_t>(r.end)]);
    }
    order_ = apply_runs(order_, runs);
    reindex();
    for (int c : touched) activate(c);
  }

  static std::vector<OrderRun> sorted(std::vector<OrderRun> runs) {
    for (auto& r : runs) r.reversed = false;
    std::sort(runs.begin(), runs.end(), [](const OrderRun& a, const OrderRun& b) { return a.begin < b.begin; });
    return runs;
  }

  /// Applies `list` (empty runs dropped) if it lowers the energy.
  bool try_runs(std::initializer_list<OrderRun> list) {
    OrderRun runs[5], old[5];
    int n = 0;
    for (const OrderRun& r : list)
      if (r.begin <= r.end) runs[n++] = r;
    if (quick_bound(runs, n) > -kEps) return false;
    for (int i = 0; i < n; ++i) old[i] = {runs[i].begin, runs[i].end, false};
    std::sort(old, old + n, [](const OrderRun& a, const OrderRun& b) { return a.begin < b.begin; });
    const double before = runs_energy_j(conn_, order_, old, n, true);
    if (runs_energy_j(conn_, order_, runs, n, false) - before > -kEps) return false;
    if (runs_energy_j(conn_, order_, runs, n, true) - before > -kEps) return false;
    apply(std::vector<OrderRun>(runs, runs + n));
    return true;
  }

  bool improve_at(int p) {
    const int lo = 1, hi = last_movable(), end = static_cast<int>(order_.size()) - 1;
    if (p < lo || p > hi) return false;
    const int cell = order_[static_cast<size_t>(p)];
    for (int c : candidates_[static_cast<size_t>(cell)]) {
      const int q = pos_[static_cast<size_t>(c)];
      if (q < 0 || q == p) continue;
      // 2-opt: make `cell` and `c` consecutive by reversing the cells between them
      if (q > p + 1 && q <= hi && try_runs({{0, p, false}, {p + 1, q, true}, {q + 1, end, false}})) return true;
      if (q > p + 1 && q - 1 <= hi && try_runs({{0, p - 1, false}, {p, q - 1, true}, {q, end, false}})) return true;
      if (q < p - 1 && q + 1 >= lo && try_runs({{0, q, false}, {q + 1, p, true}, {p + 1, end, false}})) return true;
      if (q < p - 1 && q >= lo && try_runs({{0, q - 1, false}, {q, p - 1, true}, {p, end, false}})) return true;
      // Or-opt: a segment of 1..3 cells ending or starting at p, put beside c, either way round
      for (int len = 1; len <= 3; ++len)
        for (int anchor = 0; anchor < 2; ++anchor) {
          const int i = anchor == 0 ? p : p - len + 1, j = i + len - 1;
          if (i < lo || j > hi || (q >= i && q <= j)) continue;
          for (int k : {q - 1, q}) {
            if (k < 0 || k > hi || (k >= i - 1 && k <= j)) continue;
            for (bool rev : {false, true}) {
              if (k < i - 1 &&
                  try_runs({{0, k, false}, {i, j, rev}, {k + 1, i - 1, false}, {j + 1, end, false}}))
                return true;
              if (k > j && try_runs({{0, i - 1, false}, {j + 1, k, false}, {i, j, rev}, {k + 1, end, false}}))
                return true;
            }
          }
        }
    }
    return false;
  }

  Connections& conn_;
  const std::vector<std::vector<int>>& candidates_;
  bool fixed_end_;
  std::vector<int> order_;
  std::vector<int> pos_;
  std::vector<uint8_t> queued_;
  std::deque<int> queue_;
  std::vector<double> edge_j_;  // energy of the connection from position i to i + 1
  std::vector<double> turn_j_;  // energy of the turn at position i
  double energy_ = 0.0;
};

// Nearest-neighbour order with random ties: from the current cell, breadth-first over allowed steps to the first
// ring that holds unvisited cells of the share, one of which is drawn.
std::vector<int> random_nearest_order(const Grid& grid, int start, const std::vector<int>& cells, Rng& rng) {
  std::vector<uint8_t> open(static_cast<size_t>(grid.size()), 0);
  for (int c : cells) open[static_cast<size_t>(c)] = 1;
  open[static_cast<size_t>(start)] = 0;
  std::vector<int> order{start};
  std::vector<int> seen(static_cast<size_t>(grid.size()), -1);
  int stamp = 0;
  while (order.size() < cells.size()) {
    ++stamp;
    std::vector<int> ring{order.back()}, found;
    seen[static_cast<size_t>(order.back())] = stamp;
    while (found.empty() && !ring.empty()) {
      std::vector<int> next;
      for (int c : ring)
        for (int d = 0; d < kDirCount; ++d) {
          const int n = grid.step(c, d);
          if (n < 0 || seen[static_cast<size_t>(n)] == stamp) continue;
          seen[static_cast<size_t>(n)] = stamp;
          next.push_back(n);
          if (open[static_cast<size_t>(n)]) found.push_back(n);
        }
      ring = std::move(next);
    }
    SKYWEAVE_ASSERT(!found.empty(), "share cell unreachable from the start");
    const int pick = found[static_cast<size_t>(rng.below(found.size()))];
    open[static_cast<size_t>(pick)] = 0;
    order.push_back(pick);
  }
  return order;
}

}  // namespace

namespace {

// One restart: the local optimum from `initial`, then kicks, each kept when the order gets cheaper.
std::vector<int> descend_and_kick(LocalSearch& search, std::vector<int> initial, long kicks, Rng& rng,
                                  double& energy) {
  search.set_order(std::move(initial));
  search.optimise(true);
  std::vector<int> local = search.order();
  double local_energy = search.energy();
  for (long k = 0; k < kicks; ++k) {
    search.kick(rng);
    search.optimise(false);
    if (search.energy() < local_energy - kEps) {
      local = search.order();
      local_energy = search.energy();
    } else {
      search.set_order(local);
    }
  }
  energy = local_energy;
  return local;
}

long kick_count(const LkhdOptions& options, size_t cells) {
  return std::max(static_cast<long>(options.min_kicks),
                  static_cast<long>(options.kicks_per_cell) * static_cast<long>(cells));
}

}  // namespace

std::vector<int> plan_lkhd(Connections& conn, int start, const std::vector<int>& cells, bool return_to_start,
                           const LkhdOptions& options, uint64_t seed) {
  SKYWEAVE_ASSERT(options.restarts >= 1, "LKH-D needs at least one restart");
  if (cells.size() <= 2) return plan_boustrophedon(conn, start, cells, return_to_start);
  const auto candidates = candidate_lists(conn.grid(), cells, options.extra_candidates);
  const RngStreams streams(seed);
  LocalSearch search(conn, candidates, return_to_start);
  std::vector<int> best;
  double best_energy = 0.0;
  for (int r = 0; r < options.restarts; ++r) {
    Rng rng = streams.derive("planning/lkhd", static_cast<uint64_t>(r));
    std::vector<int> initial = r == 0 ? plan_boustrophedon(conn, start, cells, false)
                                      : random_nearest_order(conn.grid(), start, cells, rng);
    if (r == 0) initial.resize(cells.size());  // drop a return leg; added below
    if (return_to_start) initial.push_back(start);
    double local_energy = 0.0;
    std::vector<int> local = descend_and_kick(search, std::move(initial), kick_count(options, cells.size()), rng,
                                              local_energy);
    if (best.empty() || local_energy < best_energy - kEps) {
      best = std::move(local);
      best_energy = local_energy;
    }
  }
  return best;
}

std::vector<int> improve_lkhd(Connections& conn, std::vector<int> order, bool return_to_start,
                              const LkhdOptions& options, uint64_t seed) {
  const size_t cells = order.size() - (return_to_start ? 1 : 0);
  if (cells <= 2) return order;
  const std::vector<int> members(order.begin(), order.begin() + static_cast<long>(cells));
  const auto candidates = candidate_lists(conn.grid(), members, options.extra_candidates);
  LocalSearch search(conn, candidates, return_to_start);
  Rng rng = RngStreams(seed).derive("planning/lkhd-improve");
  double energy = 0.0;
  return descend_and_kick(search, std::move(order), kick_count(options, cells), rng, energy);
}

}  // namespace skyweave::planning

// The multi-drone split of UB-ANC Planner (Modares, Ghanei, Mastronarde, Dantu, "UB-ANC Planner: energy efficient
// coverage path planning with multiple drones", ICRA 2017): minimise the largest energy any drone needs, each drone
// flying from the common start (and back when the plan returns). Route first, cluster second, then improve (as for
// the min-max multiple TSP): a visiting order of all cells is cut into K contiguous pieces whose largest energy is
// exactly minimal (dynamic programming over the cut points), for three orders (the single-drone plan both ways
// round and the open-path plan); each cut is then improved by inter-route moves with every changed route
// re-optimised by LKH-D's local search (RouteSearch below), and the best routes are planned again with the chosen
// algorithm. (The ICRA paper's split is an integer program; this is a heuristic.)
#include <algorithm>
#include <limits>

#include "skyweave/core/assert.hpp"
#include "skyweave/core/rng.hpp"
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

constexpr double kEps = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Min-max with the sum as the tie-break: the order in which K routes' energies are compared.
bool better(double max_a, double sum_a, double max_b, double sum_b) {
  return max_a < max_b - kEps || (max_a < max_b + kEps && sum_a < sum_b - kEps);
}
double largest(const std::vector<double>& e) { return *std::max_element(e.begin(), e.end()); }
double total(const std::vector<double>& e) {
  double s = 0.0;
  for (double x : e) s += x;
  return s;
}

// K routes from the start: each one's cells without the start, in flying order, and its energy.
struct Routes {
  std::vector<std::vector<int>> inner;
  std::vector<double> energy;
  bool better_than(const Routes& o) const { return better(largest(energy), total(energy), largest(o.energy), total(o.energy)); }
};

// Min-max improvement of K routes from the start by inter-route moves, as in local search for the min-max
// multiple TSP and vehicle routing (Savelsbergh, ORSA J. Computing 4(2), 1992: relocate, exchange, 2-opt* (Potvin
// and Rousseau, J. Oper. Res. Soc. 46, 1995), cross-exchange (Taillard et al., Transportation Science 31, 1997)).
// Each move is priced on the routes' current orders; the best move that lowers the largest route energy (or,
// at an equal largest, the sum) is applied and the two routes it changes are re-optimised by LKH-D's local search
// from their new orders, which can only lower them further. A local optimum is then perturbed by a random segment
// relocation (iterated local search), and the best routes seen are kept.
class RouteSearch {
 public:
  RouteSearch(Connections& conn, int start, bool ret, const LkhdOptions& quick, uint64_t seed)
      : conn_(conn), start_(start), ret_(ret), quick_(quick), seed_(seed),
        where_(static_cast<size_t>(conn.grid().size()), -1) {}

  /// `inners`: each route's cells without the start, in flying order. Returns the best routes found.
  Routes run(std::vector<std::vector<int>> inners, int perturbations, Rng& rng) {
    inner_ = std::move(inners);
    energy_.assign(inner_.size(), 0.0);
    for (size_t r = 0; r < inner_.size(); ++r) reoptimise(r);
    descend();
    Routes best{inner_, energy_};
    for (int p = 0; p < perturbations; ++p) {
      perturb(rng);
      descend();
      if (Routes{inner_, energy_}.better_than(best)) {
        best = {inner_, energy_};
      } else {
        inner_ = best.inner;
        energy_ = best.energy;
      }
    }
    return best;
  }

 private:
  static constexpr int kMaxSegment = 3;  // cells relocated or exchanged at once (Or-opt / cross-exchange length)
  static constexpr int kMaxRuns = 6;
  static constexpr int kNearCells = 2;  // cells (Chebyshev distance) within which a move may join two cells

  std::vector<int> route(const std::vector<int>& inner) const {
    std::vector<int> r{start_};
    r.insert(r.end(), inner.begin(), inner.end());
    if (ret_) r.push_back(start_);
    return r;
  }

  void reoptimise(size_t r) {
    SKYWEAVE_ASSERT(!inner_[r].empty(), "every drone keeps a cell");
    const std::vector<int> order = improve_lkhd(conn_, route(inner_[r]), ret_, quick_, seed_);
    energy_[r] = order_energy_j(conn_, order);
    inner_[r].assign(order.begin() + 1, order.end() - (ret_ ? 1 : 0));
  }

  // A candidate route: the start, runs of the pair's combined order (see Pair), the start again when returning.
  struct Candidate {
    OrderRun runs[kMaxRuns];
    int count = 0;
    bool empty = true;  // no cell besides the start: not offered, every drone keeps a cell
    Candidate& add(int begin, int end, bool reversed = false) {
      if (begin <= end) {
        runs[count++] = {begin, end, reversed};
        empty = false;
      }
      return *this;
    }
  };

  // Routes a and b laid end to end after the start: combined order [start, a's cells, b's cells], so that any
  // rearrangement of their pieces is a list of runs priced in O(runs).
  struct Pair {
    size_t a, b;
    int a0, na, b0, nb;  // first positions and lengths of a's and b's cells in the combined order
    RunPricer pricer;
  };

  Pair pair(size_t a, size_t b) {
    std::vector<int> combined{start_};
    combined.insert(combined.end(), inner_[a].begin(), inner_[a].end());
    combined.insert(combined.end(), inner_[b].begin(), inner_[b].end());
    const int na = static_cast<int>(inner_[a].size()), nb = static_cast<int>(inner_[b].size());
    return {a, b, 1, na, 1 + na, nb, RunPricer(conn_, std::move(combined))};
  }

  double price(const Pair& p, const Candidate& c) const {
    OrderRun runs[kMaxRuns + 2];
    int n = 0;
    runs[n++] = {0, 0, false};
    for (int i = 0; i < c.count; ++i) runs[n++] = c.runs[i];
    if (ret_) runs[n++] = {0, 0, false};
    return p.pricer.energy_j(runs, n);
  }

  std::vector<int> cells(const Pair& p, const Candidate& c) const {
    return apply_runs(p.pricer.order(), std::vector<OrderRun>(c.runs, c.runs + c.count));
  }

  // The best move found so far in one descent step.
  struct Move {
    size_t a = 0, b = 0;
    std::vector<int> new_a, new_b;
    double max = 0.0, sum = 0.0;
    bool found = false;
  };

  // Routes p.a, p.b replaced by new_a, new_b: kept in `best` when that beats both it and the current routes.
  // `price_a` / `price_b`: the candidate's energy when already known (a relocation's giving route), else < 0.
  void offer(Move& best, const Pair& p, const Candidate& new_a, const Candidate& new_b, double price_a = -1.0,
             double price_b = -1.0) {
    if (new_a.empty || new_b.empty) return;
    // neither route may end above the pair's larger one, nor above the best move's largest
    const double bound = std::min(std::max(energy_[p.a], energy_[p.b]), best.found ? best.max : kInf) + kEps;
    const double ea = price_a >= 0.0 ? price_a : price(p, new_a);
    if (ea > bound) return;
    const double eb = price_b >= 0.0 ? price_b : price(p, new_b);
    if (eb > bound) return;
    double mx = std::max(ea, eb), sm = ea + eb;
    for (size_t r = 0; r < energy_.size(); ++r)
      if (r != p.a && r != p.b) {
        mx = std::max(mx, energy_[r]);
        sm += energy_[r];
      }
    if (!better(mx, sm, largest(energy_), total(energy_))) return;
    if (best.found && !better(mx, sm, best.max, best.sum)) return;
    best = {p.a, p.b, cells(p, new_a), cells(p, new_b), mx, sm, true};
  }

  // The combined positions in [lo, hi] of the cells near the cell at combined position x, in increasing order
  // (granular neighbourhoods, Toth and Vigo, INFORMS J. Computing 15(4), 2003: moves that join far-apart cells
  // are not worth pricing).
  std::vector<int> near(const Pair& p, int x, int lo, int hi) const {
    const Grid& g = conn_.grid();
    const Cell c = g.cell(p.pricer.order()[static_cast<size_t>(x)]);
    std::vector<int> out;
    for (int dr = -kNearCells; dr <= kNearCells; ++dr)
      for (int dc = -kNearCells; dc <= kNearCells; ++dc) {
        const Cell n{c.row + dr, c.col + dc};
        if (!g.inside(n)) continue;
        const int q = where_[static_cast<size_t>(g.index(n))];
        if (q >= lo && q <= hi) out.push_back(q);
      }
    std::sort(out.begin(), out.end());
    return out;
  }

  // Cut points k in [0, n] of a route at combined positions r0..r0+n-1 that put one of its cells near x or y
  // beside the cut (k = q - r0 and q - r0 + 1 for each such cell q), and both ends (beside the start).
  std::vector<int> cuts_near(const Pair& p, int x, int y, int r0, int n) const {
    std::vector<int> out{0, n};
    for (int z : {x, y})
      for (int q : near(p, z, r0, r0 + n - 1)) {
        out.push_back(q - r0);
        out.push_back(q - r0 + 1);
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // Relocate: a segment of one route (1..kMaxSegment cells) into the other beside a cell near one of its ends
  // (or beside the start), either way round.
  void relocations(Move& best, const Pair& p, bool a_gives) {
    const int f0 = a_gives ? p.a0 : p.b0, nf = a_gives ? p.na : p.nb;  // the giving route
    const int t0 = a_gives ? p.b0 : p.a0, nt = a_gives ? p.nb : p.na;  // the taking route
    for (int i = 0; i < nf; ++i)
      for (int len = 1; len <= kMaxSegment && i + len <= nf; ++len) {
        Candidate from;
        from.add(f0, f0 + i - 1).add(f0 + i + len, f0 + nf - 1);
        if (from.empty) continue;
        const double from_price = price(p, from);
        if (from_price > std::max(energy_[p.a], energy_[p.b]) + kEps) continue;
        const int first = f0 + i, last = f0 + i + len - 1;
        for (int at : cuts_near(p, first, last, t0, nt))
          for (bool rev : {false, true}) {
            if (rev && len == 1) continue;
            Candidate to;
            to.add(t0, t0 + at - 1).add(first, last, rev).add(t0 + at, t0 + nt - 1);
            if (a_gives)
              offer(best, p, from, to, from_price);
            else
              offer(best, p, to, from, -1.0, from_price);
          }
      }
  }

  // Cross-exchange: a segment of a and a segment of b (each 1..kMaxSegment cells, their first cells near each
  // other) trade places, either way round.
  void exchanges(Move& best, const Pair& p) {
    for (int i = 0; i < p.na; ++i)
      for (int q : near(p, p.a0 + i, p.b0, p.b0 + p.nb - 1)) {
        const int j = q - p.b0;
        for (int la = 1; la <= kMaxSegment && i + la <= p.na; ++la)
          for (int lb = 1; lb <= kMaxSegment && j + lb <= p.nb; ++lb)
            for (int rev = 0; rev < 4; ++rev) {
              if (((rev & 1) && lb == 1) || ((rev & 2) && la == 1)) continue;
              Candidate new_a, new_b;
              new_a.add(p.a0, p.a0 + i - 1).add(p.b0 + j, p.b0 + j + lb - 1, rev & 1).add(p.a0 + i + la, p.a0 + p.na - 1);
              new_b.add(p.b0, p.b0 + j - 1).add(p.a0 + i, p.a0 + i + la - 1, rev & 2).add(p.b0 + j + lb, p.b0 + p.nb - 1);
              offer(best, p, new_a, new_b);
            }
      }
  }

  // 2-opt*: the routes trade tails (a's head then b's tail, b's head then a's tail), or a's head joins b's head
  // flown backwards while a's tail flown backwards joins b's tail; b is cut beside cells near a's cut.
  void tail_swaps(Move& best, const Pair& p) {
    for (int i = 0; i <= p.na; ++i)
      for (int j : cuts_near(p, i == 0 ? 0 : p.a0 + i - 1, i == p.na ? 0 : p.a0 + i, p.b0, p.nb)) {
        Candidate a1, b1, a2, b2;
        a1.add(p.a0, p.a0 + i - 1).add(p.b0 + j, p.b0 + p.nb - 1);
        b1.add(p.b0, p.b0 + j - 1).add(p.a0 + i, p.a0 + p.na - 1);
        offer(best, p, a1, b1);
        a2.add(p.a0, p.a0 + i - 1).add(p.b0, p.b0 + j - 1, true);
        b2.add(p.a0 + i, p.a0 + p.na - 1, true).add(p.b0 + j, p.b0 + p.nb - 1);
        offer(best, p, a2, b2);
      }
  }

  void scan(Move& best, size_t a, size_t b) {
    const Pair p = pair(a, b);
    const std::vector<int>& combined = p.pricer.order();
    for (size_t k = 0; k < combined.size(); ++k) where_[static_cast<size_t>(combined[k])] = static_cast<int>(k);
    relocations(best, p, true);
    relocations(best, p, false);
    exchanges(best, p);
    tail_swaps(best, p);
    for (int c : combined) where_[static_cast<size_t>(c)] = -1;
  }

  // Applies the best improving move until there is none: the most expensive route's pairs first, the other pairs
  // (which can only lower the sum) when those have none.
  void descend() {
    for (;;) {
      const size_t worst = static_cast<size_t>(std::max_element(energy_.begin(), energy_.end()) - energy_.begin());
      Move best;
      for (size_t o = 0; o < inner_.size(); ++o)
        if (o != worst) scan(best, std::min(worst, o), std::max(worst, o));
      if (!best.found)
        for (size_t a = 0; a < inner_.size(); ++a)
          for (size_t b = a + 1; b < inner_.size(); ++b)
            if (a != worst && b != worst) scan(best, a, b);
      if (!best.found) return;
      inner_[best.a] = std::move(best.new_a);
      inner_[best.b] = std::move(best.new_b);
      reoptimise(best.a);
      reoptimise(best.b);
    }
  }

  // A random segment (1..2 kMaxSegment cells) of a random route moved to its cheapest place in another.
  void perturb(Rng& rng) {
    const size_t k = inner_.size();
    const size_t a = static_cast<size_t>(rng.below(k));
    const size_t b = (a + 1 + static_cast<size_t>(rng.below(k - 1))) % k;
    std::vector<int>& from = inner_[a];
    if (from.size() < 2) return;
    const size_t len = 1 + static_cast<size_t>(rng.below(std::min<size_t>(from.size() - 1, 2 * kMaxSegment)));
    const size_t i = static_cast<size_t>(rng.below(from.size() - len + 1));
    const std::vector<int> segment(from.begin() + static_cast<long>(i), from.begin() + static_cast<long>(i + len));
    from.erase(from.begin() + static_cast<long>(i), from.begin() + static_cast<long>(i + len));
    std::vector<int>& to = inner_[b];
    size_t at = 0;
    double cheapest = std::numeric_limits<double>::infinity();
    for (size_t pos = 0; pos <= to.size(); ++pos) {
      std::vector<int> tried = to;
      tried.insert(tried.begin() + static_cast<long>(pos), segment.begin(), segment.end());
      const double e = order_energy_j(conn_, route(tried));
      if (e < cheapest) {
        cheapest = e;
        at = pos;
      }
    }
    to.insert(to.begin() + static_cast<long>(at), segment.begin(), segment.end());
    reoptimise(a);
    reoptimise(b);
  }

  Connections& conn_;
  int start_;
  bool ret_;
  LkhdOptions quick_;
  uint64_t seed_;
  std::vector<int> where_;  // a cell's position in the combined order of the pair being scanned, else -1
  std::vector<std::vector<int>> inner_;
  std::vector<double> energy_;
};

// Random relocations per cut, each followed by a descent: 30 on areas of up to 150 cells, fewer (at least 3) in
// proportion on larger ones, whose descents cost more, so that larger areas stay tractable.
int perturbations_for(size_t cells) {
  constexpr size_t kFullEffortCells = 150;
  constexpr int kPerturbations = 30;
  if (cells <= kFullEffortCells) return kPerturbations;
  return std::max(3, static_cast<int>(kPerturbations * kFullEffortCells / cells));
}

// Each route planned again with the full options; with LKH-D, a route's own order is kept when that plan is no
// better (the route search has already optimised it).
std::vector<Plan> plan_routes(Connections& conn, int start, const PlanOptions& options, const Routes& routes) {
  std::vector<Plan> plans;
  for (size_t r = 0; r < routes.inner.size(); ++r) {
    std::vector<int> share{start};
    share.insert(share.end(), routes.inner[r].begin(), routes.inner[r].end());
    plans.push_back(plan_path(conn.grid(), start, options, share));
    if (options.algorithm != Algorithm::Lkhd || plans.back().metrics.energy_j <= routes.energy[r]) continue;
    Plan own;
    own.order = share;
    if (options.return_to_start) own.order.push_back(start);
    own.walk = expand_walk(conn, own.order);
    own.metrics = walk_metrics(conn.grid(), options.model, own.walk, static_cast<int>(share.size()));
    plans.back() = std::move(own);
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
  // cuts of three orders: the single-drone plan both ways round and the open-path plan
  PlanOptions open_path = options;
  open_path.return_to_start = false;
  open_path.lkhd.restarts = 1;  // a seed order only
  std::vector<int> reversed = single.order;
  if (reversed.size() > all.size()) reversed.pop_back();
  std::reverse(reversed.begin() + 1, reversed.end());
  std::vector<std::vector<std::vector<int>>> splits;
  for (auto order : {single.order, reversed, plan_path(grid, start, open_path).order}) {
    if (order.size() > all.size()) order.pop_back();
    splits.push_back(split(conn, order, drones, options.return_to_start));
  }
  // improve each cut by inter-route moves (a random stream per cut) and keep the best routes; a route is
  // re-optimised after a move by LKH-D's local search alone (no kicks), which keeps a move's price small
  LkhdOptions quick = options.lkhd;
  quick.kicks_per_cell = 0;
  quick.min_kicks = 0;
  RouteSearch search(conn, start, options.return_to_start, quick, options.seed);
  const RngStreams streams(options.seed);
  Routes best;
  for (size_t k = 0; k < splits.size(); ++k) {
    Rng rng = streams.derive("planning/drones", k);
    Routes routes = search.run(std::move(splits[k]), perturbations_for(all.size()), rng);
    if (best.inner.empty() || routes.better_than(best)) best = std::move(routes);
  }
  return plan_routes(conn, start, options, best);
}

}  // namespace skyweave::planning

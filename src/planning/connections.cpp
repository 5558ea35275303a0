#include "skyweave/planning/connections.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

#include "skyweave/core/assert.hpp"

namespace skyweave::planning {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
int opposite(int dir) { return dir == kNoDir ? kNoDir : (dir + 4) % kDirCount; }
double step_m(const Grid& g, int dir) { return g.step_m(dir); }

}  // namespace

Connections::Connections(const Grid& grid, const EnergyModel& model) : grid_(grid), model_(model) {
  if (grid.size() <= kDenseCells) dense_.assign(static_cast<size_t>(grid.size()) * static_cast<size_t>(grid.size()), -1);
}

uint64_t Connections::key(int a, int b) {
  const auto lo = static_cast<uint64_t>(std::min(a, b)), hi = static_cast<uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

const Connection* Connections::find(int a, int b) const {
  if (!dense_.empty()) {
    const int32_t i = dense_[static_cast<size_t>(std::min(a, b)) * static_cast<size_t>(grid_.size()) +
                             static_cast<size_t>(std::max(a, b))];
    return i < 0 ? nullptr : &store_[static_cast<size_t>(i)];
  }
  const auto it = sparse_.find(key(a, b));
  return it == sparse_.end() ? nullptr : &store_[static_cast<size_t>(it->second)];
}

bool Connections::cached(int a, int b) const { return find(a, b) != nullptr; }

const Connection& Connections::get(int a, int b) {
  SKYWEAVE_ASSERT(a != b, "connection of a cell to itself");
  if (const Connection* c = find(a, b)) return *c;
  store_.push_back(search(std::min(a, b), std::max(a, b)));
  const auto index = static_cast<int32_t>(store_.size() - 1);
  if (!dense_.empty())
    dense_[static_cast<size_t>(std::min(a, b)) * static_cast<size_t>(grid_.size()) + static_cast<size_t>(std::max(a, b))] = index;
  else
    sparse_.emplace(key(a, b), index);
  return store_.back();
}

int Connections::leave_dir(int from, int to) {
  const Connection& c = get(from, to);
  return from < to ? c.first_dir : opposite(c.last_dir);
}

int Connections::arrive_dir(int from, int to) {
  const Connection& c = get(from, to);
  return from < to ? c.last_dir : opposite(c.first_dir);
}

std::vector<int> Connections::cells(int from, int to) {
  std::vector<int> out = get(from, to).cells;
  if (from > to) std::reverse(out.begin(), out.end());
  return out;
}

double Connections::energy_lower_bound(int a, int b) const {
  const Cell ca = grid_.cell(a), cb = grid_.cell(b);
  const int dr = std::abs(ca.row - cb.row), dc = std::abs(ca.col - cb.col);
  const double octile_m = grid_.cell_m() * (std::max(dr, dc) - std::min(dr, dc) + kSqrt2 * std::min(dr, dc));
  return model_.a_j_per_m * octile_m;
}

// Dijkstra over states (cell, direction of the step that reached it); cost a * metres + b * deflection at each
// intermediate cell. Ties are broken by state number, so the path is deterministic.
Connection Connections::search(int from, int to) const {
  const int n = grid_.size();
  const auto state = [](int cell, int dir) { return cell * kDirCount + dir; };
  std::vector<double> best(static_cast<size_t>(n) * kDirCount, std::numeric_limits<double>::infinity());
  std::vector<int> parent(best.size(), -1);
  using Item = std::tuple<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (int d = 0; d < kDirCount; ++d) {
    const int next = grid_.step(from, d);
    if (next < 0) continue;
    const int s = state(next, d);
    best[static_cast<size_t>(s)] = model_.a_j_per_m * step_m(grid_, d);
    open.emplace(best[static_cast<size_t>(s)], s);
  }
  int goal = -1;
  while (!open.empty()) {
    const auto [cost, s] = open.top();
    open.pop();
    if (cost > best[static_cast<size_t>(s)]) continue;
    const int cell = s / kDirCount, dir = s % kDirCount;
    if (cell == to) {
      goal = s;
      break;
    }
    for (int d = 0; d < kDirCount; ++d) {
      const int next = grid_.step(cell, d);
      if (next < 0 || next == from) continue;
      const double c = cost + model_.a_j_per_m * step_m(grid_, d) + model_.b_j_per_deg * deflection_deg(dir, d);
      const int ns = state(next, d);
      if (c < best[static_cast<size_t>(ns)]) {
        best[static_cast<size_t>(ns)] = c;
        parent[static_cast<size_t>(ns)] = s;
        open.emplace(c, ns);
      }
    }
  }
  SKYWEAVE_ASSERT(goal >= 0, "connection to an unreachable cell (reachability is checked before planning)");
  std::vector<int> states;
  for (int s = goal; s >= 0; s = parent[static_cast<size_t>(s)]) states.push_back(s);
  std::reverse(states.begin(), states.end());
  Connection c;
  c.cells.push_back(from);
  int prev_dir = kNoDir;
  for (int s : states) {
    const int dir = s % kDirCount;
    c.cells.push_back(s / kDirCount);
    c.length_m += step_m(grid_, dir);
    const double turn = deflection_deg(prev_dir, dir);
    c.turning_deg += turn;
    c.turns += turn > 0.0 ? 1 : 0;
    prev_dir = dir;
  }
  c.first_dir = states.front() % kDirCount;
  c.last_dir = states.back() % kDirCount;
  c.energy_j = model_.energy_j(c.length_m, c.turning_deg);
  return c;
}

std::vector<uint8_t> reachable_from(const Grid& grid, int start) {
  std::vector<uint8_t> seen(static_cast<size_t>(grid.size()), 0);
  if (!grid.is_free(start)) return seen;
  const std::vector<int> label = wavefront(grid, start);
  for (size_t i = 0; i < seen.size(); ++i) seen[i] = label[i] >= 0 ? 1 : 0;
  return seen;
}

std::vector<int> wavefront(const Grid& grid, int goal) {
  std::vector<int> label(static_cast<size_t>(grid.size()), -1);
  std::deque<int> queue{goal};
  label[static_cast<size_t>(goal)] = 0;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (int d = 0; d < kDirCount; ++d) {
      const int n = grid.step(c, d);
      if (n >= 0 && label[static_cast<size_t>(n)] < 0) {
        label[static_cast<size_t>(n)] = label[static_cast<size_t>(c)] + 1;
        queue.push_back(n);
      }
    }
  }
  return label;
}

}  // namespace skyweave::planning

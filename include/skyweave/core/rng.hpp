#pragma once
// Deterministic random streams derived from the scenario seed by name (never from the environment):
// RngStreams(seed).derive("net/wifi", link) gives the same stream whatever else was created first.
// The generator is xoshiro256** seeded through splitmix64; distributions are our own so results do not
// depend on the standard library's implementation-defined ones.
#include <cstdint>
#include <string_view>

namespace skyweave {

class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller, no cached second value so the stream position is obvious).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  /// Uniform integer in [0, n).
  uint64_t below(uint64_t n);

 private:
  uint64_t s_[4];
};

class RngStreams {
 public:
  explicit RngStreams(uint64_t master_seed) : seed_(master_seed) {}
  uint64_t master_seed() const { return seed_; }
  /// A stream named by a path-like string and an optional index (e.g. MAV id).
  Rng derive(std::string_view name, uint64_t index = 0) const;
  /// A 64-bit seed for third-party generators (e.g. ns-3 run number), derived the same way.
  uint64_t derive_seed(std::string_view name, uint64_t index = 0) const;

 private:
  uint64_t seed_;
};

}  // namespace skyweave

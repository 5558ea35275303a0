#pragma once
// For the control tests that compare two forms of the same arithmetic bit for bit (SIMD lanes against scalar code,
// AVX copies against baseline copies, cpu_copy.hpp): the comparisons and a deterministic input generator.
#include <bit>
#include <cmath>
#include <cstdint>

namespace skyweave::autopilot::testing_bits {

inline bool same_bits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

inline bool same_bits(const double* a, const double* b, int n) {
  for (int i = 0; i < n; ++i) {
    if (!same_bits(a[i], b[i])) return false;
  }
  return true;
}

/// Bit for bit, except that a NaN only has to meet a NaN: where two NaNs meet in a commutative operation x86 returns
/// the first operand's, and each copy orders those operands as its register allocation suits it.
inline bool same_bits_or_both_nan(double a, double b) { return same_bits(a, b) || (std::isnan(a) && std::isnan(b)); }

/// Deterministic inputs (a 64-bit LCG; the values only need to cover the branches).
struct Lcg {
  uint64_t state = 0x853c49e6748fea9bULL;
  double uniform(double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

}  // namespace skyweave::autopilot::testing_bits

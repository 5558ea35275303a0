#pragma once
// Test helpers shared by the mavlink unit tests: fill a message's every field with non-zero values, compare two
// messages field by field through the message table, and hex formatting for readable failures.
#include <cstdint>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>

#include "skyweave/core/rng.hpp"
#include "skyweave/mavlink/messages.hpp"

namespace skyweave::mavlink::test {

template <class T>
T nonzero_sample(Rng& rng) {
  if constexpr (std::is_floating_point_v<T>) {
    double v = rng.uniform(-1000.0, 1000.0);
    if (v == 0.0) v = 1.0;
    return static_cast<T>(v);
  } else if constexpr (std::is_same_v<T, char>) {
    return static_cast<char>('A' + rng.below(26));
  } else {
    using U = std::make_unsigned_t<T>;
    // every byte non-zero, so a frame of such values is never truncated
    uint64_t bits = rng.next_u64();
    for (int i = 0; i < 8; ++i) {
      if (((bits >> (8 * i)) & 0xFF) == 0) bits |= uint64_t{0x5A} << (8 * i);
    }
    return static_cast<T>(static_cast<U>(bits));
  }
}

template <class T>
void fill_value(T& v, Rng& rng) {
  if constexpr (detail::WireShape<T>::count != 0) {
    for (auto& e : v) e = nonzero_sample<typename detail::WireShape<T>::Element>(rng);
  } else {
    v = nonzero_sample<T>(rng);
  }
}

/// Every field (extensions included) set to a random non-zero value.
template <class M>
M make_nonzero(Rng& rng) {
  M m{};
  std::apply([&](const auto&... f) { (fill_value(m.*(f.member), rng), ...); }, M::fields());
  return m;
}

/// Field-by-field equality through the table; floats compare exactly (round trips must be bit-exact).
template <class M>
bool same_fields(const M& a, const M& b, bool with_extensions = true) {
  bool same = true;
  std::apply([&](const auto&... f) { ((same = same && ((f.is_extension && !with_extensions) || a.*(f.member) == b.*(f.member))), ...); },
             M::fields());
  return same;
}

/// True if every extension field of m is zero/empty.
template <class M>
bool extensions_zero(const M& m) {
  bool zero = true;
  std::apply([&](const auto&... f) {
    ((zero = zero && (!f.is_extension || m.*(f.member) == std::remove_cvref_t<decltype(m.*(f.member))>{})), ...);
  }, M::fields());
  return zero;
}

inline std::string hex(std::span<const uint8_t> bytes) {
  static const char* kDigits = "0123456789abcdef";
  std::string s;
  for (uint8_t b : bytes) {
    if (!s.empty()) s += ' ';
    s += kDigits[b >> 4];
    s += kDigits[b & 15];
  }
  return s;
}

}  // namespace skyweave::mavlink::test

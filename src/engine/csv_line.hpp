#pragma once
// One CSV line built in a buffer and written with one fwrite: the recorder's rows without printf, whose parsing of
// the format string and locale-aware digit generation were 5-7 % of a swarm run's instructions (issue 12 profile).
// std::to_chars with a precision produces exactly printf's "%.Nf" text in the C locale (C++17 [charconv.to.chars]:
// "as if by printf"), so the files stay byte-identical; csv_line_test.cpp checks that against snprintf.
// libstdc++'s to_chars with a precision runs Ryu's general d2fixed (~490 instructions a number, 3-5 % of a swarm
// run); every recorded field is small enough for the exact integer path below, to_chars stays the fallback.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "skyweave/core/assert.hpp"

namespace skyweave::engine {

class CsvLine {
 public:
  /// `v` as printf("%.<precision>f", v) would print it.
  CsvLine& fixed(double v, int precision) {
    if (put_fixed_exact(v, precision)) return *this;
    return put(std::to_chars(end_, limit(), v, std::chars_format::fixed, precision));
  }
  CsvLine& integer(uint64_t v) { return put(std::to_chars(end_, limit(), v)); }
  CsvLine& text(std::string_view s) {
    SKYWEAVE_ASSERT(s.size() <= static_cast<size_t>(limit() - end_), "CSV line longer than its buffer");
    end_ = std::copy(s.begin(), s.end(), end_);
    return *this;
  }
  CsvLine& ch(char c) { return text(std::string_view(&c, 1)); }
  std::string_view view() const { return {buf_, static_cast<size_t>(end_ - buf_)}; }
  /// Appends the line to `out` (reusing its capacity) and starts a new one: rows formatted on worker threads.
  void move_to(std::string& out) {
    out.append(buf_, static_cast<size_t>(end_ - buf_));
    end_ = buf_;
  }
  /// Writes the line (the caller adds the '\n') and starts a new one.
  void write_to(std::FILE* f) {
    std::fwrite(buf_, 1, static_cast<size_t>(end_ - buf_), f);
    end_ = buf_;
  }

 private:
  CsvLine& put(std::to_chars_result r) {
    SKYWEAVE_ASSERT(r.ec == std::errc(), "CSV line longer than its buffer");
    end_ = r.ptr;
    return *this;
  }
  __extension__ using Uint128 = unsigned __int128;  // GCC/Clang's 128-bit integer (__extension__: -Wpedantic)
  static constexpr int kMaxExactPrecision = 9;
  static constexpr std::array<uint64_t, kMaxExactPrecision + 1> kPow10 = {
      1, 10, 100, 1'000, 10'000, 100'000, 1'000'000, 10'000'000, 100'000'000, 1'000'000'000};

  // printf's "%.Nf" of v when |v| < 2^53 and |v| * 10^N < 2^63: a finite double is exactly m * 2^-s (IEEE 754
  // binary64: 53-bit significand m; s >= 0 below 2^53), so v * 10^N = m * 10^N / 2^s is one 128-bit multiply and
  // shift, and the remainder decides the rounding exactly: round half to even, as glibc's printf and Ryu round the
  // exact binary value. Returns false (nothing written) outside that range, for NaN/inf and for N > 9.
  // the bound above for each N (2^53, or 9e18 / 10^N below it), worked out at compile time
  static constexpr std::array<double, kMaxExactPrecision + 1> kLimitAbs = [] {
    std::array<double, kMaxExactPrecision + 1> limits{};
    for (size_t n = 0; n < limits.size(); ++n)
      limits[n] = std::min(9007199254740992.0, 9.0e18 / static_cast<double>(kPow10[n]));
    return limits;
  }();
  // "00" "01" ... "99": the fraction's digits two at a time (half the divisions of one at a time)
  static constexpr std::array<char, 200> kDigitPairs = [] {
    std::array<char, 200> pairs{};
    for (size_t i = 0; i < 100; ++i) {
      pairs[2 * i] = static_cast<char>('0' + i / 10);
      pairs[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
    return pairs;
  }();

  bool put_fixed_exact(double v, int precision) {
    if (precision < 0 || precision > kMaxExactPrecision) return false;
    if (!(std::fabs(v) < kLimitAbs[static_cast<size_t>(precision)])) return false;
    SKYWEAVE_ASSERT(limit() - end_ >= 32, "CSV line longer than its buffer");  // sign, 19 digits, point, 9 digits
    const uint64_t bits = std::bit_cast<uint64_t>(v);
    const int biased_exponent = static_cast<int>((bits >> 52) & 0x7ff);
    uint64_t significand = bits & ((uint64_t{1} << 52) - 1);
    int shift = 1074;  // subnormal: m * 2^-1074
    if (biased_exponent != 0) {
      significand |= uint64_t{1} << 52;
      shift = 1075 - biased_exponent;
    }
    const Uint128 scaled = static_cast<Uint128>(significand) * kPow10[precision];  // < 2^83
    uint64_t q = 0;  // v * 10^N rounded; a shift of 128 or more leaves less than a half (scaled < 2^83)
    if (shift == 0) {
      q = static_cast<uint64_t>(scaled);
    } else if (shift < 128) {
      const Uint128 whole = scaled >> shift;
      const Uint128 rest = scaled - (whole << shift);
      const Uint128 half = static_cast<Uint128>(1) << (shift - 1);
      q = static_cast<uint64_t>(whole);
      if (rest > half || (rest == half && (q & 1) != 0)) ++q;
    }
    if ((bits >> 63) != 0) *end_++ = '-';  // printf keeps the sign of a negative value that rounds to zero
    end_ = std::to_chars(end_, limit(), q / kPow10[precision]).ptr;
    if (precision == 0) return true;
    *end_++ = '.';
    uint64_t fraction = q % kPow10[precision];
    char* digit = end_ + precision;  // filled from the last digit back
    int left = precision;
    for (; left >= 2; left -= 2) {
      const size_t pair = 2 * static_cast<size_t>(fraction % 100);
      fraction /= 100;
      digit -= 2;
      digit[0] = kDigitPairs[pair];
      digit[1] = kDigitPairs[pair + 1];
    }
    if (left == 1) *--digit = static_cast<char>('0' + fraction);
    end_ += precision;
    return true;
  }

  // room for any telemetry or packet row: the longest number is %.8f of DBL_MAX (~320 characters), the text fields
  // are mode and loss-reason names
  static constexpr size_t kCapacity = 4096;
  char* limit() { return buf_ + kCapacity; }
  char buf_[kCapacity];
  char* end_ = buf_;
};

}  // namespace skyweave::engine

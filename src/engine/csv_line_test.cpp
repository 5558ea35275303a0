#include "csv_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace skyweave::engine {
namespace {

std::string printf_fixed(double v, int precision) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  return buf;
}

std::string line_fixed(double v, int precision) {
  CsvLine l;
  return std::string(l.fixed(v, precision).view());
}

// the recorder's files must not change by a byte when printf gives way to to_chars
TEST(CsvLine, FixedIsPrintfsText) {
  const double special[] = {0.0, -0.0, 0.125, 0.375, 2.5, -2.5, 1e-9, -1e-9, -0.0004, 0.0005, 0.00049999999999999,
                            1.0005, 43.000755, -78.776023, 180.0, 1e15, 123456789.123456789, 1e300,
                            std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN()};
  for (double v : special)
    for (int p : {2, 3, 4, 6, 8}) EXPECT_EQ(line_fixed(v, p), printf_fixed(v, p)) << v << " precision " << p;
  std::mt19937_64 gen(12);
  std::uniform_real_distribution<double> wide(-1e4, 1e4), small(-1e-2, 1e-2);
  for (int i = 0; i < 200000; ++i) {
    const int p = 2 + i % 7;
    const double v = (i % 3 == 0) ? small(gen) : wide(gen);
    ASSERT_EQ(line_fixed(v, p), printf_fixed(v, p)) << v << " precision " << p;
    const double tie = std::round(v * 1000.0) / 1000.0 + 0.0005;  // near-halfway cases
    ASSERT_EQ(line_fixed(tie, 3), printf_fixed(tie, 3)) << tie;
  }
}

// the integer fast path (|v| * 10^N < 2^63) against printf: every binary exponent it takes, exact binary fractions
// (ties at every precision), its range limits, and random bit patterns (mostly the to_chars fallback)
TEST(CsvLine, ExactPathIsPrintfsTextAtEveryExponentAndTie) {
  const double edges[] = {0.5, 1.5, 2.5, -0.5, 0.05, 0.25, 1e-300, 4503599627370495.5, 9007199254740991.0,
                          9007199254740992.0, 8.99e16, 9.0e16, 8.99e9, 9.0e9, 8999999999.999999, 0.0009765625};
  for (double v : edges)
    for (int p = 0; p <= 10; ++p) EXPECT_EQ(line_fixed(v, p), printf_fixed(v, p)) << v << " precision " << p;
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), wide(-1e6, 1e6);
  for (int i = 0; i < 300000; ++i) {
    const int p = i % 10;
    double v = 0.0;
    switch (i % 3) {
      case 0: v = std::ldexp(unit(gen), static_cast<int>(gen() % 130) - 70); break;
      case 1: v = std::round(wide(gen)) / static_cast<double>(uint64_t{1} << (gen() % 24)); break;  // ties
      default: {
        const uint64_t bits = gen();
        std::memcpy(&v, &bits, sizeof v);
      }
    }
    ASSERT_EQ(line_fixed(v, p), printf_fixed(v, p)) << std::hexfloat << v << " precision " << p;
  }
}

TEST(CsvLine, BuildsAndWritesOneLine) {
  CsvLine l;
  l.integer(42).ch(',').text("LOITER").ch(',').fixed(1.5, 2).ch('\n');
  EXPECT_EQ(l.view(), "42,LOITER,1.50\n");
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  l.write_to(f);
  EXPECT_EQ(l.view(), "");
  std::rewind(f);
  char buf[32] = {};
  ASSERT_NE(std::fgets(buf, sizeof buf, f), nullptr);
  EXPECT_STREQ(buf, "42,LOITER,1.50\n");
  std::fclose(f);
}

TEST(CsvLineDeathTest, OverlongLineAbortsInsteadOfOverrunning) {
  EXPECT_DEATH(
      {
        CsvLine l;
        const std::string chunk(1000, 'x');
        for (int i = 0; i < 5; ++i) l.text(chunk);
      },
      "CSV line longer than its buffer");
}

}  // namespace
}  // namespace skyweave::engine

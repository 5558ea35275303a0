#include "csv_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

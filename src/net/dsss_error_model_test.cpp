#include "skyweave/net/dsss_error_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "quadrature.hpp"
#include "skyweave/net/propagation.hpp"

namespace skyweave::net {
namespace {

constexpr DsssRate kRates[] = {DsssRate::k1Mbps, DsssRate::k2Mbps, DsssRate::k5_5Mbps, DsssRate::k11Mbps};

// RSS (dBm) at which f(rss) crosses `target`, by bisection; f increases with rss
double bisect_rss(const std::function<double(double)>& f, double target) {
  double lo = -110.0, hi = -70.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Thresholds {
  double p50[4];
  double p90[4];
};

void expect_thresholds(uint64_t nbits, double bandwidth_hz, const Thresholds& want, double tol_db, bool exact) {
  const double noise_w = noise_floor_w(bandwidth_hz, 7.0);
  for (int r = 0; r < 4; ++r) {
    auto psr = [&](double rss_dbm) {
      const double sinr = dbm_to_w(rss_dbm) / noise_w;
      return exact ? dsss_chunk_success_exact(sinr, nbits, kRates[r]) : dsss_chunk_success(sinr, nbits, kRates[r]);
    };
    const double at50 = bisect_rss(psr, 0.5);
    const double at90 = bisect_rss(psr, 0.9);
    EXPECT_NEAR(at50, want.p50[r], tol_db) << to_string(kRates[r]) << " N=" << nbits << " B=" << bandwidth_hz;
    EXPECT_NEAR(at90, want.p90[r], tol_db) << to_string(kRates[r]) << " N=" << nbits << " B=" << bandwidth_hz;
    ::testing::Test::RecordProperty(to_string(kRates[r]) + "_N" + std::to_string(nbits) + "_B" + std::to_string(int(bandwidth_hz / 1e6)),
                   std::to_string(at50) + "/" + std::to_string(at90));
    std::printf("  %-16s N=%-5llu B=%2.0f MHz: 50%% %.3f dBm (ref %.2f), 90%% %.3f dBm (ref %.2f)\n", to_string(kRates[r]).c_str(),
                static_cast<unsigned long long>(nbits), bandwidth_hz / 1e6, at50, want.p50[r], at90, want.p90[r]);
  }
}

// RSS at 50 % / 90 % PSR from ns-3.37's DsssErrorRateModel with its 20 MHz DSSS noise bandwidth (DsssPhy), NF 7 dB,
// N = 8624 bits (the 1078-byte MPDU of Pei & Henderson, "Validation of ns-3 802.11b PHY model", 2010)
TEST(DsssErrorModel, Ns337ThresholdsLongFrame) {
  const Thresholds ns3{{-97.98, -93.44, -90.83, -87.82}, {-97.13, -92.50, -89.96, -86.95}};
  expect_thresholds(8624, 20e6, ns3, 0.02, false);
  expect_thresholds(8624, 20e6, ns3, 0.02, true);
}

// Pei-Henderson convention: noise over 22 MHz
TEST(DsssErrorModel, PeiHendersonThresholdsLongFrame) {
  const Thresholds ph{{-97.56, -93.03, -90.41, -87.40}, {-96.72, -92.08, -89.54, -86.53}};
  expect_thresholds(8624, 22e6, ph, 0.02, false);
}

// short frames (N = 744): the UB-ANC link test's 93-byte frames
TEST(DsssErrorModel, Ns337ThresholdsShortFrame) {
  const Thresholds ns3{{-99.41, -95.07, -92.31, -89.30}, {-98.27, -93.77, -91.13, -88.12}};
  expect_thresholds(744, 20e6, ns3, 0.02, false);
  Thresholds ph = ns3;
  for (int r = 0; r < 4; ++r) {
    ph.p50[r] += 0.41;
    ph.p90[r] += 0.41;
  }
  expect_thresholds(744, 22e6, ph, 0.02, false);
}

TEST(DsssErrorModel, SinrAtFiftyPercent) {
  // SINR at 50 % PSR for N = 8624 bits (the DsssErrorRateModel formulas solved for PSR = 0.5)
  const double want_db[4] = {-4.01, 0.52, 3.14, 6.15};
  for (int r = 0; r < 4; ++r) {
    double lo = -20, hi = 20;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (dsss_chunk_success(db_to_ratio(mid), 8624, kRates[r]) < 0.5 ? lo : hi) = mid;
    }
    EXPECT_NEAR(lo, want_db[r], 0.02) << to_string(kRates[r]);
  }
}

TEST(DsssErrorModel, TabulatedCckMatchesExactFormula) {
  for (double sinr_db = -10.0; sinr_db <= 20.0; sinr_db += 0.137) {
    const double sinr = db_to_ratio(sinr_db);
    for (DsssRate rate : {DsssRate::k5_5Mbps, DsssRate::k11Mbps}) {
      const double exact = dsss_chunk_success_exact(sinr, 8624, rate);
      const double fast = dsss_chunk_success(sinr, 8624, rate);
      EXPECT_NEAR(fast, exact, 2e-5) << sinr_db << " dB " << to_string(rate);
    }
  }
}

TEST(DsssErrorModel, Cck16SymbolErrorLimits) {
  // e -> 0: a uniformly random guess among 16 symbols is right 1/16 of the time
  EXPECT_NEAR(cck16_symbol_error(0.0), 15.0 / 16.0, 1e-9);
  // decreasing in e, and tiny but positive far above threshold (complementary form keeps precision)
  double prev = 1.0;
  for (double e_db = -10; e_db <= 24; e_db += 1.0) {
    const double p = cck16_symbol_error(std::pow(10.0, e_db / 10.0));
    EXPECT_LT(p, prev) << e_db;
    EXPECT_GT(p, 0.0) << e_db;
    prev = p;
  }
  EXPECT_LT(cck16_symbol_error(100.0), 1e-15);
}

TEST(DsssErrorModel, ChunkEdgeCases) {
  for (DsssRate rate : kRates) {
    EXPECT_EQ(dsss_chunk_success(0.5, 0, rate), 1.0);        // empty chunk
    EXPECT_NEAR(dsss_chunk_success(1e6, 8624, rate), 1.0, 1e-12);  // huge SINR
    EXPECT_LT(dsss_chunk_success(0.0, 8624, rate), 1e-100);  // no signal
    EXPECT_GE(dsss_chunk_success(0.0, 8624, rate), 0.0);
    EXPECT_FALSE(std::isnan(dsss_chunk_log_success(1e-30, 100, rate)));
  }
  // longer chunks fail more often
  EXPECT_LT(dsss_chunk_success(db_to_ratio(6.0), 8624, DsssRate::k11Mbps), dsss_chunk_success(db_to_ratio(6.0), 744, DsssRate::k11Mbps));
}

TEST(Quadrature, IntegratesGaussianAndPolynomial) {
  const auto g = detail::integrate_gk15([](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI); }, -10, 10, 4, 1e-12, 0);
  EXPECT_TRUE(g.converged);
  EXPECT_NEAR(g.value, 1.0, 1e-12);
  const auto p = detail::integrate_gk15([](double x) { return x * x * x; }, 0, 2, 1, 1e-12, 0);
  EXPECT_NEAR(p.value, 4.0, 1e-12);
  // a narrow spike is found once the interval is pre-split
  const auto s = detail::integrate_gk15([](double x) { return std::exp(-1e4 * (x - 3.3) * (x - 3.3)); }, 0, 10, 8, 1e-10, 0);
  EXPECT_NEAR(s.value, std::sqrt(M_PI / 1e4), 1e-10);
}

}  // namespace
}  // namespace skyweave::net

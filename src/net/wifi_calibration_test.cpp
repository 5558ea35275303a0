// The built-in 802.11b model against Debian's ns-3.37 (YansWifiPhy, FixedRssLossModel, AdhocWifiMac; runs of
// ns3_calibration_test's set-up): packets received of 200 broadcast 1014-byte UDP packets
// at a fixed RSS, preamble detection off; the preamble gate; and success versus distance with log-distance loss.
#include <gtest/gtest.h>

#include <cmath>

#include "net_test_support.hpp"
#include "skyweave/net/dsss_error_model.hpp"
#include "skyweave/net/propagation.hpp"
#include "skyweave/net/wifi_model.hpp"

namespace skyweave::net {
namespace {

using testing::Harness;
using testing::ms;

// 200 broadcasts 1 -> 2, 20 ms apart (a 1 Mb/s frame lasts 8.8 ms), counted at node 2
size_t received_of_200(WifiConfig c, uint64_t seed, double distance_m = 1.0) {
  c.header_bytes = 0;  // the reference tables count 1014-byte UDP payloads
  Harness h(make_wifi_model(c, RngStreams(seed)));
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(distance_m, 0, 0));
  for (int i = 0; i < 200; ++i) h.send(ms(20 * i), 1, kBroadcastId, 1014);
  h.finish(ms(20 * 200 + 100));
  EXPECT_EQ(h.records.size(), 200u);
  return h.delivered(1, 2);
}

TEST(WifiCalibration, Ns337FixedRssTable) {
  const double rss_dbm[12] = {-99, -98, -97, -94, -93, -92, -91, -90, -89, -88, -87, -86};
  const DsssRate rates[4] = {DsssRate::k1Mbps, DsssRate::k2Mbps, DsssRate::k5_5Mbps, DsssRate::k11Mbps};
  const int ns3[4][12] = {{1, 100, 191, 200, 200, 200, 200, 200, 200, 200, 200, 200},
                          {0, 0, 0, 24, 151, 194, 200, 200, 200, 200, 200, 200},
                          {0, 0, 0, 0, 0, 0, 86, 173, 198, 200, 200, 200},
                          {0, 0, 0, 0, 0, 0, 0, 0, 2, 67, 175, 199}};
  const double noise_w = noise_floor_w(20e6, 7.0);
  for (int r = 0; r < 4; ++r) {
    std::printf("  %-16s", to_string(rates[r]).c_str());
    for (int i = 0; i < 12; ++i) {
      WifiConfig c;
      c.rate = rates[r];
      c.fixed_rss_dbm = rss_dbm[i];
      c.preamble_detection = false;
      const size_t got = received_of_200(c, 1000 + 12 * r + i);
      std::printf(" %3zu", got);
      EXPECT_NEAR(static_cast<double>(got), ns3[r][i], 25.0) << to_string(rates[r]) << " at " << rss_dbm[i] << " dBm";
      // and against the formula: header (48 bits at 1 Mb/s) x payload (8624 bits), within 4 sigma
      const double sinr = dbm_to_w(rss_dbm[i]) / noise_w;
      const double p = dsss_chunk_success(sinr, 48, DsssRate::k1Mbps) * dsss_chunk_success(sinr, 8624, rates[r]);
      const double sigma = std::sqrt(200.0 * p * (1.0 - p));
      EXPECT_NEAR(static_cast<double>(got), 200.0 * p, 4.0 * sigma + 1.0) << to_string(rates[r]) << " at " << rss_dbm[i];
    }
    std::printf("\n");
  }
}

TEST(WifiCalibration, PreambleDetectionGateAtMinus82) {
  for (DsssRate rate : {DsssRate::k1Mbps, DsssRate::k11Mbps}) {
    WifiConfig c;
    c.rate = rate;
    c.fixed_rss_dbm = -82.05;
    EXPECT_EQ(received_of_200(c, 1), 0u) << to_string(rate);
    c.fixed_rss_dbm = -81.95;
    EXPECT_EQ(received_of_200(c, 1), 200u) << to_string(rate);
    c.fixed_rss_dbm = -90.0;
    EXPECT_EQ(received_of_200(c, 1), 0u) << to_string(rate);
    c.preamble_detection = false;  // PH curves: 1 Mb/s decodes at -90 dBm without the gate
    EXPECT_EQ(received_of_200(c, 1), rate == DsssRate::k1Mbps ? 200u : 0u) << to_string(rate);
  }
  // the gate's SNR part: with a 30 dB noise figure the -81 dBm preamble has SNR < 4 dB
  WifiConfig noisy;
  noisy.fixed_rss_dbm = -60.0;
  noisy.noise_figure_db = 31.0;  // noise floor -70 dBm: SNR 10 dB passes
  EXPECT_EQ(received_of_200(noisy, 1), 200u);
  noisy.noise_figure_db = 38.0;  // noise floor -63 dBm: SNR 3 dB fails the 4 dB threshold
  EXPECT_EQ(received_of_200(noisy, 1), 0u);
}

TEST(WifiCalibration, NoiseBandwidthSwitchShiftsBy041Db) {
  // at the 20 MHz 50 % point, the 22 MHz (Pei-Henderson) convention has 0.41 dB less SNR
  WifiConfig c;
  c.rate = DsssRate::k11Mbps;
  c.preamble_detection = false;
  c.fixed_rss_dbm = -87.82;
  const size_t ns3 = received_of_200(c, 5);
  c.noise_bandwidth_hz = 22e6;
  const size_t ph = received_of_200(c, 5);
  c.fixed_rss_dbm = -87.82 + 0.41;
  const size_t ph_shifted = received_of_200(c, 5);
  EXPECT_LT(ph + 40, ns3);
  EXPECT_NEAR(static_cast<double>(ph_shifted), static_cast<double>(ns3), 25.0);
}

TEST(WifiCalibration, BroadcastSuccessFallsWithDistance) {
  // ns-3's default LogDistancePropagationLossModel (exponent 3, 46.6777 dB at 1 m), 11 Mb/s, no preamble gate:
  // the -87.8 dBm 50 % point is reached near 80 m
  WifiConfig c;
  c.rate = DsssRate::k11Mbps;
  c.preamble_detection = false;
  std::vector<size_t> got;
  double crossing_m = NAN;
  for (double d = 60.0; d <= 110.0; d += 2.5) {
    got.push_back(received_of_200(c, 77, d));
    if (got.size() > 1) {
      EXPECT_LE(got.back(), got[got.size() - 2] + 3) << "at " << d << " m";
    }
    if (std::isnan(crossing_m) && got.back() < 100) crossing_m = d;
  }
  EXPECT_EQ(got.front(), 200u);
  EXPECT_EQ(got.back(), 0u);
  EXPECT_GE(crossing_m, 77.5);
  EXPECT_LE(crossing_m, 85.0);
  // with the default gate the range ends at ~51.5 m, whatever the rate
  c.preamble_detection = true;
  EXPECT_EQ(received_of_200(c, 78, 50.5), 200u);
  EXPECT_EQ(received_of_200(c, 78, 52.5), 0u);
  c.rate = DsssRate::k1Mbps;
  EXPECT_EQ(received_of_200(c, 78, 52.5), 0u);
}

}  // namespace
}  // namespace skyweave::net

// Calibration against a run of Debian's ns-3.37 in Pei & Henderson's set-up ("Validation of ns-3 802.11b PHY model",
// 2010; ns-3's wifi-clear-channel-cmu example): FixedRssLossModel, AdhocWifiMac, 200 broadcast
// 1014-byte UDP payloads (here 992 application bytes + skyweave's 22-byte header), preamble detection off.
// Reference counts: 100/200 at -98 dBm and 1 Mb/s, 67/200 at -88 dBm and 11 Mb/s (binomial noise ~ +-7).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "ns3_test_support.hpp"

namespace skyweave::net_ns3 {
namespace {

using testing::at;
using testing::Harness;
using testing::packet_of;

size_t received_of_200(const std::string& rate, const std::string& rss_dbm, bool preamble_detection, int gap_ms) {
  Harness h({{"rate", rate},
             {"propagation", "fixed"},
             {"fixed_rss_dbm", rss_dbm},
             {"preamble_detection", preamble_detection ? "true" : "false"}});
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(5, 0));
  for (int k = 0; k < 200; ++k) {
    const SimTime t = SimTime() + Duration::ms(gap_ms * k);
    h.advance(t);
    h.submit(packet_of(static_cast<uint64_t>(k + 1), 1, kBroadcastId, t, 992));
  }
  h.advance(SimTime() + Duration::ms(gap_ms * 200 + 100));
  for (const auto& d : h.deliveries) EXPECT_NEAR(d.rss_dbm, std::stod(rss_dbm), 1e-9);
  std::printf("rate %s Mb/s, RSS %s dBm, preamble detection %d: %zu/200\n", rate.c_str(), rss_dbm.c_str(),
              preamble_detection, h.deliveries.size());
  return h.deliveries.size();
}

TEST(Ns3Calibration, OneMbpsAtMinus98IsHalf) {
  const size_t n = received_of_200("1", "-98", false, 12);
  EXPECT_GE(n, 75u);
  EXPECT_LE(n, 125u);
}

TEST(Ns3Calibration, ElevenMbpsAtMinus88IsAboutAThird) {
  const size_t n = received_of_200("11", "-88", false, 3);
  EXPECT_GE(n, 42u);
  EXPECT_LE(n, 92u);
}

TEST(Ns3Calibration, DefaultPreambleGateDropsEverythingBelowMinus82) {
  EXPECT_EQ(received_of_200("1", "-85", true, 12), 0u);
  EXPECT_EQ(received_of_200("1", "-81", true, 12), 200u);
}

}  // namespace
}  // namespace skyweave::net_ns3

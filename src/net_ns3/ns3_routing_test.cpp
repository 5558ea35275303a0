// Multi-hop through ns-3's MANET routing: 3 nodes in a line 40 m apart at 11 Mb/s with the default
// LogDistancePropagationLossModel (exponent 3, 46.6777 dB at 1 m). 40 m gives -78.7 dBm; 80 m gives -87.7 dBm, below
// the -82 dBm
// preamble gate, so the ends can only talk through the middle node.
#include <gtest/gtest.h>

#include <string>

#include "ns3_test_support.hpp"

namespace skyweave::net_ns3 {
namespace {

using testing::at;
using testing::Harness;
using testing::packet_of;

SimTime ms(int64_t v) { return SimTime() + Duration::ms(v); }

void expect_two_hop_delivery(const testing::KeyValues& kv, int64_t warmup_ms) {
  Harness h(kv);
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(40, 0));
  h.model->add_node(3, at(80, 0));
  h.run_until(ms(warmup_ms), Duration::ms(50));
  constexpr int kPackets = 10;
  for (int k = 0; k < kPackets; ++k) {
    h.run_until(ms(warmup_ms + 100 * k), Duration::ms(50));
    h.submit(packet_of(static_cast<uint64_t>(k + 1), 1, 3, ms(warmup_ms + 100 * k), 64));
  }
  h.run_until(ms(warmup_ms + 100 * kPackets + 1000), Duration::ms(50));

  EXPECT_EQ(h.delivered_to(3), static_cast<size_t>(kPackets));
  for (const auto& d : h.deliveries) {
    EXPECT_EQ(d.src, 1);
    EXPECT_EQ(d.dst, 3);
    EXPECT_EQ(d.hops, 2);
    EXPECT_GT(d.rx_time, d.tx_time);
    EXPECT_NEAR(d.rss_dbm, 16.0206 - 46.6777 - 30 * std::log10(40.0), 0.01);  // the last hop's frame
  }
  // the middle node forwarded every data packet; everyone spent airtime on routing
  const auto c1 = h.model->counters(1), c2 = h.model->counters(2), c3 = h.model->counters(3);
  ASSERT_TRUE(c1 && c2 && c3);
  EXPECT_GE(c1->data_tx_packets, static_cast<uint64_t>(kPackets));
  EXPECT_GE(c2->data_tx_packets, static_cast<uint64_t>(kPackets));
  EXPECT_EQ(c3->data_tx_packets, 0u);
  EXPECT_GT(c1->routing_tx_packets, 0u);
  EXPECT_GT(c2->routing_tx_bytes, 0u);
  EXPECT_GT(c3->routing_tx_bytes, 0u);
  std::printf(
      "node 1/2/3 routing tx: %llu/%llu/%llu packets, %llu/%llu/%llu bytes\n",
      static_cast<unsigned long long>(c1->routing_tx_packets), static_cast<unsigned long long>(c2->routing_tx_packets),
      static_cast<unsigned long long>(c3->routing_tx_packets), static_cast<unsigned long long>(c1->routing_tx_bytes),
      static_cast<unsigned long long>(c2->routing_tx_bytes), static_cast<unsigned long long>(c3->routing_tx_bytes));
}

TEST(Ns3Routing, OlsrDeliversEndToEndOverTwoHops) {
  expect_two_hop_delivery({{"rate", "11"}, {"routing", "olsr"}}, 10000);
}

TEST(Ns3Routing, AodvDeliversEndToEndOverTwoHops) {
  expect_two_hop_delivery({{"rate", "11"}, {"routing", "aodv"}}, 3000);
}

TEST(Ns3Routing, DsdvDeliversEndToEndOverTwoHops) {
  // DSDV advertises every 15 s by default; a shorter period (through `attributes.`) keeps the test short
  expect_two_hop_delivery({{"rate", "11"},
                           {"routing", "dsdv"},
                           {"attributes.ns3::dsdv::RoutingProtocol::PeriodicUpdateInterval", "2s"},
                           {"attributes.ns3::dsdv::RoutingProtocol::SettlingTime", "1s"}},
                          10000);
}

TEST(Ns3Routing, WithoutRoutingTheEndsCannotTalk) {
  Harness h({{"rate", "11"}});
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(40, 0));
  h.model->add_node(3, at(80, 0));
  h.advance(ms(100));
  h.submit(packet_of(1, 1, 3, ms(100), 64));
  h.submit(packet_of(2, 1, 2, ms(100), 64));
  h.run_until(ms(2000), Duration::ms(100));
  EXPECT_EQ(h.delivered_to(3), 0u);
  EXPECT_EQ(h.delivered_to(2), 1u);
}

}  // namespace
}  // namespace skyweave::net_ns3

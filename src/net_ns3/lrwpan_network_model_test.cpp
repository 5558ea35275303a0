// radio: 802.15.4 of the ns-3 backend (ns-3.37 lr-wpan): frames, addressing, RSS, range and loss reasons.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "ns3_test_support.hpp"

namespace skyweave::net_ns3 {
namespace {

using net::LossReason;
using net::PacketRecord;
using testing::at;
using testing::Harness;
using testing::packet_of;

SimTime ms(int64_t v) { return SimTime() + Duration::ms(v); }

// 0 dBm - (46.6777 dB + 30 log10(d)) with ns-3's default LogDistance model
double rss_dbm(double d_m) { return 0.0 - 46.6777 - 30.0 * std::log10(d_m); }

TEST(LrWpanModel, BroadcastAndUnicastAtTenMetres) {
  Harness h({{"radio", "802.15.4"}});
  EXPECT_EQ(h.model->name(), "ns3");
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(10, 0));
  h.model->add_node(3, at(0, 10));
  h.advance(ms(10));
  h.submit(packet_of(1, 1, kBroadcastId, ms(10), 20));
  h.advance(ms(100));
  ASSERT_EQ(h.deliveries.size(), 2u);
  for (const auto& d : h.deliveries) {
    EXPECT_EQ(d.src, 1);
    EXPECT_EQ(d.hops, 1);
    EXPECT_NEAR(d.rss_dbm, rss_dbm(10.0), 1e-6);
    EXPECT_GT(d.snr_db, 10.0);
    // 6 B SHR+PHR + 11 B MAC + 22 B wire header + 20 B at 250 kb/s = 1.888 ms, after up to 7 backoff periods
    EXPECT_GT(d.rx_time - d.tx_time, Duration::us(1888));
    EXPECT_LT(d.rx_time - d.tx_time, Duration::ms(6));
  }
  h.submit(packet_of(2, 2, 3, ms(100), 50));  // unicast: acknowledged, sent once
  h.advance(ms(200));
  ASSERT_EQ(h.deliveries.size(), 3u);
  EXPECT_EQ(h.deliveries[2].dst, 3);
  EXPECT_NEAR(h.deliveries[2].rss_dbm, rss_dbm(std::sqrt(200.0)), 1e-6);
  ASSERT_EQ(h.records.size(), 3u);
  for (const auto& r : h.records) EXPECT_TRUE(r.delivered());
  const auto c1 = h.model->counters(1);
  const auto c2 = h.model->counters(2);
  ASSERT_TRUE(c1 && c2);
  EXPECT_EQ(c1->data_tx_packets, 1u);
  EXPECT_EQ(c1->data_tx_bytes, 11u + 22 + 20);  // PSDU: MAC header (PAN id compressed) + MSDU + FCS
  EXPECT_EQ(c2->data_tx_packets, 1u);           // the ACK is not data
  EXPECT_EQ(c2->routing_tx_packets, 0u);
}

TEST(LrWpanModel, LossReasons) {
  Harness h({{"radio", "802.15.4"}, {"loss_timeout_s", "2"}});
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(0, 2000));  // far beyond range
  h.advance(ms(1));
  h.submit(packet_of(1, 1, 2, ms(1), 20));             // no ACK after 4 attempts
  h.submit(packet_of(2, 1, kBroadcastId, ms(1), 20));  // nobody decodes it
  h.submit(packet_of(3, 1, 2, ms(1), 95));             // 95 + 22 > 116 bytes of MSDU
  h.run_until(ms(3000), Duration::ms(10));
  ASSERT_EQ(h.records.size(), 3u);
  std::map<uint64_t, PacketRecord> by_id;
  for (const auto& r : h.records) by_id[r.packet_id] = r;
  EXPECT_EQ(by_id[1].loss, LossReason::RetryLimit);
  EXPECT_EQ(by_id[1].lost_at, 1);
  EXPECT_EQ(by_id[2].loss, LossReason::NotReceived);
  EXPECT_EQ(by_id[2].lost_at, 2);
  EXPECT_EQ(by_id[3].loss, LossReason::FrameTooLong);
  EXPECT_EQ(h.model->counters(1)->data_tx_packets, 4u + 1u);  // 4 unicast attempts + the broadcast
}

// 0 dBm with log-distance exponent 3: the O-QPSK error model's sensitivity (~ -106 dBm for 20-byte frames)
// is reached near 90 m
TEST(LrWpanModel, SuccessFallsWithDistance) {
  auto success = [](double d_m) {
    Harness h({{"radio", "802.15.4"}});
    h.model->add_node(1, at(0, 0));
    h.model->add_node(2, at(0, d_m));
    for (int k = 0; k < 100; ++k) {
      h.advance(ms(20 * k));
      h.submit(packet_of(static_cast<uint64_t>(k + 1), 1, kBroadcastId, ms(20 * k), 7));
    }
    h.advance(ms(2100));
    return h.delivered_to(2);
  };
  EXPECT_EQ(success(50), 100u);
  EXPECT_EQ(success(200), 0u);
  const size_t near_edge = success(95);
  EXPECT_GT(near_edge, 0u);
  EXPECT_LT(near_edge, 100u);
}

TEST(LrWpanModel, SameSeedSameFateOtherChannelAndFriisWork) {
  auto run = [](const testing::KeyValues& kv, uint64_t seed) {
    Harness h(kv, seed);
    for (MavId id = 1; id <= 4; ++id) h.model->add_node(id, at(0, 20.0 * id));
    for (int k = 0; k < 40; ++k) {
      h.advance(ms(5 * k));
      h.submit(packet_of(static_cast<uint64_t>(k + 1), static_cast<MavId>(1 + k % 4), kBroadcastId, ms(5 * k), 30));
    }
    h.advance(ms(1000));
    std::vector<std::tuple<uint64_t, MavId, int64_t>> out;
    for (const auto& d : h.deliveries) out.emplace_back(d.packet_id, d.dst, d.rx_time.count_ns());
    return out;
  };
  const testing::KeyValues base = {{"radio", "802.15.4"}};
  EXPECT_EQ(run(base, 3), run(base, 3));
  EXPECT_NE(run(base, 3), run(base, 4));  // CSMA/CA backoffs differ
  EXPECT_FALSE(run({{"radio", "802.15.4"}, {"channel", "20"}}, 3).empty());
  EXPECT_FALSE(run({{"radio", "802.15.4"}, {"propagation", "friis"}}, 3).empty());
}

TEST(LrWpanModel, WifiOnlySettingsAreRejected) {
  auto message = [](const testing::KeyValues& kv) {
    try {
      Harness h(kv);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{"radio", "802.15.4"}, {"routing", "aodv"}}).find("routing must be none"), std::string::npos);
  EXPECT_NE(message({{"radio", "802.15.4"}, {"rate", "11"}}).find("only for radio: wifi"), std::string::npos);
  EXPECT_NE(message({{"radio", "802.15.4"}, {"rx_gain_db", "-10"}}).find("only for radio: wifi"), std::string::npos);
  EXPECT_NE(message({{"radio", "802.15.4"}, {"channel", "27"}}).find("11..26"), std::string::npos);
  EXPECT_NE(message({{"channel", "15"}}).find("only for radio: 802.15.4"), std::string::npos);
  EXPECT_NE(message({{"radio", "zigbee"}}).find("radio"), std::string::npos);
  EXPECT_EQ(message({{"radio", "802.15.4"}, {"tx_power_dbm", "3"}, {"exponent", "2.5"}}), "");
  Harness h({{"radio", "802.15.4"}});
  EXPECT_THROW(h.model->add_node(65534, at(0, 0)), ConfigError);  // 0xfffe: "no short address"
}

}  // namespace
}  // namespace skyweave::net_ns3

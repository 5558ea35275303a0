#include "skyweave/net/range_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "net_test_support.hpp"

namespace skyweave::net {
namespace {

using testing::Harness;
using testing::ms;

Harness make(const RangeConfig& c, uint64_t seed = 1) { return Harness(std::make_unique<RangeModel>(c, RngStreams(seed))); }

TEST(RangeModel, DeliversWithinRangeAfterLatency) {
  Harness h = make(RangeConfig{});
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(60, 80, 0));     // exactly 100 m: inside
  h.add(3, Vec3(0, 0, -100.5));  // 100.5 m (3-D, altitude counts): outside
  const uint64_t id = h.send(ms(10), 1, kBroadcastId, 20);
  h.run_until(ms(10));
  EXPECT_TRUE(h.deliveries.empty());  // never in the sending tick
  h.run_until(ms(11));
  ASSERT_EQ(h.deliveries.size(), 1u);
  const Delivery& d = h.deliveries[0];
  EXPECT_EQ(d.packet_id, id);
  EXPECT_EQ(d.src, 1);
  EXPECT_EQ(d.dst, 2);
  EXPECT_EQ(d.rx_time, ms(11));
  EXPECT_EQ(d.tx_time, ms(10));
  EXPECT_EQ(d.hops, 1);
  EXPECT_TRUE(std::isnan(d.rss_dbm));
  EXPECT_EQ(d.payload->size(), 20u);
  // one record per intended receiver, the out-of-range one lost
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_EQ(h.records[0].dst, 2);
  EXPECT_TRUE(h.records[0].delivered());
  EXPECT_NEAR(h.records[0].distance_m, 100.0, 1e-9);
  EXPECT_EQ(h.records[0].hops, 1);
  EXPECT_EQ(h.records[1].dst, 3);
  EXPECT_FALSE(h.records[1].delivered());
  EXPECT_NEAR(h.records[1].distance_m, 100.5, 1e-9);
  EXPECT_EQ(h.records[1].hops, -1);
  EXPECT_EQ(h.records[0].loss, LossReason::None);
  EXPECT_EQ(h.records[1].loss, LossReason::OutOfRange);
  EXPECT_STREQ(to_string(h.records[1].loss), "out_of_range");
}

TEST(RangeModel, UnicastUsesPositionAtSendTime) {
  Harness h = make(RangeConfig{});
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(50, 0, 0));
  h.send(ms(0), 1, 2, 5);
  NodeState far;
  far.position_ned_m = Vec3(500, 0, 0);
  h.model().update_node(2, far);  // moves away before delivery: still delivered
  h.send(ms(0), 1, 2, 5);          // sent after the move: lost
  h.run_until(ms(5));
  ASSERT_EQ(h.deliveries.size(), 1u);
  EXPECT_EQ(h.deliveries[0].packet_id, 1u);
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_FALSE(h.records[1].delivered());
}

TEST(RangeModel, OrderedByRxTimeThenPacketThenReceiver) {
  RangeConfig c;
  c.latency = Duration::ms(3);
  Harness h = make(c);
  for (MavId id = 1; id <= 4; ++id) h.add(id, Vec3(id, 0, 0));
  h.send(ms(0), 3, kBroadcastId, 1);
  h.send(ms(0), 1, kBroadcastId, 1);
  h.send(ms(1), 2, 4, 1);
  h.run_until(ms(10));
  ASSERT_EQ(h.deliveries.size(), 7u);
  for (size_t i = 1; i < h.deliveries.size(); ++i) {
    const auto& a = h.deliveries[i - 1];
    const auto& b = h.deliveries[i];
    EXPECT_TRUE(std::tie(a.rx_time, a.packet_id, a.dst) < std::tie(b.rx_time, b.packet_id, b.dst));
  }
  EXPECT_EQ(h.deliveries.back().rx_time, ms(4));
}

TEST(RangeModel, IndependentLossFromNamedStream) {
  RangeConfig c;
  c.loss_prob = 0.3;
  auto run = [&](uint64_t seed) {
    Harness h = make(c, seed);
    h.add(1, Vec3(0, 0, 0));
    h.add(2, Vec3(10, 0, 0));
    h.add(3, Vec3(0, 10, 0));
    for (int i = 0; i < 2000; ++i) h.send(ms(i), 1, kBroadcastId, 8);
    h.finish(ms(3000));
    return h;
  };
  Harness a = run(7);
  const double lost2 = 1.0 - static_cast<double>(a.delivered(1, 2)) / 2000.0;
  const double lost3 = 1.0 - static_cast<double>(a.delivered(1, 3)) / 2000.0;
  EXPECT_NEAR(lost2, 0.3, 0.04);  // ~4 sigma
  EXPECT_NEAR(lost3, 0.3, 0.04);
  EXPECT_EQ(a.records.size(), 4000u);
  // same seed, same fate for every packet; another seed differs
  Harness b = run(7);
  Harness other = run(8);
  ASSERT_EQ(a.records.size(), b.records.size());
  size_t same_other = 0;
  for (size_t i = 0; i < a.records.size(); ++i) {
    EXPECT_EQ(a.records[i].delivered(), b.records[i].delivered());
    EXPECT_EQ(a.records[i].loss, a.records[i].delivered() ? LossReason::None : LossReason::RandomLoss);
    same_other += a.records[i].delivered() == other.records[i].delivered();
  }
  EXPECT_LT(same_other, a.records.size());
}

TEST(RangeModel, BadAddressesAreLostNotFatal) {
  Harness h = make(RangeConfig{});
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(1, 0, 0));
  h.send(ms(0), 1, 99, 4);   // unknown receiver
  h.send(ms(0), 1, 1, 4);    // to itself
  h.send(ms(0), 42, 2, 4);   // unknown sender
  h.send(ms(0), 42, kBroadcastId, 4);
  h.run_until(ms(5));
  EXPECT_TRUE(h.deliveries.empty());
  ASSERT_EQ(h.records.size(), 5u);  // 1 + 1 + 1 + broadcast to nodes 1 and 2
  for (const auto& r : h.records) {
    EXPECT_FALSE(r.delivered());
    EXPECT_TRUE(std::isnan(r.distance_m));
    EXPECT_EQ(r.loss, LossReason::NoSuchNode);
  }
}

TEST(RangeModel, FinishReportsInFlightAsLost) {
  RangeConfig c;
  c.latency = Duration::ms(50);
  Harness h = make(c);
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(1, 0, 0));
  h.send(ms(0), 1, 2, 4);
  h.send(ms(40), 1, 2, 4);
  h.finish(ms(60));
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_TRUE(h.records[0].delivered());
  EXPECT_FALSE(h.records[1].delivered());
  EXPECT_EQ(h.records[1].loss, LossReason::InFlight);
  EXPECT_EQ(h.model().counters(1)->data_tx_packets, 2u);
  EXPECT_EQ(h.model().counters(1)->data_tx_bytes, 8u);
  EXPECT_FALSE(h.model().counters(9).has_value());
}

TEST(RangeModel, ConfigFromSettings) {
  Settings s("network");
  s.set("range_m", "250", "s.yaml:3");
  s.set("latency_ms", "2.5", "s.yaml:4");
  s.set("loss_prob", "0.1", "s.yaml:5");
  const RangeConfig c = range_config_from_settings(s);
  EXPECT_EQ(c.range_m, 250.0);
  EXPECT_EQ(c.latency, Duration::us(2500));
  EXPECT_EQ(c.loss_prob, 0.1);
  Settings bad("network");
  bad.set("loss_prob", "1.5", "s.yaml:9");
  try {
    (void)range_config_from_settings(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:9"), std::string::npos);
  }
}

// the engine's one call a tick: the same positions as one update_node a MAV (an unknown id is ignored by both)
TEST(RangeModel, UpdateNodesMovesEachNodeAsUpdateNode) {
  Harness h = make(RangeConfig{});
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(50, 0, 0));
  h.add(3, Vec3(0, 50, 0));
  NodeState a, b, unknown;
  a.position_ned_m = Vec3(0, 0, -10);
  b.position_ned_m = Vec3(0, 150, 0);  // out of range of 1 from here
  unknown.position_ned_m = Vec3(1, 2, 3);
  const std::vector<MavId> ids{1, 3, 9};
  const std::vector<NodeState> states{a, b, unknown};
  h.model().update_nodes(ids, states);
  h.send(ms(0), 1, kBroadcastId, 5);
  h.run_until(ms(5));
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_EQ(h.records[0].dst, 2);
  EXPECT_NEAR(h.records[0].distance_m, std::hypot(50.0, 10.0), 1e-9);  // 1 moved, 2 did not
  EXPECT_TRUE(h.records[0].delivered());
  EXPECT_EQ(h.records[1].dst, 3);
  EXPECT_NEAR(h.records[1].distance_m, std::hypot(150.0, 10.0), 1e-9);
  EXPECT_EQ(h.records[1].loss, LossReason::OutOfRange);
}

}  // namespace
}  // namespace skyweave::net

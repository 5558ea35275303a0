#include "skyweave/net/wifi_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "net_test_support.hpp"
#include "skyweave/net/propagation.hpp"
#include "skyweave/net/wifi_airtime.hpp"

namespace skyweave::net {
namespace {

using testing::Harness;
using testing::ms;
using testing::us;

WifiConfig config(DsssRate rate) {
  WifiConfig c;
  c.rate = rate;
  c.header_bytes = 0;  // packet sizes below are UDP payloads (1014 -> 1078-byte MPDU)
  return c;
}

Harness make(const WifiConfig& c, uint64_t seed = 1) { return Harness(make_wifi_model(c, RngStreams(seed))); }

TEST(WifiModel, BroadcastOnIdleMediumTimingAndFields) {
  Harness h = make(config(DsssRate::k11Mbps));
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(10, 0, 0));
  h.add(3, Vec3(0, 20, 0));
  h.send(ms(0), 1, kBroadcastId, 1014);
  h.run_until(ms(5));
  ASSERT_EQ(h.deliveries.size(), 2u);
  // DIFS, then 192 us PHY header + 784 us MPDU, plus the propagation delay
  const Delivery& d = h.deliveries[0];
  EXPECT_EQ(d.dst, 2);
  EXPECT_EQ(d.rx_time, us(50 + 976) + propagation_delay(10.0));
  EXPECT_EQ(h.deliveries[1].rx_time, us(50 + 976) + propagation_delay(20.0));
  EXPECT_EQ(d.hops, 1);
  const double rss = 16.0206 - 46.6777 - 30.0;  // log-distance at 10 m
  EXPECT_NEAR(d.rss_dbm, rss, 1e-9);
  EXPECT_NEAR(d.snr_db, rss - w_to_dbm(noise_floor_w(20e6, 7.0)), 1e-9);
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_TRUE(h.records[0].delivered());
  EXPECT_NEAR(h.records[0].distance_m, 10.0, 1e-12);
  EXPECT_NEAR(h.records[1].rss_dbm, 16.0206 - 46.6777 - 30.0 * std::log10(20.0), 1e-9);
  EXPECT_EQ(h.model().counters(1)->data_tx_packets, 1u);
  EXPECT_EQ(h.model().counters(1)->data_tx_bytes, 1078u);  // the MPDU: MAC header + LLC/IP/UDP + payload + FCS
}

TEST(WifiModel, DefaultHeaderIsTheNs3WireHeader) {
  // by default a 992-byte packet is a 1014-byte UDP payload (22-byte wire header), as the ns-3 backend sends it
  WifiConfig c;
  c.rate = DsssRate::k11Mbps;
  EXPECT_EQ(wifi_config_from_settings(Settings("network")).header_bytes, 22u);
  Harness h = make(c);
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(10, 0, 0));
  h.send(ms(0), 1, kBroadcastId, 992);
  h.run_until(ms(5));
  ASSERT_EQ(h.deliveries.size(), 1u);
  EXPECT_EQ(h.deliveries[0].rx_time, SimTime() + kDifs + dsss_frame_duration(1078, DsssRate::k11Mbps) + propagation_delay(10.0));
  EXPECT_EQ(h.deliveries[0].payload->size(), 992u);
  // counted as ns-3's PhyTxBegin counts it: 24 MAC + 8 LLC + 20 IP + 8 UDP + 22 wire header + 992 + 4 FCS
  EXPECT_EQ(h.model().counters(1)->data_tx_bytes, 1078u);
}

TEST(WifiModel, UnicastIsAckedAndSentOnce) {
  Harness h = make(config(DsssRate::k11Mbps));
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(30, 0, 0));
  h.add(3, Vec3(0, 30, 0));
  for (int i = 0; i < 50; ++i) h.send(ms(10 * i), 1, 2, 500);
  h.finish(ms(1000));
  EXPECT_EQ(h.delivered(1, 2), 50u);
  EXPECT_EQ(h.delivered(1, 3), 0u);  // overheard unicast is not delivered
  EXPECT_EQ(h.records.size(), 50u);  // one intended receiver per unicast
  EXPECT_EQ(h.model().counters(1)->data_tx_packets, 50u);  // every ACK arrived: no retries
  EXPECT_EQ(h.model().counters(2)->data_tx_packets, 0u);   // ACKs are not data
}

TEST(WifiModel, BackToBackFramesAreSpacedByDcf) {
  // 20 packets queued at once: one frame at a time, each after DIFS + backoff
  Harness h = make(config(DsssRate::k11Mbps));
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(5, 0, 0));
  for (int i = 0; i < 20; ++i) h.send(ms(0), 1, kBroadcastId, 1014);
  h.run_until(ms(100));
  ASSERT_EQ(h.deliveries.size(), 20u);
  const Duration frame = dsss_frame_duration(1078, DsssRate::k11Mbps);
  for (size_t i = 1; i < h.deliveries.size(); ++i) {
    const Duration gap = h.deliveries[i].rx_time - h.deliveries[i - 1].rx_time;
    EXPECT_GE(gap, frame + kDifs);
    EXPECT_LE(gap, frame + kDifs + kSlot * 31);
    EXPECT_EQ((gap - frame - kDifs).count_ns() % kSlot.count_ns(), 0);  // whole slots
  }
}

// Same seed, same backoff draws: each unicast exchange is longer than a broadcast by exactly SIFS + ACK + 2 x
// propagation. ns-3.37 (AdhocWifiMac, ConstantRateWifiManager) measured the same 213 us: the ACK goes at the data rate.
TEST(WifiModel, UnicastExchangeAddsSifsAndAckAtDataRate) {
  auto times = [](MavId dst) {
    Harness h = make(config(DsssRate::k11Mbps), 9);
    h.add(1, Vec3(0, 0, 0));
    h.add(2, Vec3(10, 0, 0));
    for (int i = 0; i < 20; ++i) h.send(ms(0), 1, dst, 1014);
    h.run_until(ms(100));
    std::vector<SimTime> t;
    for (const auto& d : h.deliveries) t.push_back(d.rx_time);
    return t;
  };
  const auto b = times(kBroadcastId);
  const auto u = times(2);
  ASSERT_EQ(b.size(), 20u);
  ASSERT_EQ(u.size(), 20u);
  const Duration extra = kSifs + Duration::us(192 + 11) + propagation_delay(10.0) * 2;
  for (int k = 0; k < 20; ++k) EXPECT_EQ(u[k] - b[k], extra * k) << k;
}

TEST(WifiModel, UnicastRetriesBeatBroadcastAtMarginalSnr) {
  // 11 Mb/s at its 50 % RSS: broadcast loses half, unicast retries (ns-3.37, two seeds: broadcast 108/119,
  // unicast 197/199 of 200 with 408/351 transmissions)
  WifiConfig c = config(DsssRate::k11Mbps);
  c.fixed_rss_dbm = -87.82;
  c.preamble_detection = false;
  auto run = [&](MavId dst) {
    Harness h = make(c, 3);
    h.add(1, Vec3(0, 0, 0));
    h.add(2, Vec3(50, 0, 0));
    for (int i = 0; i < 200; ++i) h.send(ms(30 * i), 1, dst, 1014);
    h.finish(ms(7000));
    return std::make_pair(h.delivered(1, 2), h.model().counters(1)->data_tx_packets);
  };
  const auto [bcast, bcast_tx] = run(kBroadcastId);
  const auto [ucast, ucast_tx] = run(2);
  EXPECT_EQ(bcast_tx, 200u);
  EXPECT_GT(bcast, 60u);
  EXPECT_LT(bcast, 140u);
  EXPECT_GE(ucast, 195u);
  EXPECT_GT(ucast_tx, 300u);  // ~2 transmissions per packet
}

TEST(WifiModel, UnicastDroppedAfterRetryLimit) {
  WifiConfig c = config(DsssRate::k11Mbps);
  c.fixed_rss_dbm = -95.0;  // reaches the receiver but never decodes at 11 Mb/s
  c.preamble_detection = false;
  for (int limit : {7, 3}) {
    c.retry_limit = limit;
    Harness h = make(c);
    h.add(1, Vec3(0, 0, 0));
    h.add(2, Vec3(1, 0, 0));
    for (int i = 0; i < 10; ++i) h.send(ms(200 * i), 1, 2, 100);
    h.finish(ms(3000));
    EXPECT_EQ(h.delivered(1, 2), 0u);
    EXPECT_EQ(h.model().counters(1)->data_tx_packets, 10u * limit);
    ASSERT_EQ(h.records.size(), 10u);
    for (const auto& r : h.records) {
      EXPECT_FALSE(r.delivered());
      EXPECT_NEAR(r.rss_dbm, -95.0, 1e-12);
      EXPECT_EQ(r.loss, LossReason::RetryLimit);
      EXPECT_EQ(r.lost_at, 1);
    }
  }
}

TEST(WifiModel, UndecodedBroadcastIsNotReceivedAtTheReceiver) {
  WifiConfig c = config(DsssRate::k11Mbps);
  c.fixed_rss_dbm = -95.0;
  c.preamble_detection = false;
  Harness h = make(c);
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(1, 0, 0));
  h.send(ms(0), 1, kBroadcastId, 100);
  h.run_until(ms(50));
  ASSERT_EQ(h.records.size(), 1u);
  EXPECT_EQ(h.records[0].loss, LossReason::NotReceived);
  EXPECT_EQ(h.records[0].lost_at, 2);
}

// A -- B -- C on a line, 45 m apart: A and C cannot sense each other (-89 dBm < -82 dBm) but both reach B.
TEST(WifiModel, HiddenSendersCollideCarrierSenseDefers) {
  auto run = [](const Vec3& c_pos) {
    Harness h = make(config(DsssRate::k11Mbps), 5);
    h.add(1, Vec3(-45, 0, 0));
    h.add(2, Vec3(0, 0, 0));
    h.add(3, c_pos);
    for (int i = 0; i < 50; ++i) {
      h.send(ms(20 * i), 1, kBroadcastId, 1014);
      h.send(ms(20 * i) + Duration::us(100), 3, kBroadcastId, 1014);  // starts while A is on the air
    }
    h.finish(ms(1100));
    return std::make_pair(h.delivered(1, 2), h.delivered(3, 2));
  };
  const auto [hidden_a, hidden_c] = run(Vec3(45, 0, 0));
  EXPECT_LE(hidden_a, 2u);
  EXPECT_LE(hidden_c, 2u);
  // C next to A hears it, defers, and both get through
  const auto [near_a, near_c] = run(Vec3(-45, 5, 0));
  EXPECT_GE(near_a, 48u);
  EXPECT_GE(near_c, 48u);
}

// C hears A's data (and its NAV) but not B's ACK; without the NAV C's backoff would often hit the ACK.
TEST(WifiModel, NavProtectsTheAck) {
  Harness h = make(config(DsssRate::k11Mbps), 11);
  h.add(1, Vec3(0, 0, 0));    // A
  h.add(2, Vec3(40, 0, 0));   // B
  h.add(3, Vec3(-40, 0, 0));  // C: -78.7 dBm from A, -87.8 dBm from B
  for (int i = 0; i < 100; ++i) {
    h.send(ms(20 * i), 1, 2, 1014);
    h.send(ms(20 * i) + Duration::us(300), 3, kBroadcastId, 200);
  }
  h.finish(ms(2100));
  EXPECT_EQ(h.delivered(1, 2), 100u);
  EXPECT_EQ(h.model().counters(1)->data_tx_packets, 100u);  // no ACK was lost
  EXPECT_EQ(h.delivered(3, 1), 100u);
}

// B hears weak C first and strong A 2 us later, within C's 4 us preamble-detection window: B switches to A
// (ns-3's preamble-detection packet switch) and decodes it despite C; A and C cannot sense each other.
TEST(WifiModel, StrongerPreambleWithinDetectionWindowWins) {
  Harness h = make(config(DsssRate::k11Mbps), 17);
  h.add(1, Vec3(5, 0, 0));    // A: -51.6 dBm at B
  h.add(2, Vec3(0, 0, 0));    // B
  h.add(3, Vec3(-48, 0, 0));  // C: -81.1 dBm at B, -82.4 dBm at A
  for (int i = 0; i < 50; ++i) {
    h.send(ms(20 * i), 3, kBroadcastId, 1014);
    h.send(ms(20 * i) + Duration::us(2), 1, kBroadcastId, 1014);
  }
  h.finish(ms(1100));
  EXPECT_EQ(h.delivered(1, 2), 50u);
  EXPECT_EQ(h.delivered(3, 2), 0u);
}

// A reception that fails makes the receiver wait EIFS (SIFS + 1 Mb/s ACK + DIFS = 364 us) instead of DIFS.
TEST(WifiModel, EifsAfterFailedReception) {
  WifiConfig c = config(DsssRate::k11Mbps);
  c.preamble_detection = false;  // B synchronises to A's -90 dBm frame and fails to decode it
  Harness h = make(c, 23);
  h.add(1, Vec3(0, 0, 0));    // A
  h.add(2, Vec3(95, 0, 0));   // B
  h.add(3, Vec3(100, 0, 0));  // C, next to B, observes B's frames
  const Duration frame = dsss_frame_duration(1078, DsssRate::k11Mbps);
  std::vector<SimTime> rounds;
  for (int i = 0; i < 40; ++i) {
    rounds.push_back(ms(20 * i));
    h.send(ms(20 * i), 1, kBroadcastId, 1014);
    h.send(ms(20 * i) + Duration::us(100), 2, kBroadcastId, 1014);  // queued while A's frame arrives
  }
  h.finish(ms(900));
  size_t seen = 0;
  for (const auto& d : h.deliveries) {
    if (d.src != 2 || d.dst != 3) continue;
    seen++;
    const SimTime round = rounds[static_cast<size_t>(d.tx_time.count_ns() / Duration::ms(20).count_ns())];
    const SimTime a_end_at_b = round + kDifs + frame + propagation_delay(95.0);
    EXPECT_GE(d.rx_time - frame, a_end_at_b + eifs_minus_difs() + kDifs);
  }
  EXPECT_EQ(seen, 40u);
  EXPECT_EQ(h.delivered(1, 2), 0u);
}

TEST(WifiModel, QueueLimitAndMaxDelay) {
  Harness h = make(config(DsssRate::k1Mbps));
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(5, 0, 0));
  for (int i = 0; i < 600; ++i) h.send(ms(0), 1, kBroadcastId, 1014);
  h.run_until(ms(1));
  size_t lost_at_once = 0;
  for (const auto& r : h.records) {
    lost_at_once += !r.delivered();
    EXPECT_EQ(r.loss, LossReason::QueueOverflow);
    EXPECT_EQ(r.lost_at, 1);
  }
  EXPECT_EQ(lost_at_once, 100u);  // queue holds 500
  h.finish(ms(2000));
  ASSERT_EQ(h.records.size(), 600u);
  size_t too_old = 0;
  for (const auto& r : h.records) too_old += r.loss == LossReason::QueueTimeout;
  EXPECT_EQ(too_old + h.deliveries.size() + 100u, 600u);
  // ~9.2 ms per 1 Mb/s frame: only those reaching the head within 500 ms are sent
  EXPECT_GE(h.deliveries.size(), 50u);
  EXPECT_LE(h.deliveries.size(), 56u);
  for (const auto& d : h.deliveries) EXPECT_LE(d.rx_time - d.tx_time, Duration::ms(500) + dsss_frame_duration(1078, DsssRate::k1Mbps) + Duration::ms(1));
  EXPECT_EQ(h.model().counters(1)->data_tx_packets, h.deliveries.size());
}

TEST(WifiModel, BadAddressesAreLost) {
  Harness h = make(config(DsssRate::k2Mbps));
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(5, 0, 0));
  h.send(ms(0), 1, 77, 10);
  h.send(ms(0), 1, 1, 10);
  h.send(ms(0), 9, kBroadcastId, 10);
  h.finish(ms(100));
  EXPECT_TRUE(h.deliveries.empty());
  EXPECT_EQ(h.records.size(), 4u);
  for (const auto& r : h.records) EXPECT_EQ(r.loss, LossReason::NoSuchNode);
  EXPECT_EQ(h.model().counters(1)->data_tx_packets, 0u);
}

TEST(WifiModel, FinishReportsPendingAsLost) {
  Harness h = make(config(DsssRate::k1Mbps));
  h.add(1, Vec3(0, 0, 0));
  h.add(2, Vec3(5, 0, 0));
  h.add(3, Vec3(0, 5, 0));
  for (int i = 0; i < 5; ++i) h.send(ms(0), 1, kBroadcastId, 1014);
  h.finish(ms(20));  // two frames done (~9 ms each), one on the air, two queued
  ASSERT_EQ(h.records.size(), 10u);
  std::set<std::pair<uint64_t, MavId>> seen;
  size_t delivered = 0;
  for (const auto& r : h.records) {
    EXPECT_TRUE(seen.insert({r.packet_id, r.dst}).second);
    delivered += r.delivered();
    EXPECT_EQ(r.loss, r.delivered() ? LossReason::None : LossReason::InFlight);
  }
  EXPECT_EQ(delivered, h.deliveries.size());
  EXPECT_EQ(delivered, 4u);
}

// A busy random swarm, run twice with one seed: identical output; every packet/receiver gets one final record.
TEST(WifiModel, DeterministicAndConsistentUnderLoad) {
  auto run = [](uint64_t seed) {
    WifiConfig c = config(DsssRate::k11Mbps);
    Harness h = make(c, seed);
    Rng traffic(99);
    std::vector<Vec3> pos;
    for (MavId id = 1; id <= 12; ++id) {
      pos.emplace_back(traffic.uniform(0, 120), traffic.uniform(0, 120), -traffic.uniform(10, 40));
      h.add(id, pos.back());
    }
    size_t targets = 0;
    for (int tick = 0; tick < 300; ++tick) {
      const SimTime t = ms(10 * tick);
      for (MavId id = 1; id <= 12; ++id) {
        if (traffic.uniform() < 0.25) {
          const MavId dst = traffic.uniform() < 0.5 ? kBroadcastId : static_cast<MavId>(1 + traffic.below(12));
          h.send(t, id, dst, 20 + traffic.below(1400));
          targets += dst == kBroadcastId ? 11 : 1;
        }
        // drift so that link budgets change between frames
        NodeState s;
        pos[id - 1].x() += 0.05;
        s.position_ned_m = pos[id - 1];
        h.model().update_node(id, s);
      }
    }
    h.finish(ms(3200));
    return std::make_pair(std::move(h), targets);
  };
  auto [a, targets] = run(42);
  auto [b, targets_b] = run(42);
  ASSERT_EQ(a.records.size(), targets);
  ASSERT_EQ(a.deliveries.size(), b.deliveries.size());
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.deliveries.size(); ++i) {
    const auto &x = a.deliveries[i], &y = b.deliveries[i];
    EXPECT_EQ(std::tie(x.packet_id, x.src, x.dst, x.rx_time), std::tie(y.packet_id, y.src, y.dst, y.rx_time));
    EXPECT_EQ(x.rss_dbm, y.rss_dbm);
    EXPECT_EQ(x.snr_db, y.snr_db);
    if (i > 0) {
      EXPECT_LE(a.deliveries[i - 1].rx_time, x.rx_time);
    }
  }
  std::set<std::pair<uint64_t, MavId>> seen;
  size_t delivered = 0, near = 0, near_delivered = 0, far_delivered = 0;
  for (size_t i = 0; i < a.records.size(); ++i) {
    const auto &x = a.records[i], &y = b.records[i];
    EXPECT_EQ(std::tie(x.packet_id, x.dst, x.rx_time), std::tie(y.packet_id, y.dst, y.rx_time));
    EXPECT_TRUE(seen.insert({x.packet_id, x.dst}).second);
    delivered += x.delivered();
    if (x.distance_m < 40.0) {
      near++;
      near_delivered += x.delivered();
    }
    if (x.distance_m > 53.0) far_delivered += x.delivered();
  }
  EXPECT_EQ(delivered, a.deliveries.size());
  // ~25 % airtime with many hidden pairs (the 51.5 m gate/CCA range, interference down to -100.6 dBm) and
  // tick-synchronised submits (same-tick first frames collide after DIFS): links inside the gate range mostly
  // work (measured 64 %), none beyond it
  ASSERT_GT(near, 200u);
  EXPECT_GT(static_cast<double>(near_delivered) / static_cast<double>(near), 0.5);
  EXPECT_LT(near_delivered, near);  // some collisions / drops
  EXPECT_EQ(far_delivered, 0u);
  // another seed gives another run
  auto [c, targets_c] = run(43);
  bool differs = c.deliveries.size() != a.deliveries.size();
  for (size_t i = 0; !differs && i < a.deliveries.size(); ++i) differs = a.deliveries[i].rx_time != c.deliveries[i].rx_time;
  EXPECT_TRUE(differs);
}

TEST(WifiConfig, FromSettings) {
  Settings s("network");
  s.set("rate", "DsssRate5_5Mbps", "w.yaml:2");
  s.set("propagation", "friis", "w.yaml:3");
  s.set("frequency_hz", "2.412e9", "w.yaml:4");
  s.set("noise_bandwidth_mhz", "22", "w.yaml:5");
  s.set("preamble_detection", "false", "w.yaml:6");
  s.set("fixed_rss_dbm", "-90", "w.yaml:7");
  s.set("rx_gain_db", "-10", "w.yaml:8");
  s.set("queue_limit_packets", "64", "w.yaml:9");
  s.set("ack_rate", "basic", "w.yaml:10");
  KeyUse use;
  const Settings view = s.tracked_by(use);
  const WifiConfig c = wifi_config_from_settings(view);
  EXPECT_NO_THROW(view.reject_unused());
  EXPECT_EQ(c.rate, DsssRate::k5_5Mbps);
  EXPECT_EQ(c.propagation.kind, PropagationKind::Friis);
  EXPECT_EQ(c.propagation.frequency_hz, 2.412e9);
  EXPECT_EQ(c.noise_bandwidth_hz, 22e6);
  EXPECT_FALSE(c.preamble_detection);
  EXPECT_EQ(c.fixed_rss_dbm, -90.0);
  EXPECT_EQ(c.rx_gain_db, -10.0);
  EXPECT_EQ(c.queue_limit_packets, 64u);
  EXPECT_EQ(c.ack_rate, AckRate::Basic1And2);
  // defaults are ns-3.37's
  const WifiConfig d = wifi_config_from_settings(Settings("network"));
  EXPECT_EQ(d.propagation.kind, PropagationKind::LogDistance);
  EXPECT_EQ(d.propagation.reference_loss_db, 46.6777);
  EXPECT_TRUE(d.preamble_detection);
  EXPECT_EQ(d.tx_power_dbm, 16.0206);
  EXPECT_FALSE(d.fixed_rss_dbm.has_value());
  EXPECT_EQ(d.ack_rate, AckRate::SameAsData);
  EXPECT_EQ(d.retry_limit, 7);
  EXPECT_EQ(d.queue_limit_packets, 500u);
  EXPECT_EQ(d.queue_max_delay, Duration::ms(500));

  Settings bad_rate("network");
  bad_rate.set("rate", "54", "w.yaml:2");
  EXPECT_THROW((void)wifi_config_from_settings(bad_rate), ConfigError);
  Settings wrong_model("network");
  wrong_model.set("propagation", "friis", "w.yaml:2");
  wrong_model.set("exponent", "2", "w.yaml:3");
  try {
    (void)wifi_config_from_settings(wrong_model);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("w.yaml:3: field 'exponent'"), std::string::npos);
  }
  Settings bad_prop("network");
  bad_prop.set("propagation", "two-ray", "w.yaml:2");
  EXPECT_THROW((void)wifi_config_from_settings(bad_prop), ConfigError);
}

}  // namespace
}  // namespace skyweave::net

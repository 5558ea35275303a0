// Loss attribution in the ns-3 backend: every lost packet record names why and where it was dropped, read
// from ns-3's drop traces (WifiMac, ARP, IPv4) or from the source's failed send.
#include <gtest/gtest.h>

#include "ns3_test_support.hpp"

namespace skyweave::net_ns3 {
namespace {

using net::LossReason;
using net::PacketRecord;
using testing::at;
using testing::Harness;
using testing::packet_of;

SimTime s(double v) { return SimTime() + Duration::from_seconds(v); }

// Node 2 is 2 km away (far beyond the ~100 m range of the defaults), node 3 at 10 m.
Harness far_pair(const testing::KeyValues& kv) {
  Harness h(kv);
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(0, 2000));
  h.model->add_node(3, at(0, 10));
  return h;
}

const PacketRecord& only_record(const Harness& h) {
  EXPECT_EQ(h.records.size(), 1u);
  return h.records.at(0);
}

TEST(Ns3LossReason, UnicastBeyondRangeWithStaticArpHitsTheRetryLimitAtTheSender) {
  Harness h = far_pair({{"arp", "static"}, {"loss_timeout_s", "5"}});
  h.submit(packet_of(1, 1, 2, s(0), 20));
  h.run_until(s(6), Duration::ms(100));
  const PacketRecord& r = only_record(h);
  EXPECT_FALSE(r.delivered());
  EXPECT_EQ(r.loss, LossReason::RetryLimit);
  EXPECT_EQ(r.lost_at, 1);
}

TEST(Ns3LossReason, UnicastBeyondRangeWithDynamicArpFailsToResolve) {
  Harness h = far_pair({{"arp", "dynamic"}, {"loss_timeout_s", "5"}});
  h.submit(packet_of(1, 1, 2, s(0), 20));
  h.run_until(s(6), Duration::ms(100));
  const PacketRecord& r = only_record(h);
  EXPECT_EQ(r.loss, LossReason::ArpFailed);
  EXPECT_EQ(r.lost_at, 1);
}

TEST(Ns3LossReason, OlsrWithoutARouteFallsBackToTheSubnetRouteAndArpFails) {
  // ns-3's static routing (below OLSR in the list) still has the on-link 10.1/16 route
  Harness h = far_pair({{"routing", "olsr"}, {"loss_timeout_s", "5"}});
  h.run_until(s(10), Duration::ms(100));  // OLSR has learnt its one neighbour (3), not 2
  h.submit(packet_of(1, 1, 2, s(10), 20));
  h.run_until(s(16), Duration::ms(100));
  const PacketRecord& r = only_record(h);
  EXPECT_EQ(r.loss, LossReason::ArpFailed);
  EXPECT_EQ(r.lost_at, 1);
}

TEST(Ns3LossReason, AodvRouteDiscoveryThatFindsNothingIsNoRoute) {
  Harness h = far_pair({{"routing", "aodv"}, {"loss_timeout_s", "60"}});
  h.run_until(s(5), Duration::ms(100));
  h.submit(packet_of(1, 1, 2, s(5), 20));
  h.run_until(s(70), Duration::ms(100));
  const PacketRecord& r = only_record(h);
  EXPECT_EQ(r.loss, LossReason::NoRoute);
  EXPECT_EQ(r.lost_at, 1);
}

TEST(Ns3LossReason, BroadcastNotDecodedIsLostAtEachReceiverThatMissedIt) {
  Harness h = far_pair({{"loss_timeout_s", "2"}});
  h.submit(packet_of(1, 1, kBroadcastId, s(0), 20));
  h.run_until(s(3), Duration::ms(100));
  ASSERT_EQ(h.records.size(), 2u);
  for (const PacketRecord& r : h.records) {
    if (r.dst == 3) {
      EXPECT_TRUE(r.delivered());
      EXPECT_EQ(r.loss, LossReason::None);
    } else {
      EXPECT_EQ(r.loss, LossReason::NotReceived);
      EXPECT_EQ(r.lost_at, 2);
    }
  }
}

TEST(Ns3LossReason, FullQueuesOverflowAndCoDelDropsWhatWaitedTooLong) {
  // 2 km away every frame takes 7 attempts (~50 ms); 20 packets at once meet a 5-packet MAC queue and a
  // 5-packet FqCoDel queue disc above it: 10 overflow at once, CoDel sheds some of the waiting ones
  Harness h = far_pair({{"arp", "static"},
                        {"queue_limit_packets", "5"},
                        {"attributes.ns3::FqCoDelQueueDisc::MaxSize", "5p"},
                        {"loss_timeout_s", "5"}});
  for (uint64_t id = 1; id <= 20; ++id) h.submit(packet_of(id, 1, 2, s(0), 20));
  h.run_until(s(6), Duration::ms(100));
  ASSERT_EQ(h.records.size(), 20u);
  size_t overflow = 0, retry = 0, waited = 0;
  for (const PacketRecord& r : h.records) {
    EXPECT_FALSE(r.delivered());
    EXPECT_EQ(r.lost_at, 1);
    overflow += r.loss == LossReason::QueueOverflow;
    retry += r.loss == LossReason::RetryLimit;
    waited += r.loss == LossReason::QueueTimeout;
  }
  EXPECT_EQ(overflow, 10u);
  EXPECT_GE(retry, 5u);
  EXPECT_EQ(overflow + retry + waited, 20u);
}

TEST(Ns3LossReason, StillTravellingAtTheEndIsInFlightAndUnknownDestinationIsNamed) {
  Harness h = far_pair({});
  h.submit(packet_of(1, 1, 3, s(0), 20));
  h.submit(packet_of(2, 1, 99, s(0), 20));
  h.model->finish(s(0), h.records);
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_EQ(h.records[0].loss, LossReason::InFlight);
  EXPECT_EQ(h.records[1].loss, LossReason::NoSuchNode);
  EXPECT_EQ(h.records[1].dst, 99);
}

}  // namespace
}  // namespace skyweave::net_ns3

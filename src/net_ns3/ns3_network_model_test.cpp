#include "skyweave/net_ns3/ns3_network_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "ns3_test_support.hpp"

namespace skyweave::net_ns3 {
namespace {

using net::Delivery;
using net::Packet;
using net::PacketRecord;
using testing::at;
using testing::Harness;
using testing::packet_of;

SimTime ms(int64_t v) { return SimTime() + Duration::ms(v); }

// 16.0206 dBm - (46.6777 dB + 30 log10(10 m)) with ns-3's default LogDistance model
constexpr double kRss10mDbm = 16.0206 - 46.6777 - 30.0;
// thermal noise over ns-3's 20 MHz DSSS noise bandwidth (DsssPhy::GetRxChannelWidth) + 7 dB noise figure
constexpr double kNoiseDbm = -93.97;

TEST(Ns3NetworkModel, TwoNodesTenMetresBroadcastAndUnicast) {
  Harness h({});
  EXPECT_EQ(h.model->name(), "ns3");
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(10, 0));
  h.advance(ms(100));

  const Packet bcast = packet_of(1, 1, kBroadcastId, ms(100), 100);
  h.submit(bcast);
  h.advance(ms(200));
  ASSERT_EQ(h.deliveries.size(), 1u);
  const Delivery& d = h.deliveries[0];
  EXPECT_EQ(d.packet_id, 1u);
  EXPECT_EQ(d.src, 1);
  EXPECT_EQ(d.dst, 2);
  EXPECT_EQ(d.tx_time, ms(100));
  EXPECT_GT(d.rx_time, d.tx_time);
  EXPECT_LT(d.rx_time - d.tx_time, Duration::ms(5));  // ~1.4 ms of air time at 1 Mb/s plus backoff
  EXPECT_EQ(*d.payload, *bcast.payload);
  EXPECT_NEAR(d.rss_dbm, kRss10mDbm, 0.01);
  EXPECT_NEAR(d.snr_db, kRss10mDbm - kNoiseDbm, 0.05);
  EXPECT_EQ(d.hops, 1);
  ASSERT_EQ(h.records.size(), 1u);
  EXPECT_EQ(h.records[0].dst, 2);
  EXPECT_EQ(h.records[0].size_bytes, 100u);
  EXPECT_EQ(h.records[0].rx_time, d.rx_time);
  EXPECT_NEAR(h.records[0].distance_m, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(h.records[0].rss_dbm, d.rss_dbm);

  // unicast the other way: needs ARP first, still well inside 100 ms
  h.submit(packet_of(2, 2, 1, ms(200), 50));
  h.advance(ms(300));
  ASSERT_EQ(h.deliveries.size(), 2u);
  EXPECT_EQ(h.deliveries[1].dst, 1);
  EXPECT_EQ(h.deliveries[1].src, 2);
  EXPECT_GT(h.deliveries[1].rx_time, ms(200));
  EXPECT_NEAR(h.deliveries[1].rss_dbm, kRss10mDbm, 0.01);
  EXPECT_EQ(h.deliveries[1].hops, 1);
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_TRUE(h.records[1].delivered());

  // counters: one data MPDU each way (24 MAC + 8 LLC + 20 IP + 8 UDP + 22 skyweave + payload + 4 FCS)
  const auto c1 = h.model->counters(1);
  const auto c2 = h.model->counters(2);
  ASSERT_TRUE(c1.has_value() && c2.has_value());
  EXPECT_EQ(c1->data_tx_packets, 1u);
  EXPECT_EQ(c1->data_tx_bytes, 24u + 8 + 20 + 8 + 22 + 100 + 4);
  EXPECT_EQ(c2->data_tx_packets, 1u);
  EXPECT_EQ(c2->data_tx_bytes, 24u + 8 + 20 + 8 + 22 + 50 + 4);
  EXPECT_EQ(c1->routing_tx_packets, 0u);
  EXPECT_FALSE(h.model->counters(99).has_value());

  std::vector<PacketRecord> rest;
  h.model->finish(ms(300), rest);
  EXPECT_TRUE(rest.empty());
}

TEST(Ns3NetworkModel, PacketSubmittedAtTIsNotDeliveredByAdvanceToT) {
  Harness h({});
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(10, 0));
  h.advance(ms(50));
  h.submit(packet_of(1, 1, kBroadcastId, ms(50), 20));
  h.advance(ms(50));  // zero-length step: the send runs, the frame is still in the air
  EXPECT_TRUE(h.deliveries.empty());
  EXPECT_TRUE(h.records.empty());
  h.advance(ms(60));
  ASSERT_EQ(h.deliveries.size(), 1u);
  EXPECT_GT(h.deliveries[0].rx_time, ms(50));
  EXPECT_LE(h.deliveries[0].rx_time, ms(60));
}

TEST(Ns3NetworkModel, LostPacketsAreRecordedAfterTimeoutInIdThenDstOrder) {
  Harness h({{"loss_timeout_s", "1"}});
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(10, 0));
  h.model->add_node(3, at(0, 500));  // far beyond the -82 dBm preamble gate (~51 m)
  h.advance(ms(100));
  h.submit(packet_of(7, 1, kBroadcastId, ms(100), 10));
  h.advance(ms(120));
  h.submit(packet_of(8, 2, kBroadcastId, ms(120), 10));
  h.advance(ms(500));
  ASSERT_EQ(h.deliveries.size(), 2u);
  ASSERT_EQ(h.records.size(), 2u);
  EXPECT_TRUE(h.records[0].delivered() && h.records[1].delivered());

  h.advance(ms(1099));
  EXPECT_EQ(h.records.size(), 2u);  // neither is 1 s old yet
  h.advance(ms(1120));
  ASSERT_EQ(h.records.size(), 4u);
  EXPECT_EQ(std::make_tuple(h.records[2].packet_id, h.records[2].dst), std::make_tuple(7u, 3));
  EXPECT_EQ(std::make_tuple(h.records[3].packet_id, h.records[3].dst), std::make_tuple(8u, 3));
  EXPECT_FALSE(h.records[2].delivered());
  EXPECT_NEAR(h.records[2].distance_m, 500.0, 1e-9);
  EXPECT_NEAR(h.records[3].distance_m, std::hypot(10.0, 500.0), 1e-9);

  // a packet still pending at the end is emitted by finish()
  h.submit(packet_of(9, 3, 1, ms(1120), 10));
  h.advance(ms(1200));
  std::vector<PacketRecord> rest;
  h.model->finish(ms(1200), rest);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].packet_id, 9u);
  EXPECT_FALSE(rest[0].delivered());
}

TEST(Ns3NetworkModel, SuccessFallsWithDistanceAtOneMbps) {
  // one sender, receivers at 50/150/175/200 m on different bearings; broadcasts need no ACKs, so the
  // receivers never transmit. 992 + 22 B = 1014 B UDP payload = the 1078 B MPDU of Pei & Henderson's validation.
  Harness h({{"preamble_detection", "false"}});
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(50, 0));
  h.model->add_node(3, at(0, 150));
  h.model->add_node(4, at(-175, 0));
  h.model->add_node(5, at(0, -200));
  constexpr int kPackets = 100;
  for (int k = 0; k < kPackets; ++k) {
    const SimTime t = ms(20 * k);
    h.advance(t);
    h.submit(packet_of(static_cast<uint64_t>(k + 1), 1, kBroadcastId, t, 992));
  }
  h.advance(ms(20 * kPackets + 100));
  const size_t n50 = h.delivered_to(2), n150 = h.delivered_to(3), n175 = h.delivered_to(4), n200 = h.delivered_to(5);
  std::printf("deliveries of %d at 50/150/175/200 m: %zu %zu %zu %zu\n", kPackets, n50, n150, n175, n200);
  EXPECT_EQ(n50, 100u);
  EXPECT_GE(n150, 90u);  // -95.9 dBm
  EXPECT_GE(n175, 15u);  // -97.95 dBm: the 50 % point
  EXPECT_LE(n175, 85u);
  EXPECT_LE(n200, 10u);  // -99.7 dBm
  for (const auto& d : h.deliveries) {
    const double dist = d.dst == 2 ? 50 : d.dst == 3 ? 150 : d.dst == 4 ? 175 : 200;
    EXPECT_NEAR(d.rss_dbm, 16.0206 - 46.6777 - 30 * std::log10(dist), 0.01);
  }

  // every (packet, receiver) pair ends up with exactly one record
  std::vector<PacketRecord> rest;
  h.model->finish(ms(20 * kPackets + 100), rest);
  EXPECT_EQ(h.records.size() + rest.size(), 4u * kPackets);
  EXPECT_EQ(h.records.size(), h.deliveries.size());
  for (size_t i = 1; i < rest.size(); ++i)
    EXPECT_LT(std::make_tuple(rest[i - 1].packet_id, rest[i - 1].dst), std::make_tuple(rest[i].packet_id, rest[i].dst));
}

using Fingerprint = std::vector<std::tuple<uint64_t, MavId, int64_t, double, int>>;

// five nodes on a 20 m circle, each unicasting to the next at the same instants: the first attempts collide
// and ns-3's random DCF backoffs decide the retransmissions
Fingerprint contention_run(uint64_t seed) {
  Harness h({}, seed);
  for (MavId id = 1; id <= 5; ++id) h.model->add_node(id, at(20.0 * std::cos(id), 20.0 * std::sin(id)));
  uint64_t next_id = 1;
  for (int k = 0; k < 20; ++k) {
    const SimTime t = ms(50 * k);
    h.advance(t);
    for (MavId id = 1; id <= 5; ++id) h.submit(packet_of(next_id++, id, static_cast<MavId>(id % 5 + 1), t, 200));
  }
  h.advance(ms(1100));
  Fingerprint f;
  for (const auto& d : h.deliveries) f.emplace_back(d.packet_id, d.dst, d.rx_time.count_ns(), d.rss_dbm, d.hops);
  return f;
}

TEST(Ns3NetworkModel, SameSeedGivesIdenticalDeliveries) {
  const Fingerprint a = contention_run(7);
  const Fingerprint b = contention_run(7);
  const Fingerprint c = contention_run(8);
  std::printf("contention run: %zu of 100 unicasts delivered\n", a.size());
  ASSERT_GT(a.size(), 80u);  // retries recover most collisions
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // the seed really reaches ns-3's random streams
}

std::vector<Delivery> five_broadcasts_at_10m(const testing::KeyValues& kv) {
  Harness h(kv);
  h.model->add_node(1, at(0, 0));
  h.model->add_node(2, at(10, 0));
  for (int k = 0; k < 5; ++k) {
    h.advance(ms(10 * k));
    h.submit(packet_of(static_cast<uint64_t>(k + 1), 1, kBroadcastId, ms(10 * k), 30));
  }
  h.advance(ms(100));
  return h.deliveries;
}

TEST(Ns3NetworkModel, AttributesFromSettingsReachNs3) {
  const auto minus10 = five_broadcasts_at_10m({{"attributes.ns3::WifiPhy::RxGain", "-10"}});
  ASSERT_EQ(minus10.size(), 5u);
  EXPECT_NEAR(minus10[0].rss_dbm, kRss10mDbm - 10.0, 0.01);
  // -90.7 dBm is below the -82 dBm preamble gate: the link dies
  EXPECT_TRUE(five_broadcasts_at_10m({{"attributes.ns3::WifiPhy::RxGain", "-30"}}).empty());
  // ... unless the gate is lowered (SNR is only 3.3 dB here, under the 4 dB threshold too)
  EXPECT_EQ(five_broadcasts_at_10m({{"attributes.ns3::WifiPhy::RxGain", "-30"},
                                    {"attributes.ns3::ThresholdPreambleDetectionModel::MinimumRssi", "-101"},
                                    {"attributes.ns3::ThresholdPreambleDetectionModel::Threshold", "-6"}})
                .size(),
            5u);
}

TEST(Ns3NetworkModel, TypedKeysReachNs3) {
  const auto louder = five_broadcasts_at_10m({{"tx_power_dbm", "20"}, {"rx_gain_db", "-5"}, {"tx_gain_db", "1"}});
  ASSERT_EQ(louder.size(), 5u);
  EXPECT_NEAR(louder[0].rss_dbm, 20.0 + 1.0 - 5.0 - 46.6777 - 30.0, 0.01);
  const auto friis = five_broadcasts_at_10m({{"propagation", "friis"}, {"frequency_hz", "2.412e9"}});
  ASSERT_EQ(friis.size(), 5u);
  EXPECT_NEAR(friis[0].rss_dbm, 16.0206 - 40.095 - 20.0, 0.01);  // Friis at 2.412 GHz: 40.095 dB at 1 m
  const auto n2 = five_broadcasts_at_10m({{"exponent", "2"}, {"reference_loss_db", "40"}});
  ASSERT_EQ(n2.size(), 5u);
  EXPECT_NEAR(n2[0].rss_dbm, 16.0206 - 40.0 - 20.0, 0.01);
  EXPECT_NEAR(n2[0].snr_db, n2[0].rss_dbm - kNoiseDbm, 0.05);
  const auto quiet = five_broadcasts_at_10m({{"noise_figure_db", "10"}});
  ASSERT_EQ(quiet.size(), 5u);
  EXPECT_NEAR(quiet[0].snr_db, kRss10mDbm - kNoiseDbm - 3.0, 0.05);
}

TEST(Ns3NetworkModel, SimultaneousSendsCollideUnlessJittered) {
  // five nodes in a 20 m circle broadcast in the same tick, 20 rounds: DCF sends at once on an idle medium
  auto delivered = [](const std::string& jitter) {
    Harness h({{"tx_jitter_s", jitter}});
    for (MavId id = 1; id <= 5; ++id) h.model->add_node(id, at(20.0 * std::cos(id), 20.0 * std::sin(id)));
    uint64_t next_id = 1;
    for (int k = 0; k < 20; ++k) {
      h.advance(ms(50 * k));
      for (MavId id = 1; id <= 5; ++id) h.submit(packet_of(next_id++, id, kBroadcastId, ms(50 * k), 100));
    }
    h.advance(ms(1100));
    for (const auto& d : h.deliveries) EXPECT_GT(d.rx_time, d.tx_time);
    return h.deliveries.size();
  };
  const size_t together = delivered("0");
  const size_t jittered = delivered("0.01");
  std::printf("broadcast deliveries of 400: %zu without jitter, %zu with 10 ms jitter\n", together, jittered);
  EXPECT_LT(together, 40u);
  EXPECT_GT(jittered, 300u);
}

TEST(Ns3NetworkModel, PositionUpdatesMoveTheNodes) {
  Harness h({});
  h.model->add_node(1, at(0, 0, -10));
  h.model->add_node(2, at(0, 0, -20));  // 10 m straight above (NED down -> ns-3 z up)
  h.advance(ms(10));
  h.submit(packet_of(1, 1, 2, ms(10), 10));
  h.advance(ms(50));
  h.model->update_node(1, at(0, 0, -10));
  h.model->update_node(2, at(0, 30, -10));  // 30 m east
  h.submit(packet_of(2, 1, 2, ms(50), 10));
  h.advance(ms(100));
  h.model->update_node(1, at(0, 0, -10));
  h.model->update_node(2, at(300, 0, -10));  // out of range
  h.submit(packet_of(3, 1, 2, ms(100), 10));
  h.advance(ms(200));
  ASSERT_EQ(h.deliveries.size(), 2u);
  EXPECT_NEAR(h.deliveries[0].rss_dbm, kRss10mDbm, 0.01);
  EXPECT_NEAR(h.deliveries[1].rss_dbm, 16.0206 - 46.6777 - 30 * std::log10(30.0), 0.01);
  std::vector<PacketRecord> rest;
  h.model->finish(ms(200), rest);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_NEAR(rest[0].distance_m, 300.0, 1e-9);  // distance at send time, after the update
}

TEST(Ns3NetworkModel, BadAttributesAreConfigErrorsWithLocation) {
  const RngStreams streams(1);
  auto message = [&](const std::string& key, const std::string& value) {
    try {
      make_ns3_network_model(testing::settings_of({{"rate", "11"}, {key, value}}), streams);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string unknown = message("attributes.ns3::WifiPhy::NoSuchThing", "1");
  EXPECT_NE(unknown.find("net.yaml:2"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("ns3::WifiPhy::NoSuchThing"), std::string::npos) << unknown;
  EXPECT_NE(message("attributes.ns3::NoSuchType::RxGain", "1").find("no TypeId"), std::string::npos);
  // SetDefault needs the declaring TypeId: say which one
  EXPECT_NE(message("attributes.ns3::YansWifiPhy::RxGain", "1").find("use ns3::WifiPhy::RxGain"), std::string::npos);
  // badly formatted values would abort inside ns-3: they are caught first
  EXPECT_NE(message("attributes.ns3::WifiPhy::RxGain", "loud").find("not a valid DoubleValue"), std::string::npos);
  EXPECT_NE(message("attributes.ns3::WifiPhy::RxGain", "-3 dB"), "");
  EXPECT_NE(message("attributes.ns3::dsdv::RoutingProtocol::PeriodicUpdateInterval", "2parsecs"), "");
  EXPECT_NE(message("attributes.ns3::OkumuraHataPropagationLossModel::Environment", "Rural"), "");
  EXPECT_NE(message("attributes.ns3::Ipv4L3Protocol::DefaultTtl", "300"), "");  // out of uint8_t range
  EXPECT_NE(message("attributes.ns3::RandomWalk2dMobilityModel::Bounds", "0|1|0|1").find("cannot be set"),
            std::string::npos);
  EXPECT_EQ(message("attributes.ns3::FqCoDelQueueDisc::MaxSize", "100p"), "");
  EXPECT_NE(message("attributes.ns3::FqCoDelQueueDisc::MaxSize", "100").find("not a valid QueueSizeValue"),
            std::string::npos);
  EXPECT_NE(message("attributes.ns3::FqCoDelQueueDisc::MaxSize", "lots"), "");
  EXPECT_EQ(message("attributes.ns3::OkumuraHataPropagationLossModel::Environment", "SubUrban"), "");
  EXPECT_EQ(message("attributes.ns3::dsdv::RoutingProtocol::PeriodicUpdateInterval", "2500ms"), "");
  // and the rejected defaults do not leak into the next model
  Harness ok({});
  ok.model->add_node(1, at(0, 0));
  ok.model->add_node(2, at(10, 0));
  ok.advance(ms(1));
  ok.submit(packet_of(1, 1, kBroadcastId, ms(1), 10));
  ok.advance(ms(20));
  ASSERT_EQ(ok.deliveries.size(), 1u);
  EXPECT_NEAR(ok.deliveries[0].rss_dbm, kRss10mDbm, 0.01);
}

TEST(Ns3NetworkModel, PcapNeedsTheRunFolder) {
  const RngStreams streams(1);
  try {
    (void)make_ns3_network_model(testing::settings_of({{"pcap", "true"}}), streams);
    FAIL() << "pcap: true without a run folder was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'pcap'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run folder"), std::string::npos) << e.what();
  }
}

TEST(Ns3NetworkModel, PcapFilesAreRadiotap) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "skyweave_ns3_pcap";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    Harness h({{"pcap", "true"}}, 1, dir.string());
    h.model->add_node(1, at(0, 0));
    h.model->add_node(2, at(10, 0));
    h.advance(ms(10));
    h.submit(packet_of(1, 1, kBroadcastId, ms(10), 40));
    h.advance(ms(50));
    ASSERT_EQ(h.deliveries.size(), 1u);
  }
  for (const char* name : {"ns3-0-0.pcap", "ns3-1-0.pcap"}) {
    std::ifstream in(dir / name, std::ios::binary);
    ASSERT_TRUE(in.good()) << name;
    uint8_t head[24] = {};
    in.read(reinterpret_cast<char*>(head), sizeof head);
    ASSERT_EQ(in.gcount(), 24);
    const uint32_t magic = head[0] | head[1] << 8 | head[2] << 16 | static_cast<uint32_t>(head[3]) << 24;
    const uint32_t linktype = head[20] | head[21] << 8 | head[22] << 16 | static_cast<uint32_t>(head[23]) << 24;
    EXPECT_EQ(magic, 0xa1b2c3d4u) << name;
    EXPECT_EQ(linktype, 127u) << name;                                     // DLT_IEEE802_11_RADIO
    EXPECT_GT(std::filesystem::file_size(dir / name), 24u + 16u) << name;  // at least one frame
  }
}

TEST(Ns3NetworkModelDeathTest, OnlyOneInstancePerProcess) {
  Harness first({});
  EXPECT_DEATH(make_ns3_network_model(testing::settings_of({}), first.streams), "only one ns-3 network model");
}

}  // namespace
}  // namespace skyweave::net_ns3

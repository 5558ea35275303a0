// Cross-model calibration: the built-in 802.11b model and the ns-3.37 backend
// get the same frames (broadcasts at a fixed RSS, preamble detection off, 992- and 7-byte application
// payloads = 1014- and 29-byte UDP payloads with skyweave's 22-byte wire header), and the RSS at 50 % and
// 90 % success must agree within 0.5 dB for every DSSS rate. Both are also checked against the thresholds of
// ns-3.37's DsssErrorRateModel with 20 MHz noise (1078-byte MPDU = N 8624 bits; 93-byte MPDU = N 744 bits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "skyweave/net/wifi_model.hpp"
#include "skyweave/net_ns3/ns3_network_model.hpp"

namespace skyweave::net_ns3 {
namespace {

using net::DsssRate;

constexpr int kPackets = 400;       // per RSS point: binomial sd 0.025 at 50 %, ~0.05 dB on a threshold
constexpr double kStep_db = 0.25;
constexpr Duration kGap = Duration::ms(12);  // > a 1 Mb/s 1078-byte frame (8.8 ms) + DIFS + backoff

struct Case {
  const char* rate;  // settings value
  DsssRate dsss;
  size_t app_bytes;
  double ref50_dbm, ref90_dbm;  // from the DsssErrorRateModel formulas, ns-3.37's 20 MHz noise, NF 7 dB
};

constexpr Case kCases[] = {
    {"1", DsssRate::k1Mbps, 992, -97.98, -97.13},  {"2", DsssRate::k2Mbps, 992, -93.44, -92.50},
    {"5.5", DsssRate::k5_5Mbps, 992, -90.83, -89.96}, {"11", DsssRate::k11Mbps, 992, -87.82, -86.95},
    {"1", DsssRate::k1Mbps, 7, -99.41, -98.27},    {"2", DsssRate::k2Mbps, 7, -95.07, -93.77},
    {"5.5", DsssRate::k5_5Mbps, 7, -92.31, -91.13},   {"11", DsssRate::k11Mbps, 7, -89.30, -88.12},
};

// kPackets broadcasts 1 -> 2, the way the engine drives a model (advance, then submit at that time)
double success(net::NetworkModel& model, size_t app_bytes) {
  net::NodeState a, b;
  b.position_ned_m = Vec3(0, 5, 0);
  model.add_node(1, a);
  model.add_node(2, b);
  auto payload = std::make_shared<const std::vector<uint8_t>>(app_bytes, 0x42);
  std::vector<net::Delivery> deliveries;
  std::vector<net::PacketRecord> records;
  SimTime t;
  for (int k = 0; k < kPackets; ++k) {
    model.advance_to(t, deliveries, records);
    model.submit(net::Packet{static_cast<uint64_t>(k + 1), 1, kBroadcastId, payload, t});
    t += kGap;
  }
  model.advance_to(t + Duration::ms(100), deliveries, records);
  model.finish(t + Duration::ms(100), records);
  size_t got = 0;
  for (const auto& d : deliveries) got += d.src == 1 && d.dst == 2;
  return static_cast<double>(got) / kPackets;
}

double ns3_success(const Case& c, double rss_dbm, uint64_t seed) {
  Settings s("network");
  s.set("rate", c.rate, "test");
  s.set("fixed_rss_dbm", std::to_string(rss_dbm), "test");
  s.set("preamble_detection", "false", "test");
  auto model = make_ns3_network_model(s, RngStreams(seed));
  return success(*model, c.app_bytes);
}

double wifi_success(const Case& c, double rss_dbm, uint64_t seed) {
  net::WifiConfig w;  // default header_bytes = 22: the same UDP datagram as the ns-3 backend sends
  w.rate = c.dsss;
  w.fixed_rss_dbm = rss_dbm;
  w.preamble_detection = false;
  auto model = net::make_wifi_model(w, RngStreams(seed));
  return success(*model, c.app_bytes);
}

// Pool-adjacent-violators: the non-decreasing fit of the measured points (removes binomial wiggles).
std::vector<double> isotonic(const std::vector<double>& y) {
  std::vector<double> value, weight;
  for (double v : y) {
    value.push_back(v);
    weight.push_back(1.0);
    while (value.size() > 1 && value[value.size() - 2] > value.back()) {
      const double w = weight[weight.size() - 2] + weight.back();
      const double m = (value[value.size() - 2] * weight[weight.size() - 2] + value.back() * weight.back()) / w;
      value.pop_back();
      weight.pop_back();
      value.back() = m;
      weight.back() = w;
    }
  }
  std::vector<double> out;
  for (size_t i = 0; i < value.size(); ++i) out.insert(out.end(), static_cast<size_t>(weight[i]), value[i]);
  return out;
}

// RSS where the fitted curve first reaches `target`, linearly interpolated; NaN if the sweep does not bracket it.
double crossing_dbm(const std::vector<double>& rss, const std::vector<double>& fitted, double target) {
  if (fitted.front() >= target) return NAN;
  for (size_t i = 1; i < fitted.size(); ++i)
    if (fitted[i] >= target) return rss[i - 1] + (target - fitted[i - 1]) / (fitted[i] - fitted[i - 1]) * (rss[i] - rss[i - 1]);
  return NAN;
}

struct Thresholds {
  double p50_dbm, p90_dbm;
};

template <class F>
Thresholds sweep(const Case& c, F&& success_at, uint64_t seed_base) {
  std::vector<double> rss, got;
  const double lo = c.ref50_dbm - 1.5, hi = c.ref90_dbm + 1.0;
  for (int i = 0; lo + kStep_db * i <= hi + 1e-9; ++i) {
    rss.push_back(lo + kStep_db * i);
    got.push_back(success_at(c, rss.back(), seed_base + static_cast<uint64_t>(i)));
  }
  const auto fitted = isotonic(got);
  return {crossing_dbm(rss, fitted, 0.5), crossing_dbm(rss, fitted, 0.9)};
}

TEST(CrossModelCalibration, SuccessVersusRssThresholdsAgreeWithinHalfADb) {
  std::printf("  rate  app B | wifi 50%%  ns-3 50%%  ref 50%% | wifi 90%%  ns-3 90%%  ref 90%%\n");
  uint64_t seed = 100;
  for (const Case& c : kCases) {
    const Thresholds w = sweep(c, wifi_success, seed);
    const Thresholds n = sweep(c, ns3_success, seed + 5000);
    seed += 100;
    std::printf("  %-5s %5zu | %8.2f  %8.2f  %7.2f | %8.2f  %8.2f  %7.2f\n", c.rate, c.app_bytes, w.p50_dbm, n.p50_dbm,
                c.ref50_dbm, w.p90_dbm, n.p90_dbm, c.ref90_dbm);
    SCOPED_TRACE(std::string(c.rate) + " Mb/s, " + std::to_string(c.app_bytes) + "-byte payload");
    for (double v : {w.p50_dbm, w.p90_dbm, n.p50_dbm, n.p90_dbm}) ASSERT_FALSE(std::isnan(v)) << "sweep does not bracket";
    EXPECT_NEAR(w.p50_dbm, n.p50_dbm, 0.5);
    EXPECT_NEAR(w.p90_dbm, n.p90_dbm, 0.5);
    // and both against the formulas (the reference's derived thresholds), ~5 sd of the estimate: catches a
    // 22 MHz noise width (0.41 dB) or a missing wire header on the short frames (0.2 dB)
    EXPECT_NEAR(w.p50_dbm, c.ref50_dbm, 0.25);
    EXPECT_NEAR(w.p90_dbm, c.ref90_dbm, 0.25);
    EXPECT_NEAR(n.p50_dbm, c.ref50_dbm, 0.25);
    EXPECT_NEAR(n.p90_dbm, c.ref90_dbm, 0.25);
    EXPECT_GT(w.p90_dbm, w.p50_dbm);
    EXPECT_GT(n.p90_dbm, n.p50_dbm);
  }
}

TEST(CrossModelCalibration, IsotonicFitAndCrossing) {
  const std::vector<double> rss = {-3, -2, -1, 0};
  const auto fitted = isotonic({0.1, 0.6, 0.4, 1.0});
  ASSERT_EQ(fitted.size(), 4u);
  EXPECT_DOUBLE_EQ(fitted[1], 0.5);
  EXPECT_DOUBLE_EQ(fitted[2], 0.5);
  EXPECT_DOUBLE_EQ(crossing_dbm(rss, fitted, 0.5), -2.0);
  EXPECT_DOUBLE_EQ(crossing_dbm(rss, fitted, 0.75), -0.5);
  EXPECT_TRUE(std::isnan(crossing_dbm(rss, fitted, 0.05)));
}

}  // namespace
}  // namespace skyweave::net_ns3
namespace skyweave::net_ns3 {
namespace {

// Transmissions per unicast that is never acknowledged (RSS far below sensitivity), and the delivery ratio of
// unicasts at a marginal RSS where one try succeeds ~10 % of the time (7 tries: ~52 %).
struct UnicastStats {
  double tx_per_packet;
  double delivered;
};

UnicastStats unicast_stats(net::NetworkModel& model, size_t app_bytes, int packets) {
  net::NodeState a, b;
  b.position_ned_m = Vec3(0, 5, 0);
  model.add_node(1, a);
  model.add_node(2, b);
  auto payload = std::make_shared<const std::vector<uint8_t>>(app_bytes, 0x42);
  std::vector<net::Delivery> deliveries;
  std::vector<net::PacketRecord> records;
  SimTime t;
  for (int k = 0; k < packets; ++k) {
    model.advance_to(t, deliveries, records);
    model.submit(net::Packet{static_cast<uint64_t>(k + 1), 1, 2, payload, t});
    t += Duration::ms(50);
  }
  model.advance_to(t + Duration::s(1), deliveries, records);
  return {static_cast<double>(model.counters(1)->data_tx_packets) / packets, static_cast<double>(deliveries.size()) / packets};
}

TEST(CrossModelCalibration, UnicastRetriesAgree) {
  for (const char* rss : {"-110", "-89.8", "-90.2"}) {
    Settings s("network");
    s.set("rate", "11", "test");
    s.set("fixed_rss_dbm", rss, "test");
    s.set("preamble_detection", "false", "test");
    const UnicastStats n = unicast_stats(*make_ns3_network_model(s, RngStreams(7)), 7, 4000);
    net::WifiConfig w;
    w.rate = DsssRate::k11Mbps;
    w.fixed_rss_dbm = std::stod(rss);
    w.preamble_detection = false;
    const UnicastStats b = unicast_stats(*net::make_wifi_model(w, RngStreams(7)), 7, 4000);
    std::printf("  RSS %s dBm: tx/packet wifi %.3f ns-3 %.3f, delivered wifi %.3f ns-3 %.3f\n", rss, b.tx_per_packet,
                n.tx_per_packet, b.delivered, n.delivered);
    SCOPED_TRACE(std::string("RSS ") + rss);
    if (std::string(rss) == "-110") {
      EXPECT_EQ(b.tx_per_packet, 7.0);  // never acknowledged: exactly MaxSsrc = 7 transmissions
      EXPECT_EQ(n.tx_per_packet, 7.0);
      EXPECT_EQ(b.delivered, 0.0);
      EXPECT_EQ(n.delivered, 0.0);
    } else {
      EXPECT_NEAR(b.delivered, n.delivered, 0.03);  // binomial sd of the difference ~0.01
      // measured: the built-in model needs ~2 % more tries (3.88 vs 3.78, 5.48 vs 5.40; sd ~0.04)
      EXPECT_NEAR(b.tx_per_packet, n.tx_per_packet, 0.2);
      EXPECT_GT(b.delivered, 0.3);
      EXPECT_LT(b.delivered, 0.95);
    }
  }
}

}  // namespace
}  // namespace skyweave::net_ns3
namespace skyweave::net_ns3 {
namespace {

// 60 MAVs scattered in a 300 m box: each broadcasts once, alone on the air; with the default preamble gate
// (-82 dBm ~ 51.5 m) reception is decided by distance alone, so both models must reach the same receivers.
std::vector<std::pair<uint64_t, MavId>> receivers(net::NetworkModel& model) {
  Rng rng(2024);
  for (MavId i = 1; i <= 60; ++i) {
    net::NodeState s;
    s.position_ned_m = Vec3(rng.uniform(0, 300), rng.uniform(0, 300), -rng.uniform(10, 100));
    model.add_node(i, s);
  }
  auto payload = std::make_shared<const std::vector<uint8_t>>(100, 0x42);
  std::vector<net::Delivery> deliveries;
  std::vector<net::PacketRecord> records;
  SimTime t;
  for (MavId i = 1; i <= 60; ++i) {
    model.advance_to(t, deliveries, records);
    model.submit(net::Packet{i, i, kBroadcastId, payload, t});
    t += Duration::ms(20);
  }
  model.advance_to(t + Duration::ms(100), deliveries, records);
  std::vector<std::pair<uint64_t, MavId>> out;
  for (const auto& d : deliveries) out.emplace_back(d.packet_id, d.dst);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CrossModelCalibration, BroadcastsReachTheSameReceivers) {
  const auto n = receivers(*make_ns3_network_model(Settings("network"), RngStreams(3)));
  const auto w = receivers(*net::make_wifi_model(net::WifiConfig{}, RngStreams(3)));
  std::printf("  receptions: wifi %zu ns-3 %zu\n", w.size(), n.size());
  EXPECT_GT(w.size(), 60u);
  EXPECT_EQ(w, n);
}

}  // namespace
}  // namespace skyweave::net_ns3

#include "skyweave/analysis/report_data.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace skyweave::analysis {
namespace {

PacketRow packet(uint64_t id, MavId src, MavId dst, double tx_s, std::optional<double> rx_s, double distance_m = 10,
                 std::optional<double> rss_dbm = std::nullopt, const std::string& loss = "") {
  PacketRow p;
  p.packet_id = id;
  p.src = src;
  p.dst = dst;
  p.size_bytes = 100;
  p.tx_time_s = tx_s;
  p.rx_time_s = rx_s;
  p.distance_m = distance_m;
  p.rss_dbm = rss_dbm;
  p.loss = loss;
  return p;
}

TEST(KeepExtremes, ShortSeriesAreKeptWhole) {
  const std::vector<double> v = {3, 1, 2};
  EXPECT_EQ(keep_extremes(v, 10), (std::vector<size_t>{0, 1, 2}));
}

TEST(KeepExtremes, ThinningKeepsEveryPeakAndDipInOrder) {
  std::vector<double> v(10'000);
  for (size_t i = 0; i < v.size(); ++i) v[i] = std::sin(static_cast<double>(i) / 50.0);
  v[1234] = 99;   // one-sample spike
  v[8765] = -42;  // one-sample dip
  const auto keep = keep_extremes(v, 100);
  EXPECT_LE(keep.size(), 100u);
  EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
  EXPECT_EQ(std::adjacent_find(keep.begin(), keep.end()), keep.end());
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep.back(), v.size() - 1);
  EXPECT_NE(std::find(keep.begin(), keep.end(), 1234u), keep.end());
  EXPECT_NE(std::find(keep.begin(), keep.end(), 8765u), keep.end());
  double kept_max = -INFINITY, kept_min = INFINITY;
  for (size_t i : keep) kept_max = std::max(kept_max, v[i]), kept_min = std::min(kept_min, v[i]);
  EXPECT_EQ(kept_max, 99);
  EXPECT_EQ(kept_min, -42);
}

TEST(KeepExtremes, NanIsNeverAnExtreme) {
  std::vector<double> v(1000, NAN);
  v[500] = 1;
  const auto keep = keep_extremes(v, 10);
  EXPECT_NE(std::find(keep.begin(), keep.end(), 500u), keep.end());
}

TEST(DelayCdf, LostPacketsAreInfinitelyLate) {
  const std::vector<PacketRow> packets = {packet(1, 1, 2, 0.0, 0.003), packet(2, 1, 2, 1.0, std::nullopt),
                                          packet(3, 1, 2, 2.0, 2.001), packet(4, 1, 2, 3.0, std::nullopt)};
  const auto cdf = delay_cdf(packets, 100);
  EXPECT_EQ(cdf.sent, 4u);
  EXPECT_EQ(cdf.delivered, 2u);
  ASSERT_EQ(cdf.delay_s.size(), 2u);
  EXPECT_NEAR(cdf.delay_s[0], 0.001, 1e-9);
  EXPECT_NEAR(cdf.delay_s[1], 0.003, 1e-9);
  EXPECT_DOUBLE_EQ(cdf.fraction[0], 0.25);
  EXPECT_DOUBLE_EQ(cdf.fraction[1], 0.5);  // plateaus at the delivery ratio, never 1
}

TEST(DelayCdf, ThinnedCurveKeepsItsEnds) {
  std::vector<PacketRow> packets;
  for (uint64_t i = 0; i < 10'000; ++i)
    packets.push_back(packet(i, 1, 2, 0.0, i % 10 == 0 ? std::nullopt : std::optional<double>(1e-4 * static_cast<double>(i))));
  const auto cdf = delay_cdf(packets, 50);
  EXPECT_LE(cdf.delay_s.size(), 51u);
  EXPECT_TRUE(std::is_sorted(cdf.delay_s.begin(), cdf.delay_s.end()));
  EXPECT_DOUBLE_EQ(cdf.fraction.back(), 0.9);
  EXPECT_NEAR(cdf.delay_s.back(), 0.9999, 1e-12);
  EXPECT_NEAR(cdf.delay_s.front(), 1e-4, 1e-12);
}

TEST(PerMavTraffic, BroadcastCountsOncePerSenderAndEachReceiverCountsItsOwn) {
  RunData run;
  // packet 1 broadcast by MAV 1 to 2 and 3 (delivered to 2 only), packet 2 from 3 to 1
  run.packets = {packet(1, 1, 2, 0.0, 0.01), packet(1, 1, 3, 0.0, std::nullopt), packet(2, 3, 1, 1.0, 1.02)};
  run.traffic = {{1, 500, 40, 5, 2}, {3, 100, 0, 1, 0}};
  const auto t = per_mav_traffic(run);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].mav, 1);
  EXPECT_EQ(t[0].app_sent, 1u);
  EXPECT_EQ(t[0].app_sent_bytes, 100u);
  EXPECT_EQ(t[0].app_received, 1u);
  EXPECT_TRUE(t[0].has_air);
  EXPECT_EQ(t[0].routing_tx_bytes, 40u);
  EXPECT_EQ(t[1].mav, 2);
  EXPECT_EQ(t[1].app_sent, 0u);
  EXPECT_EQ(t[1].app_received, 1u);
  EXPECT_FALSE(t[1].has_air);
  EXPECT_EQ(t[2].mav, 3);
  EXPECT_EQ(t[2].app_sent, 1u);
  EXPECT_EQ(t[2].app_received, 0u);
  EXPECT_EQ(t[2].data_tx_bytes, 100u);
}

TEST(DeliveryBins, CountsSentAndDeliveredPerBinAndSetsAsideMissingValues) {
  const std::vector<PacketRow> packets = {packet(1, 1, 2, 0, 0.1, 5, -60), packet(2, 1, 2, 0, std::nullopt, 7, -61.5),
                                          packet(3, 1, 2, 0, 0.1, 25, -80), packet(4, 1, 2, 0, std::nullopt, 120)};
  const auto by_d = delivery_bins(packets, [](const PacketRow& p) { return p.distance_m; }, 10);
  EXPECT_EQ(by_d.center, (std::vector<double>{5, 25, 125}));
  EXPECT_EQ(by_d.sent, (std::vector<uint64_t>{2, 1, 1}));
  EXPECT_EQ(by_d.delivered, (std::vector<uint64_t>{1, 1, 0}));
  const auto by_rss = delivery_bins(packets, [](const PacketRow& p) { return p.rss_dbm ? *p.rss_dbm : NAN; }, 5);
  EXPECT_EQ(by_rss.unbinned, 1u);
  EXPECT_EQ(by_rss.center, (std::vector<double>{-77.5, -62.5, -57.5}));
}

/// A minimal run folder: summary, events, packets, a telemetry.csv with an extra energy column.
struct TempRun {
  std::string dir = ::testing::TempDir() + "/sw-report-" + std::to_string(getpid());
  TempRun() {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/summary.json") << R"({"scenario":"t","sim_time_s":2,"network":{"model":"range"}})";
    std::ofstream(dir + "/events.csv") << "time_s,mav,event,detail\n0.1,1,ARM,GUIDED\n1.5,2,\"log, with comma\",x\n";
    std::ofstream(dir + "/packets.csv")
        << "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at\n"
        << "1,1,2,5,0.5,0.501,1,11.4,,,1,,\n2,1,2,5,1.5,,0,11.4,,,,out_of_range,\n";
  }
  ~TempRun() { std::filesystem::remove_all(dir); }
  void telemetry(const std::string& text) const { std::ofstream(dir + "/telemetry.csv") << text; }
};

constexpr const char* kTelemetryHeader =
    "time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn_m_s,ve_m_s,vd_m_s,roll_deg,pitch_deg,yaw_deg,mode,armed,current_a,energy_j\n";

TEST(ReportJson, HoldsEveryPlotsData) {
  const TempRun run;
  run.telemetry(std::string(kTelemetryHeader) +
                "0.0,1,43.0,-78.0,180,0,0,0,0,0,0,0,GUIDED,1,0.5,0\n"
                "0.0,2,43.0001,-78.0,180,0,0,0,0,0,0,0,GUIDED,1,0.4,0\n"
                "1.0,1,43.0,-78.0001,185,5,3,4,0,0,0,0,GUIDED,1,12.5,800\n"
                "1.0,2,43.0001,-78.0,182,2,0,0,-1,0,0,0,GUIDED,1,,700\n");
  const auto tel = load_telemetry(run.dir);
  EXPECT_EQ(tel.extra_columns, (std::vector<std::string>{"current_a", "energy_j"}));
  ASSERT_EQ(tel.mavs.size(), 2u);
  EXPECT_NEAR(tel.mavs.at(1).speed_m_s[1], 5.0, 1e-12);
  EXPECT_NEAR(tel.mavs.at(2).north_m[0], 11.1, 0.1);
  EXPECT_NEAR(tel.mavs.at(1).east_m[1], -8.1, 0.1);
  EXPECT_TRUE(std::isnan(tel.mavs.at(2).extra.at("current_a")[1]));

  const auto j = nlohmann::json::parse(report_json(load_run(run.dir), tel));
  EXPECT_EQ(j["mavs"], nlohmann::json::parse("[1,2]"));
  EXPECT_EQ(j["events"]["t"].size(), 2u);
  EXPECT_EQ(j["events"]["detail"][1], "x");
  ASSERT_EQ(j["quantities"].size(), 4u);  // altitude, speed, current_a, energy_j
  EXPECT_EQ(j["quantities"][2]["name"], "current_a");
  EXPECT_EQ(j["quantities"][2]["column"], true);
  EXPECT_FALSE(j["quantities"][0].contains("column"));
  EXPECT_EQ(j["quantities"][0]["mavs"][0]["v"], nlohmann::json::parse("[0,5]"));
  EXPECT_EQ(j["quantities"][0]["band"]["max"].back(), 5);
  EXPECT_EQ(j["paths"].size(), 2u);
  EXPECT_EQ(j["network"]["delay_cdf"]["fraction"], nlohmann::json::parse("[0.5]"));
  EXPECT_EQ(j["network"]["losses"]["reason"], nlohmann::json::parse(R"(["out_of_range"])"));
  EXPECT_EQ(j["network"]["traffic"]["app_sent"], nlohmann::json::parse("[2,0]"));
}

TEST(ReportJson, TelemetryWithoutEnergyColumnsHasOnlyAltitudeAndSpeed) {
  const TempRun run;
  run.telemetry("time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn_m_s,ve_m_s,vd_m_s,roll_deg,pitch_deg,yaw_deg,mode,armed\n"
                "0.0,1,43.0,-78.0,180,0,0,0,0,0,0,0,GUIDED,1\n");
  const auto j = nlohmann::json::parse(report_json(load_run(run.dir), load_telemetry(run.dir)));
  EXPECT_EQ(j["quantities"].size(), 2u);
}

TEST(LoadTelemetry, BadFilesNameFileLineAndColumn) {
  const TempRun run;
  auto error_of = [&](const std::string& text) {
    run.telemetry(text);
    try {
      load_telemetry(run.dir);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = run.dir + "/telemetry.csv";
  EXPECT_EQ(error_of(""), file + ": empty (no header line)");
  EXPECT_EQ(error_of("time_s,mav\n"), file + ":1: missing column 'lat_deg'");
  // make sanitize finding: a repeated extra column filled its series twice per row and the report read past t_s
  EXPECT_EQ(error_of(std::string(kTelemetryHeader).insert(std::string(kTelemetryHeader).size() - 1, ",current_a") +
                     "0.0,1,43.0,-78.0,180,0,0,0,0,0,0,0,GUIDED,1,0.5,0,0.5\n"),
            file + ":1: column 'current_a' appears twice (columns 15 and 17)");
  EXPECT_EQ(error_of(std::string(kTelemetryHeader) + "0.0,1,43.0,-78.0,180,0,0,0,0,0,0,0,GUIDED,1,0.5,0\n0.1,1,43.0,-7"),
            file + ":3: expected 16 columns, got 4");
  EXPECT_EQ(error_of(std::string(kTelemetryHeader) + "0.0,1,43.0x,-78.0,180,0,0,0,0,0,0,0,GUIDED,1,0.5,0\n"),
            file + ":2: column 'lat_deg': not a number: '43.0x'");
  std::filesystem::remove(file);
  try {
    load_telemetry(run.dir);
    ADD_FAILURE() << "no error for a missing telemetry.csv";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": cannot open (is this a skyweave run folder?)");
  }
}

}  // namespace
}  // namespace skyweave::analysis

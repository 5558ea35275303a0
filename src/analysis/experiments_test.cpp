#include "skyweave/analysis/experiments.hpp"
#include "skyweave/analysis/flight.hpp"
#include "skyweave/core/geo.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace skyweave::analysis {
namespace {

constexpr const char* kWifiAodv = R"({"model":"wifi","rate":"11","routing":"aodv"})";

/// A run folder under the test temp dir, removed when the test ends.
struct RunDir {
  std::string path;
  ~RunDir() { std::filesystem::remove_all(path); }
  operator const std::string&() const { return path; }
};

/// A run folder with the given file contents (below the header rows); summary.json names `network_json`.
RunDir make_run(const std::string& name, const std::string& events, const std::string& packets,
                     const std::string& traffic = "", const std::string& network_json = kWifiAodv) {
  const std::string dir = ::testing::TempDir() + "/sw-analysis-" + std::to_string(getpid()) + "-" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/summary.json") << R"({"scenario":"x","sim_time_s":100,"network":)" << network_json << "}";
  std::ofstream(dir + "/events.csv") << "time_s,mav,event,detail\n" << events;
  std::ofstream(dir + "/packets.csv") << "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at\n"
                                      << packets;
  if (!traffic.empty())
    std::ofstream(dir + "/traffic.csv") << "mav,data_tx_bytes,routing_tx_bytes,data_tx_packets,routing_tx_packets\n" << traffic;
  return RunDir{dir};
}

/// The lines of a file after its header.
std::vector<std::string> rows_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  if (!std::getline(in, line)) ADD_FAILURE() << path << ": missing or empty";
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

TEST(LinkAnalysis, GroupsProbesByStop) {
  const auto dir = make_run("link", "0.0,2,link_variant,broadcast\n1.0,2,stop_begin,0\n3.0,2,stop_end,0\n5.0,2,stop_begin,1\n7.0,2,stop_end,1\n",
                            "1,2,1,7,1.0,1.01,1,5.0,-60.0,,1\n"
                            "2,2,1,7,2.0,,0,5.0,-62.0,,\n"
                            "3,1,2,1,2.5,2.6,1,5.0,,,\n"  // READY from the receiver: not a probe
                            "4,2,1,7,5.0,5.01,1,10.0,-70.0,,1\n"
                            "5,2,1,7,6.0,6.01,1,10.0,-70.0,,1\n");
  const auto rows = analyse_link(load_run(dir));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].model, "wifi");
  EXPECT_EQ(rows[0].rate, "11");
  EXPECT_EQ(rows[0].variant, "broadcast");  // the sender said which
  EXPECT_EQ(rows[0].stop, 0);
  EXPECT_EQ(rows[0].sent, 2u);
  EXPECT_EQ(rows[0].received, 1u);
  EXPECT_DOUBLE_EQ(rows[0].distance_m, 5.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_rss_dbm, -61.0);
  EXPECT_EQ(rows[1].stop, 1);
  EXPECT_EQ(rows[1].sent, 2u);
  EXPECT_EQ(rows[1].received, 2u);
  EXPECT_DOUBLE_EQ(rows[1].distance_m, 10.0);
  EXPECT_DOUBLE_EQ(rows[1].mean_rss_dbm, -70.0);
  EXPECT_EQ(rows[1].rate, "11");
  write_link_csv(dir.path + "/link.csv", rows);
  EXPECT_EQ(rows_of(dir.path + "/link.csv"),
            (std::vector<std::string>{"wifi,11,broadcast,0,5.00,-61.00,2,1,0.5000",
                                      "wifi,11,broadcast,1,10.00,-70.00,2,2,1.0000"}));
}

TEST(LinkAnalysis, StopsAreHalfOpenAndAnOpenStopRunsToTheEnd) {
  // stop 0 is [10, 20); stop 1 never logged its end, so it lasts until sim_time_s (100)
  const auto dir = make_run("link-open", "10.0,3,stop_begin,0\n20.0,3,stop_end,0\n30.0,3,stop_begin,1\n",
                            "1,3,4,50,10.0,10.1,1,4.0,,,\n"
                            "2,3,4,50,19.9,,0,6.0,,,\n"
                            "3,3,4,50,20.0,20.1,1,50.0,,,\n"  // between the stops: in neither
                            "4,3,4,50,99.5,99.6,1,80.0,-90.5,,\n"
                            "5,3,4,50,60.0,,0,70.0,-91.5,,\n",
                            "", R"({"model":"range","radio":"802.15.4"})");
  const auto rows = analyse_link(load_run(dir));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].model, "range");
  EXPECT_EQ(rows[0].rate, "802.15.4");  // one PHY rate: the radio names it
  EXPECT_EQ(rows[0].variant, "unicast");  // no link_variant event: an older run, which sent unicast
  EXPECT_EQ(rows[0].sent, 2u);
  EXPECT_EQ(rows[0].received, 1u);
  EXPECT_DOUBLE_EQ(rows[0].distance_m, 5.0);  // mean over every probe sent, lost ones included
  EXPECT_TRUE(std::isnan(rows[0].mean_rss_dbm));  // no probe carried an RSS
  EXPECT_EQ(rows[1].sent, 2u);
  EXPECT_EQ(rows[1].received, 1u);
  EXPECT_DOUBLE_EQ(rows[1].distance_m, 75.0);
  EXPECT_DOUBLE_EQ(rows[1].mean_rss_dbm, -91.0);
  write_link_csv(dir.path + "/link.csv", rows);
  EXPECT_EQ(rows_of(dir.path + "/link.csv"), (std::vector<std::string>{"range,802.15.4,unicast,0,5.00,,2,1,0.5000",
                                                                   "range,802.15.4,unicast,1,75.00,-91.00,2,1,0.5000"}));
}

TEST(LinkAnalysis, RunWithoutStopsIsAConfigError) {
  const auto dir = make_run("link-none", "1.0,1,ARM,\n", "1,1,2,10,1.0,1.1,1,3.0,,,\n");
  EXPECT_THROW((void)analyse_link(load_run(dir)), ConfigError);
}

TEST(LinkAnalysis, AStopIndexThatIsNotAWholeNumberNamesTheFileAndEvent) {
  for (const char* bad : {"1x", "x", "", "-1", "99999999999"}) {
    const auto dir = make_run("link-bad", std::string("1.0,2,stop_begin,") + bad + "\n", "1,2,1,7,1.0,1.01,1,5.0,,,1\n");
    try {
      (void)analyse_link(load_run(dir));
      ADD_FAILURE() << "stop index '" << bad << "' was accepted";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("events.csv: stop_begin at 1 s: "), std::string::npos) << what;
      EXPECT_NE(what.find("column 'detail'"), std::string::npos) << what;
    }
  }
}

TEST(EndToEndAnalysis, RatesDelaysAndLostAsInfinite) {
  const auto dir = make_run("e2e", "", "1,1,7,100,10.0,10.05,1,200,,,6,,\n2,1,7,100,11.0,,0,200,,,,retry_limit,4\n"
                                       "3,1,7,100,12.0,12.02,1,200,,,6,,\n4,1,7,100,13.0,13.5,1,200,,,6,,\n",
                            "1,1000,50,10,5\n7,0,60,0,6\n");
  const auto e = analyse_end_to_end(load_run(dir), 1, 7);
  EXPECT_EQ(e.sent, 4u);
  EXPECT_EQ(e.received, 3u);
  EXPECT_DOUBLE_EQ(e.active_s, 4.0);
  EXPECT_DOUBLE_EQ(e.app_tx_bytes_per_s, 100.0);
  EXPECT_DOUBLE_EQ(e.app_rx_bytes_per_s, 75.0);
  EXPECT_DOUBLE_EQ(e.mac_tx_data_bytes_per_s, 250.0);
  ASSERT_EQ(e.delays_s.size(), 3u);
  EXPECT_NEAR(e.delays_s.front(), 0.02, 1e-9);
  EXPECT_NEAR(e.delay_quantile_s(0.0), 0.02, 1e-9);
  EXPECT_NEAR(e.delay_quantile_s(0.5), 0.05, 1e-9);
  EXPECT_NEAR(e.delay_quantile_s(1.0), 0.5, 1e-9);
  ASSERT_EQ(e.losses.size(), 1u);
  EXPECT_EQ(e.losses.begin()->first, std::make_pair(std::string("retry_limit"), MavId{4}));
  EXPECT_EQ(e.routing, "aodv");
  write_end_to_end(dir, "", e);
  EXPECT_EQ(rows_of(dir.path + "/throughput.csv"),
            (std::vector<std::string>{"aodv,4.0,4,3,0.7500,100.00,75.00,250.00,0.050000,0.050000,0.050000"}));
  EXPECT_EQ(rows_of(dir.path + "/timeseries.csv"), (std::vector<std::string>{"10,1,1,1,1", "11,1,0,2,1", "12,1,1,3,2", "13,1,1,4,3"}));
  EXPECT_EQ(rows_of(dir.path + "/overhead.csv"), (std::vector<std::string>{"1,1000,50,10,5", "7,0,60,0,6"}));
  EXPECT_EQ(rows_of(dir.path + "/losses.csv"), (std::vector<std::string>{"retry_limit,4,1,0.2500"}));
  // lost packets count as infinite delay: the CDF plateaus at the delivery ratio
  EXPECT_EQ(rows_of(dir.path + "/delay_cdf.csv"),
            (std::vector<std::string>{"0.020000,0.250000", "0.050000,0.500000", "0.500000,0.750000"}));
}

TEST(EndToEndAnalysis, OnlyThePairCountsAndArrivalsAreBinnedByTheirOwnSecond) {
  const auto dir = make_run("e2e-bins", "",
                            "1,2,5,64,0.5,1.2,1,30,,,2,,\n"
                            "2,5,2,64,0.6,0.7,1,30,,,2,,\n"  // the reverse direction: not this pair
                            "3,2,5,64,0.9,0.95,1,30,,,1,,\n"
                            "4,2,6,64,1.0,1.1,1,30,,,1,,\n"  // another destination
                            "5,2,5,64,2.1,,0,30,,,,,\n",     // lost without a recorded reason
                            "", R"({"model":"range"})");
  const auto e = analyse_end_to_end(load_run(dir), 2, 5);
  EXPECT_EQ(e.routing, "none");
  EXPECT_EQ(e.sent, 3u);
  EXPECT_EQ(e.received, 2u);
  EXPECT_NEAR(e.active_s, 2.6, 1e-12);  // first to last send, plus one second
  EXPECT_NEAR(e.app_tx_bytes_per_s, 3 * 64 / 2.6, 1e-9);
  EXPECT_NEAR(e.app_rx_bytes_per_s, 2 * 64 / 2.6, 1e-9);
  EXPECT_EQ(e.mac_tx_data_bytes_per_s, 0.0);  // no traffic.csv: unknown
  EXPECT_TRUE(e.traffic.empty());
  ASSERT_EQ(e.per_second.size(), 3u);
  EXPECT_EQ(e.per_second[0].t_s, 0.0);
  EXPECT_EQ(e.per_second[0].sent, 2u);
  EXPECT_EQ(e.per_second[0].received, 1u);  // 0.95; the 1.2 arrival belongs to second 1
  EXPECT_EQ(e.per_second[1].sent, 0u);
  EXPECT_EQ(e.per_second[1].received, 1u);
  EXPECT_EQ(e.per_second[2].sent, 1u);
  EXPECT_EQ(e.per_second[2].received, 0u);
  ASSERT_EQ(e.delays_s.size(), 2u);
  EXPECT_NEAR(e.delays_s[0], 0.05, 1e-9);  // sorted
  EXPECT_NEAR(e.delays_s[1], 0.7, 1e-9);
  write_end_to_end(dir, "case-", e);
  EXPECT_EQ(rows_of(dir.path + "/case-losses.csv"), (std::vector<std::string>{"unknown,,1,0.3333"}));
  EXPECT_EQ(rows_of(dir.path + "/case-timeseries.csv"), (std::vector<std::string>{"0,2,1,2,1", "1,0,1,2,2", "2,1,0,3,2"}));
  EXPECT_TRUE(rows_of(dir.path + "/case-overhead.csv").empty());
}

TEST(EndToEndAnalysis, NoPacketsForThePairIsAConfigErrorAndNoDelaysIsNaN) {
  const auto dir = make_run("e2e-none", "", "1,1,2,10,1.0,,0,5,,,,no_route,1\n");
  EXPECT_THROW((void)analyse_end_to_end(load_run(dir), 2, 1), ConfigError);
  const auto e = analyse_end_to_end(load_run(dir), 1, 2);
  EXPECT_DOUBLE_EQ(e.active_s, 1.0);  // a single packet still spans one second
  EXPECT_TRUE(std::isnan(e.delay_quantile_s(0.5)));
  write_end_to_end(dir, "", e);
  EXPECT_EQ(rows_of(dir.path + "/throughput.csv"), (std::vector<std::string>{"aodv,1.0,1,0,0.0000,10.00,0.00,0.00,,,"}));
  EXPECT_TRUE(rows_of(dir.path + "/delay_cdf.csv").empty());
  EXPECT_EQ(rows_of(dir.path + "/losses.csv"), (std::vector<std::string>{"no_route,1,1,1.0000"}));
}

TEST(RunData, MalformedRowsNameFileAndLine) {
  const auto dir = make_run("bad", "x,1,ARM,\n", "");
  try {
    (void)load_run(dir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("events.csv:2"), std::string::npos);
  }
}

// std::stod / std::stoul read "1.5x" as 1.5 and 70000 as a MAV id that wrapped; every field is read whole and in range
TEST(RunData, FieldsAreReadWholeAndInRange) {
  auto error_of = [](const std::string& name, const std::string& events, const std::string& packets,
                     const std::string& traffic = "") {
    try {
      (void)load_run(make_run(name, events, packets, traffic).path);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string good_packet = "1,2,1,7,1.0,1.01,1,5.0,-60.0,,1\n";
  auto tail = [](const std::string& s) { return s.substr(s.find("/sw-analysis-") + std::string("/sw-analysis-").size()); };
  EXPECT_EQ(error_of("ok", "1.0,2,ARM,\n", good_packet), "no error");
  EXPECT_NE(tail(error_of("t", "1.5x,2,ARM,\n", good_packet)).find("events.csv:2: column 'time_s': not a number: '1.5x'"),
            std::string::npos);
  EXPECT_NE(tail(error_of("id", "1.0,70000,ARM,\n", good_packet)).find("events.csv:2: column 'mav': 70000 is out of range"),
            std::string::npos);
  EXPECT_NE(tail(error_of("src", "1.0,2,ARM,\n", "1,2x,1,7,1.0,1.01,1,5.0,-60.0,,1\n"))
                .find("packets.csv:2: column 'src': not a whole number: '2x'"),
            std::string::npos);
  EXPECT_NE(tail(error_of("rx", "1.0,2,ARM,\n", "1,2,1,7,1.0,1.0.1,1,5.0,-60.0,,1\n"))
                .find("packets.csv:2: column 'rx_time_s': not a number: '1.0.1'"),
            std::string::npos);
  EXPECT_NE(tail(error_of("traffic", "1.0,2,ARM,\n", good_packet, "1,-5,0,0,0\n"))
                .find("traffic.csv:2: column 'data_tx_bytes': not a whole number: '-5'"),
            std::string::npos);
}

TEST(RunData, SplitsQuotedCsv) {
  EXPECT_EQ(split_csv_line("a,\"b,c\",\"d\"\"e\""), (std::vector<std::string>{"a", "b,c", "d\"e"}));
}

}  // namespace
}  // namespace skyweave::analysis

namespace skyweave::analysis {
namespace {

/// A synthetic take-off, step, hold and LAND flight, piecewise linear, sampled at 10 Hz: climb at 1 m/s from 5 s to
/// 5 m, 5 m east at 2.5 m/s from 12 s, hold, LAND at 35 s descending at 0.5 m/s.
std::string synthetic_telemetry(MavId mav) {
  const LocalFrame frame(GeoPoint{43.0, -78.0, 0.0});
  std::string out = "time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn_m_s,ve_m_s,vd_m_s,roll_deg,pitch_deg,yaw_deg,mode,armed\n";
  for (int i = 0; i <= 500; ++i) {
    const double t = i * 0.1;
    double alt = 0, climb = 0, east = 0;
    if (t > 5 && t < 10) alt = t - 5, climb = 1;
    if (t >= 10 && t <= 35) alt = 5;
    if (t > 35 && t < 45) alt = 5 - 0.5 * (t - 35), climb = -0.5;
    if (t > 12) east = std::min(5.0, 2.5 * (t - 12));
    const GeoPoint g = frame.to_geo(Vec3(0, east, 0));
    char line[200];
    std::snprintf(line, sizeof line, "%.3f,%u,%.9f,%.9f,%.3f,%.4f,0,0,%.3f,0,0,0,GUIDED,1\n", t, static_cast<unsigned>(mav),
                  g.lat_deg, g.lon_deg, 180 + alt, alt, -climb);
    out += line;
  }
  return out;
}

TEST(FlightAnalysis, SegmentsOfASyntheticFlightAreExact) {
  const auto dir = make_run("flight",
                            "1.0,1,ARM,GUIDED\n12.0,1,reached_altitude,5 m\n15.0,1,loiter_start,\n35.0,1,loiter_end,\n"
                            "35.0,1,MODE,LAND\n50.0,1,DISARM,LANDED\n",
                            "");
  std::ofstream(dir.path + "/telemetry.csv") << synthetic_telemetry(1);
  const FlightFigures f = measure_flight(dir, 1, {});
  EXPECT_NEAR(f.arm_to_liftoff_s, 4.2, 1e-6);     // 0.2 m at 5.2 s, interpolated between samples
  EXPECT_NEAR(f.liftoff_to_4_5_s, 4.3, 1e-6);
  EXPECT_NEAR(f.land_to_touchdown_s, 9.6, 1e-6);  // 0.2 m at 44.6 s
  EXPECT_NEAR(f.touchdown_to_disarm_s, 5.4, 1e-6);
  EXPECT_NEAR(f.climb_peak_m_s, 1.0, 1e-9);
  EXPECT_NEAR(f.descent_rate_m_s, 0.5, 1e-6);
  EXPECT_NEAR(f.climb_rise_s, 4.0, 1e-6);
  EXPECT_NEAR(f.climb_overshoot_m, 0.0, 1e-3);
  EXPECT_NEAR(f.east_rise_s, 1.6, 1e-3);
  EXPECT_NEAR(f.east_overshoot_m, 0.0, 1e-3);
  EXPECT_NEAR(f.hold_error_m, 0.0, 1e-3);
  EXPECT_NEAR(f.descent_rise_s, 8.0, 1e-6);
  // against SITL: the synthetic arm-to-lift-off (4.2 s) is within 10 % of 4.04 s, its 4.3 s climb is not of 3.12 s
  const auto rows = compare_with_sitl(f);
  EXPECT_TRUE(rows[0].within());
  EXPECT_FALSE(rows[1].within());
  EXPECT_NE(fidelity_markdown(rows).find("| lift-off → 4.5 m | relative altitude 0.2 m to 4.5 m | 4.30 s | 3.12 s | ×1.38 | ± 10 % | **no** |"),
            std::string::npos);
}

TEST(FlightAnalysis, AFlightWithoutLandIsAConfigErrorNamingWhatIsMissing) {
  const auto dir = make_run("flight-noland", "1.0,1,ARM,GUIDED\n12.0,1,reached_altitude,5 m\n", "");
  std::ofstream(dir.path + "/telemetry.csv") << synthetic_telemetry(1);
  try {
    (void)measure_flight(dir, 1, {});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("MODE LAND"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)measure_flight(dir, 2, {}), ConfigError);  // no such MAV in telemetry.csv
}

}  // namespace
}  // namespace skyweave::analysis

#include "skyweave/analysis/experiments.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace skyweave::analysis {
namespace {

std::string make_run(const std::string& name, const std::string& events, const std::string& packets,
                     const std::string& traffic = "") {
  const std::string dir = ::testing::TempDir() + "/" + name;
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/summary.json") << R"({"scenario":"x","sim_time_s":100,"network":{"model":"wifi","rate":"11","routing":"aodv"}})";
  std::ofstream(dir + "/events.csv") << "time_s,mav,event,detail\n" << events;
  std::ofstream(dir + "/packets.csv") << "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at\n"
                                      << packets;
  if (!traffic.empty())
    std::ofstream(dir + "/traffic.csv") << "mav,data_tx_bytes,routing_tx_bytes,data_tx_packets,routing_tx_packets\n" << traffic;
  return dir;
}

TEST(LinkAnalysis, GroupsProbesByStop) {
  const auto dir = make_run("link", "1.0,2,stop_begin,0\n3.0,2,stop_end,0\n5.0,2,stop_begin,1\n7.0,2,stop_end,1\n",
                            "1,2,1,7,1.0,1.01,1,5.0,-60.0,,1\n"
                            "2,2,1,7,2.0,,0,5.0,-62.0,,\n"
                            "3,1,2,1,2.5,2.6,1,5.0,,,\n"  // READY from the receiver: not a probe
                            "4,2,1,7,5.0,5.01,1,10.0,-70.0,,1\n"
                            "5,2,1,7,6.0,6.01,1,10.0,-70.0,,1\n");
  const auto rows = analyse_link(load_run(dir));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].sent, 2u);
  EXPECT_EQ(rows[0].received, 1u);
  EXPECT_DOUBLE_EQ(rows[0].mean_rss_dbm, -61.0);
  EXPECT_EQ(rows[1].received, 2u);
  EXPECT_DOUBLE_EQ(rows[1].distance_m, 10.0);
  EXPECT_EQ(rows[1].rate, "11");
  write_link_csv(dir + "/link.csv", rows);
  EXPECT_TRUE(std::filesystem::exists(dir + "/link.csv"));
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
  write_end_to_end(dir, "", e);
  std::ifstream losses(dir + "/losses.csv");
  std::string header, row;
  std::getline(losses, header);
  std::getline(losses, row);
  EXPECT_EQ(row, "retry_limit,4,1,0.2500");
  std::ifstream cdf(dir + "/delay_cdf.csv");
  std::string line, last;
  while (std::getline(cdf, line)) last = line;
  EXPECT_EQ(last, "0.500000,0.750000");  // plateau at the delivery ratio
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

TEST(RunData, SplitsQuotedCsv) {
  EXPECT_EQ(split_csv_line("a,\"b,c\",\"d\"\"e\""), (std::vector<std::string>{"a", "b,c", "d\"e"}));
}

}  // namespace
}  // namespace skyweave::analysis

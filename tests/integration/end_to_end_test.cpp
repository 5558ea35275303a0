// The paper's end-to-end experiment, shortened (ns-3 only: it needs routing): AODV, 10 packets/s, MAV 1
// circles 3 laps and the relays 2, so MAV 1 is still sending when MAV 7 (240 m away, ~117 m radio range)
// circles at its station. Packets must then arrive over relays, every MAV must send routing traffic, and
// every lost packet must carry the reason ns-3 dropped it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_helpers.hpp"
#include "skyweave/analysis/experiments.hpp"

namespace skyweave::testing {
namespace {

TEST(EndToEnd, AodvDeliversOverRelaysAndCountsRoutingOverhead) {
  std::vector<engine::Override> o = {{"network.routing", "aodv"}, {"vehicles.0.params.rate_hz", "10"},
                                     {"vehicles.0.params.laps", "3"}};
  for (int i = 1; i < 7; ++i) o.push_back({"vehicles." + std::to_string(i) + ".params.laps", "2"});
  const std::string dir = run_scenario("scenarios/end-to-end.yaml", "e2e-aodv-10", o);
  const analysis::RunData run = analysis::load_run(dir);

  const double chain_from = first_event(run, 7, "circle_start");
  const double chain_to = first_event(run, 1, "circle_end");
  ASSERT_GT(chain_from, 0);
  ASSERT_GT(chain_to, chain_from + 5.0) << "MAV 1 stopped sending before MAV 7 was on station";

  size_t sent = 0, multi_hop = 0, far_sent = 0, far_delivered = 0;
  for (const auto& p : run.packets) {
    if (p.src != 1 || p.dst != 7) continue;
    ++sent;
    if (p.rx_time_s && p.hops && *p.hops >= 2) ++multi_hop;
    if (!p.rx_time_s) {  // ns-3's drop traces account for every loss, at a MAV of the chain
      EXPECT_NE(p.loss, "");
      EXPECT_NE(p.loss, "unknown") << "packet " << p.packet_id;
      if (p.loss != "in_flight") {
        EXPECT_GE(p.lost_at, 1);
        EXPECT_LE(p.lost_at, 6);
      }
    }
    if (p.tx_time_s < chain_from || p.tx_time_s > chain_to) continue;
    EXPECT_GT(p.distance_m, 200.0);  // far beyond one hop
    ++far_sent;
    if (p.rx_time_s) {
      ++far_delivered;
      ASSERT_TRUE(p.hops.has_value());
      EXPECT_GE(*p.hops, 3);  // 240 m at <= ~117 m per hop
    }
  }
  EXPECT_GT(multi_hop, 0u);
  ASSERT_GT(far_sent, 50u);
  EXPECT_GT(static_cast<double>(far_delivered), 0.5 * static_cast<double>(far_sent));

  ASSERT_EQ(run.traffic.size(), 7u);
  for (const auto& t : run.traffic) {
    SCOPED_TRACE("MAV " + std::to_string(t.mav));
    EXPECT_GT(t.routing_tx_bytes, 0u);  // AODV hellos, requests, replies
    EXPECT_GT(t.routing_tx_packets, 0u);
  }
  EXPECT_GT(run.traffic[0].data_tx_bytes, 0u);
  const analysis::EndToEnd e = analysis::analyse_end_to_end(run, 1, 7);
  EXPECT_EQ(e.sent, sent);
  EXPECT_GT(e.received, far_delivered);
  EXPECT_GT(e.app_rx_bytes_per_s, 0.0);
}

}  // namespace
}  // namespace skyweave::testing

// The paper's node-to-node experiment, shortened: 2 and 11 Mb/s, 8 stops from 40 m to 75 m (both cliffs),
// 2000 probes per stop at 20 packets/s. Success must fall with distance, later at the lower rate, and (with
// ns-3 built) the ns-3 and built-in curves must agree within 0.05 at every stop. On a cliff stop the binomial
// sd of the difference is 0.016 with 2000 probes (0.022 with the paper's 1000, 0.05 with 200), so 0.05 is a
// 3-sd bound; the model differences it has caught were 0.12 (frame size) and 0.5 (ns-3 ARP).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "run_helpers.hpp"
#include "skyweave/analysis/experiments.hpp"

namespace skyweave::testing {
namespace {

constexpr int kStops = 8;
constexpr uint64_t kProbes = 2000;

const std::vector<analysis::LinkStop>& link_rows(const std::string& model, const std::string& rate) {
  static std::map<std::string, std::vector<analysis::LinkStop>> cache;  // one run per process and case
  const std::string key = model + "-" + rate;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const std::string dir = run_scenario("scenarios/node-to-node.yaml", "n2n-" + key,
                                       {{"network.model", model},
                                        {"network.rate", rate},
                                        {"vehicles.1.east_m", "40"},
                                        {"vehicles.1.params.stops", std::to_string(kStops)},
                                        {"vehicles.1.params.packets_per_stop", std::to_string(kProbes)},
                                        {"vehicles.1.params.rate_hz", "20"}});
  return cache[key] = analysis::analyse_link(analysis::load_run(dir));
}

double success(const analysis::LinkStop& s) { return static_cast<double>(s.received) / static_cast<double>(s.sent); }

// distance where success first drops below 50 %, interpolated between stops
double half_distance_m(const std::vector<analysis::LinkStop>& rows) {
  for (size_t i = 1; i < rows.size(); ++i) {
    const double a = success(rows[i - 1]), b = success(rows[i]);
    if (a >= 0.5 && b < 0.5) return rows[i - 1].distance_m + (a - 0.5) / (a - b) * (rows[i].distance_m - rows[i - 1].distance_m);
  }
  return NAN;
}

void expect_falls_with_distance_later_at_lower_rate(const std::string& model) {
  SCOPED_TRACE(model);
  const auto& slow = link_rows(model, "2");
  const auto& fast = link_rows(model, "11");
  ASSERT_EQ(slow.size(), static_cast<size_t>(kStops));
  ASSERT_EQ(fast.size(), static_cast<size_t>(kStops));
  for (const auto* rows : {&slow, &fast}) {
    for (size_t i = 0; i < rows->size(); ++i) {
      const auto& s = (*rows)[i];
      EXPECT_EQ(s.sent, kProbes) << "stop " << i;
      EXPECT_NEAR(s.distance_m, 40.0 + 5.0 * static_cast<double>(i), 0.5) << "stop " << i;
      if (i > 0) {
        EXPECT_LE(success(s), success((*rows)[i - 1]) + 0.03) << "stop " << i << " (" << s.rate << " Mb/s)";
      }
    }
    EXPECT_GE(success(rows->front()), 0.98);
    EXPECT_LE(success(rows->back()), 0.10);
  }
  for (int i = 0; i < kStops; ++i) EXPECT_GE(success(slow[i]), success(fast[i]) - 0.03) << "stop " << i;
  const double d_slow = half_distance_m(slow), d_fast = half_distance_m(fast);
  ASSERT_FALSE(std::isnan(d_slow));
  ASSERT_FALSE(std::isnan(d_fast));
  EXPECT_GT(d_slow, d_fast + 15.0);  // ~71 m at 2 Mb/s, ~45 m at 11 Mb/s
}

TEST(NodeToNode, WifiSuccessFallsWithDistanceAndLaterAtLowerRate) { expect_falls_with_distance_later_at_lower_rate("wifi"); }

// The broadcast variant (link-sender broadcast: true) measures per-frame reception, the quantity of Pei & Henderson's
// ns-3 curves: its 50 % RSS, from a fine sweep across each rate's cliff (0.2-0.3 dB between stops, 300 probes per
// stop), must lie within 0.5 dB of plain ns-3.37's for the probes' 93-byte frames (DsssErrorRateModel, 20 MHz noise).
struct Sweep {
  const char* rate;
  double start_m, step_m;
  double ns3_rss50_dbm;
};
constexpr Sweep kCliffs[] = {{"1", 82.0, 1.0, -99.41}, {"2", 57.0, 0.75, -95.07}, {"5.5", 46.0, 0.5, -92.31},
                             {"11", 36.0, 0.5, -89.30}};

std::vector<analysis::LinkStop> broadcast_cliff(const std::string& model, const Sweep& s) {
  const std::string dir = run_scenario("scenarios/node-to-node.yaml", std::string("n2n-bcast-") + model + "-" + s.rate,
                                       {{"network.model", model},
                                        {"network.rate", s.rate},
                                        {"vehicles.1.east_m", std::to_string(s.start_m)},
                                        {"vehicles.1.params.step_east_m", std::to_string(s.step_m)},
                                        {"vehicles.1.params.stops", "20"},
                                        {"vehicles.1.params.packets_per_stop", "300"},
                                        {"vehicles.1.params.rate_hz", "50"},
                                        {"vehicles.1.params.broadcast", "true"}});
  return analysis::analyse_link(analysis::load_run(dir));
}

void expect_broadcast_thresholds_match_ns337(const std::string& model) {
  for (const auto& s : kCliffs) {
    SCOPED_TRACE(model + " " + s.rate + " Mb/s");
    const auto rows = broadcast_cliff(model, s);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.front().variant, "broadcast");
    const double rss50 = analysis::rss_at_success_dbm(rows, 0.5);
    std::printf("  %s broadcast %4s Mb/s: 50 %% at %.2f dBm (ns-3.37 %.2f)\n", model.c_str(), s.rate, rss50,
                s.ns3_rss50_dbm);
    ASSERT_FALSE(std::isnan(rss50)) << "the sweep does not span the 50 % point";
    EXPECT_NEAR(rss50, s.ns3_rss50_dbm, 0.5);
  }
}

TEST(NodeToNode, WifiBroadcastThresholdsAreWithinHalfADbOfNs337) { expect_broadcast_thresholds_match_ns337("wifi"); }

#ifdef SKYWEAVE_HAVE_NS3
TEST(NodeToNode, Ns3BroadcastThresholdsAreWithinHalfADbOfNs337) { expect_broadcast_thresholds_match_ns337("ns3"); }

TEST(NodeToNode, Ns3SuccessFallsWithDistanceAndLaterAtLowerRate) { expect_falls_with_distance_later_at_lower_rate("ns3"); }

TEST(NodeToNode, Ns3AndBuiltInCurvesAgreeWithin005AtEveryStop) {
  for (const std::string rate : {"2", "11"}) {
    const auto& w = link_rows("wifi", rate);
    const auto& n = link_rows("ns3", rate);
    ASSERT_EQ(w.size(), n.size());
    for (size_t i = 0; i < w.size(); ++i) {
      SCOPED_TRACE(rate + " Mb/s, stop " + std::to_string(i));
      std::printf("  %4s Mb/s %5.1f m: wifi %.4f ns-3 %.4f\n", rate.c_str(), w[i].distance_m, success(w[i]), success(n[i]));
      EXPECT_NEAR(success(w[i]), success(n[i]), 0.05);
      EXPECT_NEAR(w[i].distance_m, n[i].distance_m, 0.05);  // same flight, same positions
      if (!std::isnan(w[i].mean_rss_dbm) && !std::isnan(n[i].mean_rss_dbm) && w[i].received > 100 && n[i].received > 100) {
        EXPECT_NEAR(w[i].mean_rss_dbm, n[i].mean_rss_dbm, 0.05);
      }
    }
  }
}
#endif

}  // namespace
}  // namespace skyweave::testing

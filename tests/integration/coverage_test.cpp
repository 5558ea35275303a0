// The coverage mission flown through the engine (issue 13, item 3): a small grid where every free cell must be
// reached, and the UB Stadium case of scenarios/stadium-coverage.yaml, where LKH-D must beat DLS in the emulated
// flight as it does in the plan (IJMAV 2019, Table 3: about 22 % less energy in emulation).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_helpers.hpp"

namespace skyweave::testing {
namespace {

nlohmann::json summary(const std::string& dir) { return nlohmann::json::parse(read_file(dir + "/summary.json")); }

const nlohmann::json& mav(const nlohmann::json& s, int id) {
  for (const auto& m : s["mavs"])
    if (m["id"] == id) return m;
  throw std::out_of_range("no MAV " + std::to_string(id) + " in summary.json");
}

TEST(CoverageFlight, SmallGridEveryFreeCellReachedAndSummaryFields) {
  const nlohmann::json s = summary(run_scenario("tests/integration/data/coverage-small.yaml", "coverage-small"));
  EXPECT_TRUE(s["all_missions_finished"]);
  for (int id : {1, 2}) {
    const nlohmann::json& m = mav(s, id);
    EXPECT_EQ(m["outcome"], "completed") << id;
    const nlohmann::json& r = m["results"];
    EXPECT_EQ(r["algorithm"], id == 1 ? "lkhd" : "boustrophedon");
    EXPECT_EQ(r["cells"], 11.0);  // 3 x 4 cells, one obstacle
    EXPECT_EQ(r["cells_reached"], 11.0) << id;
    EXPECT_EQ(r["coverage"], 1.0);
    EXPECT_GT(r["planned_energy"].get<double>(), 0.0);
    EXPECT_GT(m["flight_time_s"].get<double>(), r["planned_length_m"].get<double>() / 5.0);  // at most 5 m/s
  }
  // LKH-D plans less than the sweep here too, and flies it in less time
  EXPECT_LT(mav(s, 1)["results"]["planned_energy"].get<double>(), mav(s, 2)["results"]["planned_energy"].get<double>());
  EXPECT_LT(mav(s, 1)["flight_time_s"].get<double>(), mav(s, 2)["flight_time_s"].get<double>());
}

// MAV 1 flies DLS, MAV 2 LKH-D over the stadium: both cover all 112 cells, the plan's ordering (LKH-D at least 20 %
// below DLS) holds, and in the flight LKH-D needs at least 15 % less time and, with the energy model, 15 % less
// simulated energy (summary.json mavs[].energy_j).
TEST(CoverageFlight, StadiumLkhdUsesAtLeastFifteenPercentLessThanDls) {
  const nlohmann::json s = summary(run_scenario("scenarios/stadium-coverage.yaml", "stadium-coverage"));
  const nlohmann::json &dls = mav(s, 1), &lkhd = mav(s, 2);
  for (const nlohmann::json* m : {&dls, &lkhd}) {
    EXPECT_EQ((*m)["outcome"], "completed");
    EXPECT_EQ((*m)["results"]["cells_reached"], 112.0);
    EXPECT_EQ((*m)["results"]["cells"], 112.0);
  }
  const double planned_ratio =
      lkhd["results"]["planned_energy"].get<double>() / dls["results"]["planned_energy"].get<double>();
  EXPECT_LE(planned_ratio, 0.80);
  const double time_ratio = lkhd["flight_time_s"].get<double>() / dls["flight_time_s"].get<double>();
  EXPECT_LE(time_ratio, 0.85);
  std::printf("stadium: planned lkhd/dls %.3f, flight time %.1f s / %.1f s = %.3f\n", planned_ratio,
              lkhd["flight_time_s"].get<double>(), dls["flight_time_s"].get<double>(), time_ratio);
  ASSERT_TRUE(dls.contains("energy_j") && lkhd.contains("energy_j")) << "summary.json lost its per-MAV energy_j";
  const double energy_ratio = lkhd["energy_j"].get<double>() / dls["energy_j"].get<double>();
  std::printf("stadium: flown energy %.0f J / %.0f J = %.3f\n", lkhd["energy_j"].get<double>(),
              dls["energy_j"].get<double>(), energy_ratio);
  EXPECT_LE(energy_ratio, 0.85);
}

}  // namespace
}  // namespace skyweave::testing

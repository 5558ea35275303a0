// Sweep plans, the sweep folder's files, sweep.csv and the emitted cluster jobs (the runs themselves are flown by
// tests/integration/sweep_test.sh).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "skyweave/core/settings.hpp"
#include "sweep_emit.hpp"
#include "sweep_files.hpp"
#include "sweep_plan.hpp"
#include "sweep_table.hpp"

namespace skyweave::apps {
namespace {

using Strings = std::vector<std::string>;

TEST(SweepPlan, ValuesSplitAtTopLevelCommasOnly) {
  EXPECT_EQ(split_sweep_values("50,80,120", "--set x"), (Strings{"50", "80", "120"}));
  EXPECT_EQ(split_sweep_values("{model: wifi, rate: 2},{model: range}", "--set x"),
            (Strings{"{model: wifi, rate: 2}", "{model: range}"}));
  EXPECT_EQ(split_sweep_values("[1, 2],'a,b',\"c,d\"", "--set x"), (Strings{"[1, 2]", "'a,b'", "\"c,d\""}));
  EXPECT_EQ(split_sweep_values("one", "--set x"), (Strings{"one"}));
  for (const char* bad : {"1,,2", ",1", "1,", "{a: 1", "a]", "'open", "{a: [1}]"})
    EXPECT_THROW(split_sweep_values(bad, "--set x"), ConfigError) << bad;
}

TEST(SweepPlan, AxisNeedsKeyAndValues) {
  const SweepAxis axis = parse_sweep_axis("network.range_m=50,80");
  EXPECT_EQ(axis.key, "network.range_m");
  EXPECT_EQ(axis.values, (Strings{"50", "80"}));
  try {
    parse_sweep_axis("network.range_m=");
    FAIL() << "an empty value list was taken";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "--set network.range_m=: empty value list; expected key=v1,v2,...");
  }
  EXPECT_THROW(parse_sweep_axis("=1,2"), ConfigError);
  EXPECT_THROW(parse_sweep_axis("range_m"), ConfigError);
  EXPECT_THROW(parse_sweep_axis("seed=1,2"), ConfigError);  // --seeds does that
}

TEST(SweepPlan, SeedLists) {
  EXPECT_EQ(parse_seed_list("1..3"), (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(parse_seed_list("7"), (std::vector<uint64_t>{7}));
  EXPECT_EQ(parse_seed_list("5,1..2"), (std::vector<uint64_t>{5, 1, 2}));
  EXPECT_EQ(parse_seed_list("18446744073709551614..18446744073709551615"),
            (std::vector<uint64_t>{18446744073709551614ull, 18446744073709551615ull}));
  for (const char* bad : {"", "3..1", "1..", "..2", "-1..2", "a..b", "1..18446744073709551616", "1...3", "1..3,2",
                          "0..100000", "1.5"})
    EXPECT_THROW(parse_seed_list(bad), ConfigError) << bad;
}

TEST(SweepPlan, RunsAreTheProductFirstAxisSlowestSeedFastest) {
  const std::vector<SweepAxis> axes{{"network.range_m", {"50", "80"}}, {"vehicles.0.params.loiter_s", {"5", "10"}}};
  const auto runs = plan_runs(axes, {1, 2});
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[0].name, "000-network.range_m=50-vehicles.0.params.loiter_s=5-seed1");
  EXPECT_EQ(runs[1].name, "001-network.range_m=50-vehicles.0.params.loiter_s=5-seed2");
  EXPECT_EQ(runs[2].values, (Strings{"50", "10"}));
  EXPECT_EQ(runs[4].values, (Strings{"80", "5"}));
  EXPECT_EQ(runs[7].seed, 2u);
  EXPECT_EQ(runs[7].index, 7u);
  // unsafe characters never reach a folder name, and the index keeps names unique
  const auto odd = plan_runs({{"network", {"{model: wifi}", "{model: range}"}}}, {3});
  EXPECT_EQ(odd[0].name, "000-network=_model__wifi_-seed3");
  EXPECT_NE(odd[0].name, odd[1].name);
  EXPECT_EQ(plan_runs({}, {1, 2}).size(), 2u);  // seeds alone
  EXPECT_THROW(plan_runs({{"a", Strings(1000, "1")}, {"b", Strings(1000, "2")}}, {1}), ConfigError);
}

TEST(SweepPlan, RunArgumentsPassEverySetAndTheSeed) {
  SweepPlan plan;
  plan.scenario = "/s/three-mav.yaml";
  plan.axes = {{"network.range_m", {"50"}}};
  plan.options.no_tlog = true;
  plan.options.missions = {"/lib/libm.so"};
  const SweepRun run{0, "000-x", {"50"}, 9};
  EXPECT_EQ(run_arguments(plan, run, "/d/runs/000-x"),
            (Strings{"run", "/s/three-mav.yaml", "--out", "/d/runs/000-x", "--seed", "9", "--quiet", "--no-gcs",
                     "--threads", "1", "--set", "network.range_m=50", "--no-tlog", "--missions", "/lib/libm.so"}));
}

class SweepFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("skyweave-sweep-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir() const { return dir_.string(); }
  std::filesystem::path dir_;
};

SweepPlan small_plan() {
  SweepPlan plan;
  plan.scenario = "/s/three-mav.yaml";
  plan.axes = {{"network.range_m", {"50", "80"}}};
  plan.seeds = {1, 18446744073709551615ull};
  plan.options.threads = "2";
  plan.runs = plan_runs(plan.axes, plan.seeds);
  return plan;
}

TEST_F(SweepFolder, PlanAndRecordsReadBackAsWritten) {
  const SweepPlan plan = small_plan();
  write_sweep_plan(dir(), plan);
  const SweepPlan back = read_sweep_plan(dir());
  EXPECT_EQ(back.scenario, plan.scenario);
  EXPECT_EQ(back.seeds, plan.seeds);
  EXPECT_EQ(back.options.threads, "2");
  ASSERT_EQ(back.runs.size(), 4u);
  EXPECT_EQ(back.runs[3].name, plan.runs[3].name);
  EXPECT_EQ(back.runs[3].values, plan.runs[3].values);
  EXPECT_EQ(back.runs[3].seed, 18446744073709551615ull);

  std::filesystem::create_directories(sweep_run_dir(dir(), plan.runs[1]));
  EXPECT_FALSE(read_run_record(dir(), plan.runs[1]));
  write_run_record(dir(), plan.runs[1], {130, "SIGINT", 1.5});
  const auto rec = read_run_record(dir(), plan.runs[1]);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->exit_status, 130);
  EXPECT_EQ(rec->signal, "SIGINT");
  EXPECT_DOUBLE_EQ(rec->wall_s, 1.5);
}

TEST_F(SweepFolder, ABrokenPlanNamesTheFileAndField) {
  EXPECT_THROW(read_sweep_plan(dir()), ConfigError);  // none there
  std::ofstream(dir() + "/sweep.json") << R"({"skyweave_sweep": 1, "scenario": "/s.yaml", "axes": [],
      "seeds": [1], "run_options": {"threads": "1", "no_tlog": false, "missions": []},
      "runs": [{"index": 0, "name": "../escape", "values": [], "seed": 1}]})";
  try {
    read_sweep_plan(dir());
    FAIL() << "a run name outside runs/ was taken";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.json: field 'runs.0'"), std::string::npos) << e.what();
  }
  std::ofstream(dir() + "/sweep.json") << R"({"skyweave_sweep": 1, "scenario": 5})";
  EXPECT_THROW(read_sweep_plan(dir()), ConfigError);
}

TEST(SweepTable, SummaryFlattensByMavIdWithoutWallClock) {
  const SweepRunResult r = flatten_summary(R"({"scenario": "s", "seed": 3, "wall_time_s": 0.25,
      "speed_x_real_time": 200.5, "network": {"range_m": "100"}, "packet_losses": {},
      "mavs": [{"id": 7, "outcome": "completed", "events": {"MODE": [0.0025, 28.4]}}],
      "all_missions_finished": true, "signal": null})",
                                           "summary.json");
  ASSERT_TRUE(r.metrics);
  const FlatMetrics want{{"scenario", "s"},           {"seed", "3"},
                         {"network.range_m", "100"},  {"mavs.7.id", "7"},
                         {"mavs.7.outcome", "completed"}, {"mavs.7.events.MODE", "0.0025 28.4"},
                         {"all_missions_finished", "true"}, {"signal", ""}};
  EXPECT_EQ(*r.metrics, want);
  EXPECT_EQ(r.wall_time_s, "0.25");
  EXPECT_EQ(r.speed_x_real_time, "200.5");
  EXPECT_TRUE(r.all_missions_finished);
  EXPECT_THROW(flatten_summary("{not json", "x/summary.json"), ConfigError);
}

TEST(SweepTable, OutcomesFollowExitStatusAndMissions) {
  SweepRunResult r;
  EXPECT_EQ(run_outcome(r), "not_run");
  r.record = SweepRunRecord{2, "", 0.1};
  EXPECT_EQ(run_outcome(r), "bad_input");
  r.record = SweepRunRecord{0, "", 0.1};
  EXPECT_EQ(run_outcome(r), "failed");  // exit 0 but no summary.json
  r.metrics.emplace();
  EXPECT_EQ(run_outcome(r), "unfinished");
  r.all_missions_finished = true;
  EXPECT_EQ(run_outcome(r), "finished");
  r.record = SweepRunRecord{130, "SIGINT", 0.1};
  EXPECT_EQ(run_outcome(r), "interrupted");
  r.record = SweepRunRecord{1, "", 0.1};
  EXPECT_EQ(run_outcome(r), "failed");
}

TEST(SweepTable, CsvHasStableColumnsAndWallTimeLast) {
  SweepPlan plan;
  plan.axes = {{"seed_like", {"a,b"}}, {"network.range_m", {"50"}}};
  plan.seeds = {1, 2};
  plan.runs = plan_runs(plan.axes, plan.seeds);
  std::vector<SweepRunResult> results(2);
  results[0] = flatten_summary(R"({"seed": 1, "network": {"range_m": "50"}, "x": 1, "wall_time_s": 0.5,
      "speed_x_real_time": 2, "all_missions_finished": true})",
                               "a");
  results[0].record = SweepRunRecord{0, "", 0.75};
  // the second run has not ended: its row keeps every column, empty
  EXPECT_EQ(sweep_csv(plan, results),
            "run,seed_like,network.range_m,seed,outcome,exit_status,summary.seed,summary.network.range_m,x,"
            "all_missions_finished,wall_s,wall_time_s,speed_x_real_time\n"
            "000-seed_like=a_b-network.range_m=50-seed1,\"a,b\",50,1,finished,0,1,50,1,true,0.75,0.5,2\n"
            "001-seed_like=a_b-network.range_m=50-seed2,\"a,b\",50,2,not_run,,,,,,,,\n");
}

TEST(SweepEmit, CommandsAreQuotedTaskCalls) {
  EXPECT_EQ(shell_quote("/usr/bin/skyweave"), "/usr/bin/skyweave");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
  const SweepPlan plan = small_plan();
  EXPECT_EQ(parallel_command_list(plan, "/b/skyweave", "/d/my sweep"),
            "/b/skyweave sweep --task '/d/my sweep' 0\n/b/skyweave sweep --task '/d/my sweep' 1\n"
            "/b/skyweave sweep --task '/d/my sweep' 2\n/b/skyweave sweep --task '/d/my sweep' 3\n");
  const std::string script = slurm_script(plan, "/b/skyweave", "/d/sw", 2u);
  for (const char* line : {"#SBATCH --array=0-3%2\n", "#SBATCH --cpus-per-task=2\n",
                           "#SBATCH --output=/d/sw/slurm/task-%A_%a.out\n",
                           "  exec /b/skyweave sweep --task /d/sw \"$SLURM_ARRAY_TASK_ID\"\n",
                           "--dependency=afterany:\"$array\"", "--wrap='exec /b/skyweave sweep --merge /d/sw'"})
    EXPECT_NE(script.find(line), std::string::npos) << line << " not in\n" << script;
  EXPECT_EQ(slurm_script(plan, "/b/skyweave", "/d/sw", std::nullopt).find("%2"), std::string::npos);
  EXPECT_THROW(check_slurm_path("/d/my sweep"), ConfigError);
  EXPECT_THROW(check_slurm_path("/d/100%"), ConfigError);
  EXPECT_NO_THROW(check_slurm_path("/d/sweep-1"));
}

}  // namespace
}  // namespace skyweave::apps

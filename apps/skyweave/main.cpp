// skyweave command line: run | validate | list | analyze | plan | view | agent | bench | sweep. Exit status 0 ok, 2 bad
// input, 1 other failure; run also 3 when a MAV's mission failed and 128 + N when signal N stopped it (README).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "agent_command.hpp"
#include "bench_command.hpp"
#include "analyze_command.hpp"
#include "list_command.hpp"
#include "plan_command.hpp"
#include "report_command.hpp"
#include "run_command.hpp"
#include "sweep_command.hpp"
#include "view_command.hpp"
#include "skyweave/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"skyweave: deterministic emulator for swarms of networked drones (MAVLink, ns-3)"};
  app.set_version_flag("--version", std::string("skyweave ") + skyweave::kVersion);
  app.require_subcommand(1);

  skyweave::apps::RunArgs run_args;
  auto* run = app.add_subcommand("run", "Run a scenario and write its results to a run folder");
  skyweave::apps::add_run_options(*run, run_args);

  std::string validate_path;
  auto* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("scenario", validate_path, "Scenario YAML file")->required();
  std::vector<std::string> validate_missions;
  skyweave::apps::add_missions_option(*validate, validate_missions);

  auto* list = app.add_subcommand("list", "List the missions (built in and from --missions libraries) and network models");
  std::vector<std::string> list_missions;
  skyweave::apps::add_missions_option(*list, list_missions);
  bool list_markdown = false;
  list->add_flag("--markdown", list_markdown, "Print the missions' parameter tables as Markdown (README.md carries them)");
  skyweave::apps::add_analyze_command(app);
  skyweave::apps::add_plan_command(app);
  skyweave::apps::add_report_command(app);
  skyweave::apps::add_view_command(app);

  skyweave::apps::AgentArgs agent_args;
  auto* agent = app.add_subcommand("agent", "Fly a mission on a companion computer beside a real flight controller");
  skyweave::apps::add_agent_options(*agent, agent_args);

  skyweave::apps::BenchArgs bench_args;
  auto* bench = app.add_subcommand("bench", "Time the benchmark swarm (scenarios/bench-swarm.yaml) for several sizes and thread counts");
  skyweave::apps::add_bench_options(*bench, bench_args);
  skyweave::apps::SweepArgs sweep_args;
  auto* sweep = app.add_subcommand("sweep", "Run a parameter sweep (locally, or --emit a Slurm or GNU parallel job); --merge its runs into sweep.csv");
  skyweave::apps::add_sweep_options(*sweep, sweep_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*run) return skyweave::apps::run_scenario(run_args);
  if (*validate) return skyweave::apps::validate_scenario(validate_path, validate_missions);
  if (*list) return skyweave::apps::list_registered(list_missions, list_markdown);
  if (*agent) return skyweave::apps::run_agent(agent_args);
  if (*bench) return skyweave::apps::run_bench(bench_args);
  if (*sweep) return skyweave::apps::run_sweep_command(sweep_args);
  return 0;  // analyze, plan and report ran in their callbacks
}

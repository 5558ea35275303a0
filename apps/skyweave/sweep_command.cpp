#include "sweep_command.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "run_command.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"
#include "stop_signals.hpp"
#include "sweep_emit.hpp"
#include "sweep_files.hpp"
#include "sweep_runner.hpp"
#include "sweep_table.hpp"

namespace skyweave::apps {
namespace {

namespace fs = std::filesystem;

constexpr unsigned kMaxJobs = 1024;

std::string absolute_path(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

// the running binary: every run and every emitted command uses the same skyweave
std::string self_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw ConfigError("cannot find the skyweave binary (/proc/self/exe): " + ec.message());
  return self.string();
}

unsigned parse_jobs(const std::optional<std::string>& text) {
  if (!text) return std::max(1u, std::thread::hardware_concurrency());
  char* end = nullptr;
  const long n = std::strtol(text->c_str(), &end, 10);
  if (text->empty() || *end != '\0' || n < 1 || n > static_cast<long>(kMaxJobs))
    throw ConfigError("--jobs: expected the number of runs at once, 1.." + std::to_string(kMaxJobs) + ", got '" +
                      *text + "'");
  return static_cast<unsigned>(n);
}

// a sweep writes into a new or empty folder, so no file of another sweep is mistaken for one of its own
void check_new_sweep_folder(const std::string& dir) {
  if (dir.empty()) throw ConfigError("--out DIR is required: the folder the sweep writes into");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(fs::status(dir, ec))) throw ConfigError("--out " + dir + ": exists and is not a folder");
  if (!fs::is_empty(dir, ec))
    throw ConfigError("--out " + dir + ": exists and is not empty; a sweep writes into a new or empty folder "
                      "(skyweave sweep --merge " + dir + " rebuilds the sweep.csv of a sweep there)");
}

SweepPlan make_plan(const SweepArgs& a) {
  SweepPlan plan;
  plan.scenario = absolute_path(a.scenario);
  std::set<std::string> keys;
  for (const auto& s : a.sets) {
    plan.axes.push_back(parse_sweep_axis(s));
    if (!keys.insert(plan.axes.back().key).second)
      throw ConfigError("--set " + plan.axes.back().key + ": given twice; put all its values in one --set");
  }
  plan.seeds = a.seeds ? parse_seed_list(*a.seeds) : std::vector<uint64_t>{engine::load_scenario(plan.scenario).seed};
  plan.options.threads = a.threads;
  plan.options.no_tlog = a.no_tlog;
  for (const auto& lib : a.missions) plan.options.missions.push_back(absolute_path(lib));
  plan.runs = plan_runs(plan.axes, plan.seeds);
  return plan;
}

RunArgs run_args_of(const SweepPlan& plan, const SweepRun& run, const std::string& dir) {
  RunArgs r;
  r.scenario = plan.scenario;
  r.out_dir = sweep_run_dir(dir, run);
  r.seed = std::to_string(run.seed);
  for (std::size_t a = 0; a < plan.axes.size(); ++a) r.sets.push_back(plan.axes[a].key + "=" + run.values[a]);
  r.quiet = true;
  r.no_gcs = true;
  r.threads = plan.options.threads;
  r.no_tlog = plan.options.no_tlog;
  r.missions = plan.options.missions;
  return r;
}

// Every combination passes every check `run` makes before any run starts; the seeds only vary a number `run`
// takes whole, so each combination is checked once, with its first seed.
void check_combinations(const SweepPlan& plan, const std::string& dir) {
  for (std::size_t i = 0; i < plan.runs.size(); i += plan.seeds.size()) {
    const RunArgs r = run_args_of(plan, plan.runs[i], dir);
    try {
      check_run(r);
    } catch (const ConfigError& e) {
      std::string sets;
      for (const auto& s : r.sets) sets += " --set " + s;
      throw ConfigError("run " + plan.runs[i].name + " (" + (sets.empty() ? "no --set" : sets.substr(1)) + "): " +
                        e.what());
    }
  }
}

// the one-line progress display on a terminal
class ProgressLine {
 public:
  explicit ProgressLine(bool on) : on_(on), start_(std::chrono::steady_clock::now()) {}
  void show(const SweepTally& t) {
    if (!on_) return;
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r  sweep: %zu/%zu runs ended, %zu running, %zu failed  %.1f s\033[K", t.ended, t.total,
                 t.running, t.failed, wall_s);
    std::fflush(stderr);
  }
  void end() {
    if (on_) std::fputc('\n', stderr);
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point start_;
};

// writes DIR/sweep.csv from the folder alone and says what it holds; 0 when every run ended with exit status 0
int merge(const std::string& dir) {
  const SweepPlan plan = read_sweep_plan(dir);
  std::vector<SweepRunResult> results;
  std::map<std::string, std::size_t> outcomes;
  for (const auto& run : plan.runs) {
    results.push_back(read_run_result(dir, run));
    ++outcomes[run_outcome(results.back())];
  }
  write_file_atomically(dir + "/sweep.csv", sweep_csv(plan, results));
  std::printf("skyweave: sweep %s: %zu runs:", dir.c_str(), plan.runs.size());
  const char* sep = " ";
  for (const auto& [outcome, n] : outcomes) {
    std::printf("%s%zu %s", sep, n, outcome.c_str());
    sep = ", ";
  }
  std::printf("\n  results: %s/sweep.csv\n", dir.c_str());
  const bool all_ok = outcomes.size() == outcomes.count("finished") + outcomes.count("unfinished");
  return all_ok ? 0 : 1;
}

// one run of the plan in DIR (what the emitted GNU parallel and Slurm commands call); its exit status is the run's
int run_task(const SweepArgs& a) {
  const std::string dir = absolute_path(a.task.at(0));
  const std::string& index_text = a.task.at(1);
  const SweepPlan plan = read_sweep_plan(dir);
  char* end = nullptr;
  const unsigned long index = std::strtoul(index_text.c_str(), &end, 10);
  if (index_text.empty() || *end != '\0' || index >= plan.runs.size())
    throw ConfigError("--task " + dir + " " + index_text + ": expected a run index 0.." +
                      std::to_string(plan.runs.size() - 1));
  const int sig = run_sweep(plan, dir, self_path(), {index}, 1, [](const SweepTally&) {});
  const auto record = read_run_record(dir, plan.runs[index]);
  std::printf("skyweave: sweep task %lu (%s): exit %d in %.2f s\n", index, plan.runs[index].name.c_str(),
              record ? record->exit_status : -1, record ? record->wall_s : 0.0);
  if (sig) return exit_status_for_signal(sig);
  return record ? record->exit_status : 1;
}

void emit(const SweepArgs& a, const SweepPlan& plan, const std::string& dir, const std::string& bin) {
  const bool slurm = std::count(a.emit.begin(), a.emit.end(), "slurm") > 0;
  const bool parallel = std::count(a.emit.begin(), a.emit.end(), "parallel") > 0;
  if (parallel) {
    write_file_atomically(dir + "/" + kParallelListName, parallel_command_list(plan, bin, dir));
    std::printf("skyweave: %zu commands for GNU parallel in %s/%s; run them, then merge:\n"
                "  parallel --jobs %u < %s/%s && %s sweep --merge %s\n",
                plan.runs.size(), dir.c_str(), kParallelListName, parse_jobs(a.jobs), shell_quote(dir).c_str(),
                kParallelListName, shell_quote(bin).c_str(), shell_quote(dir).c_str());
  }
  if (slurm) {
    const std::string script = dir + "/" + kSlurmScriptName;
    fs::create_directories(dir + "/" + kSlurmLogFolder);
    std::optional<unsigned> throttle;
    if (a.jobs) throttle = parse_jobs(a.jobs);
    write_file_atomically(script, slurm_script(plan, bin, dir, throttle));
    ::chmod(script.c_str(), 0755);
    std::printf("skyweave: Slurm job array of %zu tasks in %s; submit it with its merge step:\n  bash %s\n",
                plan.runs.size(), script.c_str(), script.c_str());
  }
}

int sweep(const SweepArgs& a) {
  // every check first: a refused sweep leaves nothing behind
  if (a.scenario.empty())
    throw ConfigError("a scenario file is required: skyweave sweep SCENARIO --set key=v1,v2,... --out DIR");
  const unsigned jobs = parse_jobs(a.jobs);
  check_new_sweep_folder(a.out_dir);
  const std::string dir = absolute_path(a.out_dir);
  if (std::count(a.emit.begin(), a.emit.end(), "slurm")) check_slurm_path(dir);
  const std::string bin = self_path();
  const SweepPlan plan = make_plan(a);
  check_combinations(plan, dir);

  std::error_code ec;
  fs::create_directories(dir + "/runs", ec);
  if (ec) throw ConfigError("--out " + a.out_dir + ": cannot create the sweep folder: " + ec.message());
  write_sweep_plan(dir, plan);
  if (!a.emit.empty()) {
    emit(a, plan, dir, bin);
    return 0;
  }
  std::cerr << "skyweave: sweep of " << plan.scenario << ": " << plan.runs.size() << " runs, " << jobs
            << " at once, into " << dir << "\n";
  std::vector<std::size_t> all(plan.runs.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  ProgressLine progress(isatty(STDERR_FILENO) && !a.quiet);
  const int sig = run_sweep(plan, dir, bin, all, jobs, [&](const SweepTally& t) { progress.show(t); });
  progress.end();
  const int status = merge(dir);  // also after a stop signal: the runs not started are rows "not_run"
  return sig ? exit_status_for_signal(sig) : status;
}

}  // namespace

void add_sweep_options(CLI::App& cmd, SweepArgs& a) {
  cmd.add_option("scenario", a.scenario, "Scenario YAML file");
  cmd.add_option("--set", a.sets,
                 "Swept scenario field: key=v1,v2,... (commas inside {} [] or quotes belong to the value); repeatable, "
                 "every combination runs")
      ->allow_extra_args(false);
  cmd.add_option("--seeds", a.seeds, "Seeds of each combination: A..B, N, or a comma list of them (default: the scenario's)");
  cmd.add_option("--jobs", a.jobs, "Runs at once (default: the number of cores); with --emit slurm: the array's limit");
  cmd.add_option("--out", a.out_dir, "The sweep folder (new or empty): sweep.json, runs/, sweep.csv");
  cmd.add_option("--emit", a.emit, "Write a cluster job instead of running: slurm (job array + merge) or parallel (GNU parallel commands)")
      ->check(CLI::IsMember({"slurm", "parallel"}))
      ->allow_extra_args(false);
  cmd.add_option("--merge", a.merge_dir, "Write DIR/sweep.csv from the runs that have ended in the sweep folder DIR");
  cmd.add_option("--task", a.task, "Run one run of a sweep folder: DIR INDEX (what the emitted commands call)")
      ->expected(2);
  cmd.add_option("--threads", a.threads, "Each run's --threads")->default_val("1");
  cmd.add_flag("--no-tlog", a.no_tlog, "Each run without mav-<id>.tlog files");
  cmd.add_flag("--quiet", a.quiet, "No progress line");
  add_missions_option(cmd, a.missions);
}

int run_sweep_command(const SweepArgs& a) {
  try {
    const bool sweep_options = !a.scenario.empty() || !a.sets.empty() || a.seeds || !a.out_dir.empty() ||
                               !a.emit.empty() || a.no_tlog || !a.missions.empty();
    if (!a.merge_dir.empty() && (sweep_options || !a.task.empty()))
      throw ConfigError("--merge DIR takes no scenario and no other sweep options");
    if (!a.task.empty() && sweep_options) throw ConfigError("--task DIR INDEX takes no scenario and no other sweep options");
    if (!a.merge_dir.empty()) return merge(absolute_path(a.merge_dir));
    if (!a.task.empty()) return run_task(a);
    return sweep(a);
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace skyweave::apps

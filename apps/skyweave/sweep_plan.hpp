#pragma once
// A parameter sweep's plan: the swept keys with their values (`--set key=v1,v2,...`), the seeds (`--seeds 1..K`),
// and the runs, one per combination (the cartesian product, the first --set varying slowest, the seed fastest),
// each with a deterministic folder name. Everything here is pure: the command checks each run's scenario before
// anything is created (sweep_command.cpp).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace skyweave::apps {

/// One `--set key=v1,v2,...`: the scenario field (dotted path, as for `run --set`) and its values, in order.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// One run of the sweep: its position, its folder under DIR/runs/, one value per axis, and its seed.
struct SweepRun {
  std::size_t index = 0;
  std::string name;
  std::vector<std::string> values;
  uint64_t seed = 0;
};

/// What every run passes on to `skyweave run` besides its --set values and seed.
struct SweepRunOptions {
  std::string threads = "1";
  bool no_tlog = false;
  std::vector<std::string> missions;  // --missions FILE.so, absolute
};

struct SweepPlan {
  std::string scenario;  // absolute path, so a task started from any folder (a cluster node) finds it
  std::vector<SweepAxis> axes;
  std::vector<uint64_t> seeds;
  SweepRunOptions options;
  std::vector<SweepRun> runs;
};

/// More runs than this is almost certainly a typo in a range; refused.
constexpr std::size_t kMaxSweepRuns = 100000;

/// Splits a value list at the commas outside brackets, braces and quotes, so YAML values keep theirs
/// ("50,80" -> 50 | 80; "{model: wifi, rate: 2},{model: range}" -> two values). ConfigError naming `option` for an
/// empty list, an empty value or unbalanced brackets.
std::vector<std::string> split_sweep_values(const std::string& list, const std::string& option);

/// Parses "key=v1,v2,...". ConfigError "--set TEXT: ..." when there is no key or no value.
SweepAxis parse_sweep_axis(const std::string& text);

/// Parses `--seeds`: comma-separated items, each N or A..B (inclusive, A <= B), every seed 0 .. 2^64-1, no seed twice.
std::vector<uint64_t> parse_seed_list(const std::string& text);

/// The runs of `axes` x `seeds` (at most kMaxSweepRuns, else ConfigError), named "NNN-key=value-...-seedS": the
/// index zero-padded to the width of the last one, then the values with characters outside [A-Za-z0-9._+-]
/// replaced by '_' (at most 100 characters in all), so names are unique, sortable and safe as folder names.
std::vector<SweepRun> plan_runs(const std::vector<SweepAxis>& axes, const std::vector<uint64_t>& seeds);

/// The `skyweave run` arguments (after the program name) of `run`, writing into `run_dir`.
std::vector<std::string> run_arguments(const SweepPlan& plan, const SweepRun& run, const std::string& run_dir);

}  // namespace skyweave::apps

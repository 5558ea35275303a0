#pragma once
// One measured run of `skyweave bench`: this very binary's `skyweave run` in a child process (the code path a user
// runs, nothing shortcut), timed from spawn to exit, with the child's own peak resident set (wait4(2)) and the
// figures of its summary.json. Optionally under `valgrind --tool=cachegrind` to count the instructions it executes.
#include <cstdint>
#include <string>
#include <vector>

namespace skyweave::apps {

struct BenchCase {
  std::string scenario;  // YAML file whose first `vehicles:` entry is the swarm (count and columns are set)
  int mavs = 10;
  unsigned threads = 1;
  double duration_s = 0.0;  // > 0: overrides the scenario's duration_s
};

struct BenchResult {
  double sim_s = 0.0;          // simulated seconds flown (summary.json sim_time_s)
  double wall_s = 0.0;         // the whole child process, spawn to exit
  double cpu_s = 0.0;          // user + system time of the child
  long peak_rss_kib = 0;       // the child's peak resident set
  uint64_t packets_delivered = 0;  // summary.json packet_records_delivered
  uint64_t instructions = 0;   // cachegrind's "I refs" (only when counted)
};

/// Columns of a square-ish grid for `mavs` vehicles (6 m apart in the benchmark scenario).
int grid_columns(int mavs);

/// The `skyweave run` arguments for `c`, writing into `out_dir`.
std::vector<std::string> bench_run_args(const BenchCase& c, const std::string& out_dir);

/// Runs `c` once as `exe run ...` into `out_dir` (its log beside it, `out_dir`.log). With `count_instructions` the
/// child runs under valgrind's cachegrind (no cache simulation). Throws std::runtime_error naming the log when the
/// run fails.
BenchResult run_bench_case(const std::string& exe, const BenchCase& c, const std::string& out_dir,
                           bool count_instructions);

/// Whether `valgrind` can be started (on PATH).
bool valgrind_available();

}  // namespace skyweave::apps

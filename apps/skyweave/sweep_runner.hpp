#pragma once
// Runs sweep runs as child processes (`BIN run ...`, posix_spawn with an argument vector: no shell, so no value is
// ever interpreted), at most `jobs` at once, each with stdin from /dev/null and stdout+stderr into its run.log.
// When each ends its record (exit status, signal, wall time) is written into its run folder. A stop signal
// (SIGINT, SIGTERM, SIGHUP) starts no further runs and is passed on to the running ones, which stop at their next
// tick with whole files; the runner returns once they have all ended.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sweep_plan.hpp"

namespace skyweave::apps {

/// Where a sweep stands, for the progress line.
struct SweepTally {
  std::size_t total = 0;
  std::size_t ended = 0;
  std::size_t running = 0;
  std::size_t failed = 0;  // ended with an exit status other than 0
};

/// Runs `plan.runs[i]` for each i of `indices` (in that order) from the sweep folder `dir` with the skyweave
/// binary `bin`; `on_change` is called after each start and end. Returns the stop signal received (0: none).
/// ConfigError when a run folder or log cannot be made.
int run_sweep(const SweepPlan& plan, const std::string& dir, const std::string& bin,
              const std::vector<std::size_t>& indices, unsigned jobs,
              const std::function<void(const SweepTally&)>& on_change);

}  // namespace skyweave::apps

#pragma once
// sweep.csv: one row per planned run, in plan order, built only from the sweep folder (sweep_files.hpp), so a local
// sweep and `skyweave sweep --merge` after GNU parallel or Slurm write the same bytes except the wall-time columns,
// which are the last three. Columns:
//   run, <each swept key>, seed, outcome, exit_status,
//   <every summary.json metric, flattened: nested keys joined with '.', the `mavs` list keyed by MAV id
//    ("mavs.2.outcome"), lists of numbers in one cell separated by spaces; in order of first appearance over the
//    runs; a metric named like an earlier column is prefixed "summary.">,
//   wall_s (the run process, measured by whoever started it), wall_time_s, speed_x_real_time (from summary.json).
// outcome: finished (exit 0, every mission finished), unfinished (exit 0, some mission not), interrupted (a signal),
// bad_input (exit 2), failed (any other exit, or no summary.json), not_run (the run has not ended).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sweep_files.hpp"

namespace skyweave::apps {

/// One summary.json flattened: (column, cell) in the file's order, without the wall-time keys.
using FlatMetrics = std::vector<std::pair<std::string, std::string>>;

struct SweepRunResult {
  std::optional<SweepRunRecord> record;  // none: not ended
  std::optional<FlatMetrics> metrics;    // none: no summary.json
  bool all_missions_finished = false;
  std::string wall_time_s, speed_x_real_time;  // summary.json's wall-clock fields as written
};

/// Flattens summary.json text as described above. ConfigError naming `path` when it is not JSON.
SweepRunResult flatten_summary(const std::string& json_text, const std::string& path);

/// Reads run `run`'s record and summary.json from the sweep folder `dir`.
SweepRunResult read_run_result(const std::string& dir, const SweepRun& run);

std::string run_outcome(const SweepRunResult& result);

/// The whole sweep.csv text; `results[i]` belongs to `plan.runs[i]`.
std::string sweep_csv(const SweepPlan& plan, const std::vector<SweepRunResult>& results);

}  // namespace skyweave::apps

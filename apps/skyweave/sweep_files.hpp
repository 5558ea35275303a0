#pragma once
// The sweep folder, written so that any process on any node can take part (a local sweep, GNU parallel, a Slurm
// array task) and `--merge` can rebuild sweep.csv from it alone:
//   DIR/sweep.json                the plan (written before any run starts)
//   DIR/runs/<name>/              each run's folder (`skyweave run --out`), with
//   DIR/runs/<name>/run.log       the run's stdout and stderr
//   DIR/runs/<name>/sweep-run.json  its exit status, signal and wall time, written when the run has ended
//   DIR/sweep.csv                 one row per run (sweep_table.hpp)
// Every file is written to a temporary name and renamed, so a reader never sees half of one.
#include <optional>
#include <string>

#include "sweep_plan.hpp"

namespace skyweave::apps {

/// How one run ended, as seen by the process that started it.
struct SweepRunRecord {
  int exit_status = 0;       // the run's exit status; 128 + N when signal N ended it
  std::string signal;        // "SIGINT", ... when a signal ended it or stopped it; empty otherwise
  double wall_s = 0.0;       // wall time from start to end of the process
};

std::string sweep_plan_path(const std::string& dir);
std::string sweep_run_dir(const std::string& dir, const SweepRun& run);
std::string sweep_run_log_path(const std::string& dir, const SweepRun& run);
std::string sweep_record_path(const std::string& dir, const SweepRun& run);

/// Writes `text` to `path` through a temporary file in the same folder and a rename; ConfigError on failure.
void write_file_atomically(const std::string& path, const std::string& text);

void write_sweep_plan(const std::string& dir, const SweepPlan& plan);
/// Reads DIR/sweep.json; ConfigError naming the file (and the field) when it is missing or not a sweep plan.
SweepPlan read_sweep_plan(const std::string& dir);

void write_run_record(const std::string& dir, const SweepRun& run, const SweepRunRecord& record);
/// nullopt when the run has not ended (no record); ConfigError when the record is not one.
std::optional<SweepRunRecord> read_run_record(const std::string& dir, const SweepRun& run);

}  // namespace skyweave::apps

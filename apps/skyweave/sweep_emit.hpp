#pragma once
// The same sweep on a cluster, through a workload manager that already exists: `--emit parallel` writes one shell
// command per run for GNU parallel, `--emit slurm` a Slurm job-array script. Every command is
// `BIN sweep --task DIR INDEX` (one run of DIR/sweep.json, its record written beside it), so any node that sees DIR
// and BIN at the same paths (a shared file system) can run any task, and `BIN sweep --merge DIR` writes sweep.csv.
#include <optional>
#include <string>

#include "sweep_plan.hpp"

namespace skyweave::apps {

/// `text` as one word for sh/bash: unchanged when it holds only safe characters, else in single quotes.
std::string shell_quote(const std::string& text);

/// The file name (under DIR) each emitter writes.
constexpr const char* kParallelListName = "parallel.txt";
constexpr const char* kSlurmScriptName = "sweep.sbatch";
/// Slurm writes the tasks' and the merge's own output here (DIR/slurm/); it must exist before the jobs start.
constexpr const char* kSlurmLogFolder = "slurm";

/// One line per run: `BIN sweep --task DIR INDEX`.
std::string parallel_command_list(const SweepPlan& plan, const std::string& bin, const std::string& dir);

/// A bash script that is both the job array (run by sbatch: one run per array task, at most `max_running` at
/// once when given) and its own submitter (run by bash on a login node: submits itself, then a merge job with
/// --dependency=afterany on the array; extra arguments go to both sbatch calls, e.g. --partition=NAME).
std::string slurm_script(const SweepPlan& plan, const std::string& bin, const std::string& dir,
                         std::optional<unsigned> max_running);

/// Slurm's #SBATCH lines cannot quote: a sweep folder whose path needs quoting for the shell (white space, '%',
/// quotes, ...) is refused with a ConfigError naming --out.
void check_slurm_path(const std::string& dir);

}  // namespace skyweave::apps

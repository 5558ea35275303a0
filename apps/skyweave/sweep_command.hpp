#pragma once
// `skyweave sweep`: a parameter sweep as independent `skyweave run` processes, locally (--jobs at once) or on a
// cluster (--emit slurm | parallel), and `--merge` of a sweep folder into sweep.csv (sweep_files.hpp,
// sweep_table.hpp). Exit status: 0 every run ended with 0, 1 some did not (or has not ended), 2 bad input (nothing
// created), 128 + the signal when one stopped the sweep.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace skyweave::apps {

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> sets;  // --set key=v1,v2,...
  std::optional<std::string> seeds;  // --seeds 1..K; none: the scenario's own seed
  std::optional<std::string> jobs;   // --jobs J; parsed here, for a message of our own
  std::string out_dir;
  std::vector<std::string> emit;     // slurm, parallel
  std::string merge_dir;             // --merge DIR
  std::vector<std::string> task;     // --task DIR INDEX (what the emitted commands run)
  std::string threads = "1";
  bool no_tlog = false;
  bool quiet = false;
  std::vector<std::string> missions;
};

void add_sweep_options(CLI::App& cmd, SweepArgs& args);
int run_sweep_command(const SweepArgs& args);

}  // namespace skyweave::apps

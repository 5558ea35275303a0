#pragma once
// `skyweave bench`: the whole-run benchmark. Flies the benchmark scenario (scenarios/bench-swarm.yaml) through
// `skyweave run` for each swarm size and thread count, repeats each case, and prints one Markdown table of medians
// and spreads (README "Benchmarks" is that table). Every repetition is a row of bench.csv in the output folder.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace skyweave::apps {

struct BenchArgs {
  std::string scenario = "scenarios/bench-swarm.yaml";
  std::vector<int> mavs{10, 100, 1000};
  bool large = false;  // adds 5000 MAVs
  std::vector<unsigned> threads{1, 2};
  int repeat = 3;
  double duration_s = 0.0;  // > 0: shortens every run (the tests' short mode)
  bool instructions = false;
  double instructions_duration_s = 10.0;  // simulated seconds of the cachegrind run (it is ~20x slower)
  std::string out_dir;  // empty: a temporary folder, removed afterwards
  bool keep = false;    // keep every run folder (tlogs of 1000 MAVs are ~200 MB per run)
};

void add_bench_options(CLI::App& cmd, BenchArgs& args);
int run_bench(const BenchArgs& args);

}  // namespace skyweave::apps

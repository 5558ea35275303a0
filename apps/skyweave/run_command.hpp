#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace skyweave::apps {

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  std::string speed = "max";
  std::optional<uint64_t> seed;
  std::vector<std::string> sets;
  bool quiet = false;
  bool no_tlog = false;
};

void add_run_options(CLI::App& cmd, RunArgs& args);
int run_scenario(const RunArgs& args);
int validate_scenario(const std::string& path);
int list_registered();

}  // namespace skyweave::apps

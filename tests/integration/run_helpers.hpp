#pragma once
// Runs a scenario end to end in-process (as `skyweave run --speed max` would) and reads its outputs.
#include <string>
#include <vector>

#include "skyweave/analysis/run_data.hpp"
#include "skyweave/engine/scenario.hpp"

namespace skyweave::testing {

std::string source_dir();
/// Runs the scenario to completion into a fresh folder under the test temp dir; returns the folder.
std::string run_scenario(const std::string& scenario_rel_path, const std::string& run_name,
                         const std::vector<engine::Override>& overrides = {});
std::string read_file(const std::string& path);

/// First time of `event` for `mav` in the run's events (or -1).
double first_event(const analysis::RunData& run, MavId mav, const std::string& event);

}  // namespace skyweave::testing

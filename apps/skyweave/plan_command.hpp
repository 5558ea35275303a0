#pragma once
// `skyweave plan coverage`: a minimum-energy coverage plan (src/planning) written as one .waypoints and one .plan
// mission per drone, with metrics.json / metrics.csv, and a short table on stdout.
#include <CLI/CLI.hpp>

namespace skyweave::apps {

void add_plan_command(CLI::App& app);

}  // namespace skyweave::apps

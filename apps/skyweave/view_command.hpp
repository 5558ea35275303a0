#pragma once
// The web view from the command line: `skyweave run ... --view [PORT]` (open_live_view) and `skyweave view RUN_DIR`
// (a finished run replayed in the same page). README "Watching a run".
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "skyweave/io/live_view.hpp"

namespace skyweave::engine {
struct ScenarioConfig;
}

namespace skyweave::apps {

void add_view_command(CLI::App& app);

/// The live view of a run about to start, listening on 127.0.0.1:`port_text` ("" = a free port), said on stderr.
/// ConfigError (exit 2) for a bad or busy port, and in a build without the view.
std::unique_ptr<io::LiveView> open_live_view(const engine::ScenarioConfig& scenario, const std::string& port_text, bool paced);

}  // namespace skyweave::apps

#pragma once
// `skyweave run` with bridged vehicles (scenario `net: {bridge: ...}`, progressive emulation) and external agents
// (`ncu_port:`): the pacing rule, the sockets' set-up and their end-of-run report.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/engine/simulation.hpp"
#include "skyweave/io/ncu_bridge.hpp"
#include "skyweave/io/ncu_port.hpp"

namespace skyweave::apps {

/// Why the run cannot go at `speed_factor` (0 = max) with the scenario's bridges and NCU ports; nullopt when it can.
std::optional<std::string> bridge_pacing_error(const engine::ScenarioConfig& sc, double speed_factor);
/// Opens and attaches every bridge and says on stderr where they listen (ConfigError when a socket cannot bind).
std::vector<std::unique_ptr<io::NcuBridge>> open_bridges(engine::Simulation& sim);
/// One stderr line per bridge: packets sent, received and dropped.
void report_bridges(const std::vector<std::unique_ptr<io::NcuBridge>>& bridges);
/// The same for external agents' NCU ports.
std::vector<std::unique_ptr<io::NcuPort>> open_ncu_ports(engine::Simulation& sim);
void report_ncu_ports(const std::vector<std::unique_ptr<io::NcuPort>>& ports);

}  // namespace skyweave::apps

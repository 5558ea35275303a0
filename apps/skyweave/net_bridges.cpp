#include "net_bridges.hpp"

#include <iostream>

namespace skyweave::apps {

std::optional<std::string> bridge_pacing_error(const engine::ScenarioConfig& sc, double speed_factor) {
  if (speed_factor > 0.0) return std::nullopt;
  for (const auto& v : sc.vehicles) {
    if (!v.bridge) continue;
    // packets over a bridge travel in real time: unpaced, simulated seconds would pass between two datagrams
    return v.bridge->where + ": MAV " + std::to_string(v.id) +
           " talks over a real UDP bridge, so the run must be paced to real time: add --speed 1";
  }
  for (const auto& v : sc.vehicles) {
    if (!v.ncu_port) continue;
    return v.ncu_port_where + ": MAV " + std::to_string(v.id) +
           "'s NCU is open to an agent outside skyweave, so the run must be paced to real time: add --speed 1";
  }
  return std::nullopt;
}

std::vector<std::unique_ptr<io::NcuBridge>> open_bridges(engine::Simulation& sim) {
  auto bridges = io::attach_bridges(sim);
  for (const auto& b : bridges) std::cerr << "skyweave: network bridge " << b->description() << "\n";
  return bridges;
}

void report_bridges(const std::vector<std::unique_ptr<io::NcuBridge>>& bridges) {
  for (const auto& b : bridges) {
    const auto& c = b->counters();
    std::cerr << "skyweave: network bridge " << b->description() << ": sent " << c.sent << ", received " << c.received
              << ", send failures " << c.send_failed << ", malformed " << c.malformed << ", not for it "
              << c.not_for_us << "\n";
  }
}

}  // namespace skyweave::apps

namespace skyweave::apps {

std::vector<std::unique_ptr<io::NcuPort>> open_ncu_ports(engine::Simulation& sim) {
  auto ports = io::attach_ncu_ports(sim);
  for (const auto& p : ports) std::cerr << "skyweave: NCU port for an external agent, " << p->description() << "\n";
  return ports;
}

void report_ncu_ports(const std::vector<std::unique_ptr<io::NcuPort>>& ports) {
  for (const auto& p : ports) {
    const auto& c = p->counters();
    std::cerr << "skyweave: NCU port " << p->description() << ": sent in " << c.sent_in << ", delivered out "
              << c.delivered_out << ", undeliverable " << c.undeliverable << ", malformed " << c.malformed
              << ", wrong source " << c.wrong_source << "\n";
  }
}

}  // namespace skyweave::apps

#pragma once
// The application registers every built-in extension explicitly, in one place, then the missions of the
// plug-in libraries the scenario and the command line name.
#include <vector>

#include "mission_plugins.hpp"
#include "skyweave/agent/agent.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::apps {

struct Registries {
  MissionPlugins plugins;  // first: outlives the registry whose factories point into it
  agent::MissionRegistry missions;
  net::NetworkRegistry networks;
};

Registries make_registries();

/// Adds the missions of each library, in order (ConfigError naming the library and where it was named).
void load_mission_libraries(Registries& registries, const std::vector<MissionLibrarySpec>& libraries);

}  // namespace skyweave::apps

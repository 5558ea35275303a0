#pragma once
// The application registers every built-in extension explicitly, in one place.
#include "skyweave/agent/agent.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::apps {

struct Registries {
  agent::MissionRegistry missions;
  net::NetworkRegistry networks;
};

Registries make_registries();

}  // namespace skyweave::apps

#pragma once
#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {
void register_link_probe(MissionRegistry& r);
}

#pragma once
#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {
void register_relay_circle(MissionRegistry& r);
}

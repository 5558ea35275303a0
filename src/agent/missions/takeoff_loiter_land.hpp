#pragma once
#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {
void register_takeoff_loiter_land(MissionRegistry& r);
}

#pragma once
#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {
/// "fly-mission": upload a .plan / .waypoints mission and fly it in AUTO.
void register_fly_mission(MissionRegistry& r);
}

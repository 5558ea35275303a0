#pragma once
#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {
void register_leader_follower(MissionRegistry& r);
}

#pragma once
// The missions that ship with skyweave, registered explicitly by the application.
#include "skyweave/agent/agent.hpp"

namespace skyweave::agent {

void register_builtin_missions(MissionRegistry& registry);

}  // namespace skyweave::agent

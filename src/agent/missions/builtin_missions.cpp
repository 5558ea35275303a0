#include "skyweave/agent/builtin_missions.hpp"

#include "takeoff_loiter_land.hpp"

namespace skyweave::agent {

void register_builtin_missions(MissionRegistry& registry) { register_takeoff_loiter_land(registry); }

}  // namespace skyweave::agent

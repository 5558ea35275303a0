#include "skyweave/agent/builtin_missions.hpp"

#include "coverage.hpp"
#include "fly_mission.hpp"
#include "leader_follower.hpp"
#include "link_probe.hpp"
#include "relay_circle.hpp"
#include "takeoff_loiter_land.hpp"

namespace skyweave::agent {

void register_builtin_missions(MissionRegistry& registry) {
  register_takeoff_loiter_land(registry);
  register_link_probe(registry);
  register_relay_circle(registry);
  register_fly_mission(registry);
  register_leader_follower(registry);
  register_coverage(registry);
}

}  // namespace skyweave::agent

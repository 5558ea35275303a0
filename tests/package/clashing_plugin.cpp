// A plug-in registering a built-in mission's name: the loader must refuse it rather than replace the built-in.
#include <memory>

#include "skyweave/agent/plugin.hpp"

namespace {
class Idle final : public skyweave::agent::Agent {};

void register_clash(skyweave::agent::MissionRegistry& r) {
  r.add("takeoff-loiter-land", "a second mission of the same name",
        [](const skyweave::agent::MissionSetup&) { return std::make_unique<Idle>(); });
}
}  // namespace

SKYWEAVE_MISSION_PLUGIN(register_clash)

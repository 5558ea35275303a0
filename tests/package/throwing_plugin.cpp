// A plug-in whose registration fails: its message must reach the user.
#include "skyweave/agent/plugin.hpp"

namespace {
void register_nothing(skyweave::agent::MissionRegistry&) {
  throw skyweave::ConfigError("this plug-in refuses to register (test)");
}
}  // namespace

SKYWEAVE_MISSION_PLUGIN(register_nothing)

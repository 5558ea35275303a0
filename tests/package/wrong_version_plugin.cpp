// A plug-in whose entry points claim another skyweave version (what an old build of a mission library looks
// like): the loader must refuse it before calling its registration function.
#include "skyweave/agent/plugin.hpp"

extern "C" const char* skyweave_plugin_built_against_v1() { return "0.0.0-other"; }
extern "C" const char* skyweave_plugin_error_v1() { return ""; }
extern "C" int skyweave_register_missions_v1(skyweave::agent::MissionRegistry* registry, const char*) {
  registry->add("never-registered", "must not be reached", {});
  return skyweave::agent::plugin::kRegistered;
}

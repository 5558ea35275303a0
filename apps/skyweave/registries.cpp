#include "registries.hpp"

#include "skyweave/agent/builtin_missions.hpp"
#ifdef SKYWEAVE_HAVE_NS3
#include "skyweave/net_ns3/ns3_network_model.hpp"
#endif

namespace skyweave::apps {

Registries make_registries() {
  Registries r;
  agent::register_builtin_missions(r.missions);
  net::register_builtin_network_models(r.networks);
#ifdef SKYWEAVE_HAVE_NS3
  net_ns3::register_ns3_network_model(r.networks);
#endif
  return r;
}

void load_mission_libraries(Registries& registries, const std::vector<MissionLibrarySpec>& libraries) {
  for (const auto& library : libraries) registries.plugins.load(library, registries.missions);
}

}  // namespace skyweave::apps

// libFuzzer target: the scenario loader (YAML with anchors and aliases, count shorthands, overrides of every
// section) and `skyweave validate`'s checks. Bad input must end in a ConfigError, quickly: any other exception, a
// crash, a hang (libFuzzer's -timeout) or a memory blow-up (-rss_limit_mb) is a finding.
#include <cstdint>
#include <string>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/agent/agent.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/net/registry.hpp"

using namespace skyweave;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const agent::MissionRegistry missions = [] {
    agent::MissionRegistry r;
    agent::register_builtin_missions(r);
    return r;
  }();
  static const net::NetworkRegistry networks = [] {
    net::NetworkRegistry r;
    net::register_builtin_network_models(r);
    return r;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const engine::ScenarioConfig sc = engine::parse_scenario(text, "fuzz.yaml");
    engine::check_scenario(sc, missions, networks);
  } catch (const ConfigError&) {
  }
  return 0;
}

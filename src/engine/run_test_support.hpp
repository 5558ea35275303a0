#pragma once
// For the engine's tests that fly a whole scenario: the built-in missions and network models, and a file's bytes.
#include <fstream>
#include <sstream>
#include <string>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::engine::testing_support {

struct BuiltinRegistries {
  BuiltinRegistries() {
    agent::register_builtin_missions(missions);
    net::register_builtin_network_models(networks);
  }
  agent::MissionRegistry missions;
  net::NetworkRegistry networks;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace skyweave::engine::testing_support

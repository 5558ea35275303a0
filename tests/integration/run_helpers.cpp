#include "run_helpers.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/net/registry.hpp"
#ifdef SKYWEAVE_HAVE_NS3
#include "skyweave/net_ns3/ns3_network_model.hpp"
#endif

namespace skyweave::testing {

std::string source_dir() {
  const char* s = std::getenv("SKYWEAVE_SOURCE_DIR");
  return s ? s : ".";
}

std::string run_scenario(const std::string& rel, const std::string& run_name, const std::vector<engine::Override>& overrides) {
  agent::MissionRegistry missions;
  agent::register_builtin_missions(missions);
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
#ifdef SKYWEAVE_HAVE_NS3
  net_ns3::register_ns3_network_model(networks);
#endif
  const auto sc = engine::load_scenario(source_dir() + "/" + rel, overrides);
  engine::RunOptions o;
  // one folder per process: ctest runs test cases of one binary in parallel processes
  o.out_dir = ::testing::TempDir() + "/skyweave-it-" + std::to_string(getpid()) + "/" + run_name;
  std::filesystem::remove_all(o.out_dir);
  {
    engine::Simulation sim(sc, missions, networks, o);
    while (sim.step()) {
    }
    sim.finish(0.0);
  }
  return o.out_dir;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double first_event(const analysis::RunData& run, MavId mav, const std::string& event) {
  for (const auto& e : run.events)
    if (e.mav == mav && e.event == event) return e.time_s;
  return -1.0;
}

}  // namespace skyweave::testing

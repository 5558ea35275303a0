// Seeded mutation fuzzing of everything a user hands skyweave as text: scenario YAML, QGC .plan / QGC WPL
// mission files and ArduPilot .parm files. Every mutant must either load or fail with a ConfigError that
// names the file — never another exception, a crash or a hang. Mutations: byte flips, deletions, insertions
// of YAML/JSON syntax characters and digits, line duplication and truncation, from the shipped files.
// SKYWEAVE_FUZZ_SCALE=N runs N times as many mutants (with other seeds) for a longer campaign.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/core/rng.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/mission/mission_files.hpp"
#include "skyweave/net/registry.hpp"
#ifdef SKYWEAVE_HAVE_NS3
#include "skyweave/net_ns3/ns3_network_model.hpp"
#endif

namespace skyweave::engine {
namespace {

std::string source_file(const std::string& rel) {
  const char* src = std::getenv("SKYWEAVE_SOURCE_DIR");
  EXPECT_NE(src, nullptr);
  std::ifstream in(std::string(src ? src : ".") + "/" + rel);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_FALSE(ss.str().empty()) << rel;
  return ss.str();
}

std::string mutate(const std::string& text, Rng& rng) {
  static const std::string kSyntax = ":{}[],-#\"'\n \t0123456789.e-+&*!|>%@`\\\x01\xff";
  std::string s = text;
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int k = 0; k < edits && !s.empty(); ++k) {
    const size_t at = rng.below(s.size());
    switch (rng.below(6)) {
      case 0: s[at] = static_cast<char>(rng.below(256)); break;
      case 1: s.erase(at, 1 + rng.below(8)); break;
      case 2: s.insert(at, 1, kSyntax[rng.below(kSyntax.size())]); break;
      case 3: s.insert(at, std::to_string(static_cast<int64_t>(rng.next_u64() % 2000000) - 1000000)); break;
      case 4: {  // duplicate the line holding `at`
        const size_t b = s.rfind('\n', at), e = s.find('\n', at);
        const size_t begin = b == std::string::npos ? 0 : b + 1, end = e == std::string::npos ? s.size() : e + 1;
        s.insert(begin, s.substr(begin, end - begin));
        break;
      }
      default: s.resize(at); break;
    }
  }
  return s;
}

int fuzz_scale() {
  const char* s = std::getenv("SKYWEAVE_FUZZ_SCALE");
  return s ? std::max(1, std::atoi(s)) : 1;
}

template <class Load>
void fuzz(const std::string& name, const std::string& text, Load load, int mutants) {
  mutants *= fuzz_scale();
  Rng rng = RngStreams(4 + static_cast<uint64_t>(fuzz_scale()) - 1).derive("fuzz/" + name);
  int loaded = 0, rejected = 0;
  for (int i = 0; i < mutants; ++i) {
    const std::string m = mutate(text, rng);
    try {
      load(m);
      ++loaded;
    } catch (const ConfigError& e) {
      ++rejected;
      EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << "error does not name the file: " << e.what();
    }
    // any other exception escapes and fails the test with the mutant's index
  }
  EXPECT_GT(rejected, mutants / 10) << name;  // the mutations do break things
  ::testing::Test::RecordProperty(name + "_loaded", loaded);
}

// Loaded scenarios are also checked as `skyweave validate` does: their network model (ns-3 included, whose
// own parser aborts the process on malformed attribute values) and missions are built from the mutant.
TEST(InputFuzz, ScenarioYaml) {
  agent::MissionRegistry missions;
  agent::register_builtin_missions(missions);
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
#ifdef SKYWEAVE_HAVE_NS3
  net_ns3::register_ns3_network_model(networks);
#endif
  for (const char* f : {"scenarios/three-mav.yaml", "scenarios/end-to-end.yaml", "scenarios/node-to-node.yaml",
                        "scenarios/node-to-node-802154.yaml"}) {
    const std::string text = source_file(f);
    fuzz(f, text, [&](const std::string& m) { check_scenario(parse_scenario(m, f), missions, networks); }, 1500);
  }
}

// A settings key `key` of `s` (or, for a list or mapping value, the keys under it) holds `value`.
bool settings_hold(const Settings& s, const std::string& key, const std::string& value) {
  const YAML::Node v = YAML::Load(value);
  if (v.IsScalar()) return s.has(key) && s.values().at(key).text == v.Scalar();
  if (v.IsNull()) return s.has(key) && s.values().at(key).text.empty();
  return !s.subtree(key).empty() && !s.has(key);
}

/// Whether a loaded scenario shows the override `key=value`; false for keys that can never load.
bool override_visible(const ScenarioConfig& sc, const std::string& key, const std::string& value) {
  const double number = std::strtod(value.c_str(), nullptr);
  if (key == "network.range_m") return settings_hold(sc.network, "range_m", value);
  if (key == "vehicles.0.params.altitude_m") return settings_hold(sc.vehicles.at(0).mission_params, "altitude_m", value);
  if (key == "duration_s") return sc.duration && *sc.duration == Duration::from_seconds(number);
  if (key == "home.lat_deg") return sc.home.lat_deg == number;
  if (key == "seed") return sc.seed == std::strtoull(value.c_str(), nullptr, 10);
  if (key == "network") {  // the whole mapping replaced: the value's keys, none of the file's
    const YAML::Node v = YAML::Load(value);
    if (!v.IsMap() || sc.network.has("range_m") || sc.network.has("latency_ms")) return false;
    for (const auto& kv : v)
      if (!settings_hold(sc.network, kv.first.as<std::string>(), YAML::Dump(kv.second))) return false;
    return true;
  }
  return false;
}

// Every `--set key=value` pair from a list of good and bad keys and values either shows in the loaded
// scenario or is a ConfigError that names the key (as the field it reached, or as the --set itself).
TEST(InputFuzz, ScenarioOverrides) {
  const std::string text = source_file("scenarios/three-mav.yaml");
  static const char* kKeys[] = {"network.range_m", "vehicles.0.params.altitude_m", "vehicles.9.id", "duration_s",
                                "home.lat_deg", "vehicles", "network", "seed", "vehicles.0", "a..b", ".", ""};
  static const char* kValues[] = {"1", "-1", "abc", "[1, 2]", "{x: 1}", "", "1e400", "nan", ":", "- a"};
  int applied = 0, rejected = 0;
  for (const std::string key : kKeys) {
    for (const std::string value : kValues) {
      const std::string where = "--set " + key + "=" + value;
      try {
        const ScenarioConfig sc = parse_scenario(text, "three-mav.yaml", {{key, value}});
        EXPECT_TRUE(override_visible(sc, key, value)) << where << " loaded but does not show";
        ++applied;
      } catch (const ConfigError& e) {
        const std::string msg = e.what();
        const std::string field = key.substr(0, key.find('.'));
        const bool names_it = msg.rfind("--set " + key, 0) == 0 || msg.find("field '" + field) != std::string::npos;
        EXPECT_TRUE(names_it) << where << ": " << msg;
        ++rejected;
      }
    }
  }
  EXPECT_EQ(applied + rejected, static_cast<int>(std::size(kKeys) * std::size(kValues)));
  EXPECT_GE(applied, 20);  // the good values of the settings keys, and {x: 1} for `network`
  EXPECT_GE(rejected, 60);
}

TEST(InputFuzz, MissionFiles) {
  for (const char* f : {"scenarios/missions/square.plan", "scenarios/missions/square.waypoints"}) {
    const std::string text = source_file(f);
    fuzz(f, text, [&](const std::string& m) { (void)mission::parse_mission_text(m, f); }, 2000);
  }
}

TEST(InputFuzz, ParmFiles) {
  const std::string text = "# fuzz base\nWPNAV_SPEED 500\nRTL_ALT,1500\nPILOT_Y_RATE 90.5\n  ATC_ANGLE_BOOST 1 # boost\n";
  const std::string path = ::testing::TempDir() + "/fuzz.parm";
  fuzz(path, text,
       [&](const std::string& m) {
         std::ofstream(path, std::ios::binary) << m;
         (void)load_parm_file(path);
       },
       1000);
}

}  // namespace
}  // namespace skyweave::engine

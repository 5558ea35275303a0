// Hostile scenario input: an alias bomb, bytes that are not UTF-8, endless or oversized files. Each is a
// ConfigError naming the file (and line), promptly, never a hang, a crash or an exhausted memory.
#include <gtest/gtest.h>

#include <string>

#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"
#include "skyweave/mission/mission_files.hpp"

namespace skyweave::engine {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_scenario(yaml, "hostile.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// The classic 9-level "billion laughs": each level a list of nine aliases of the one before (10^9 leaves).
std::string billion_laughs(const std::string& where) {
  const std::string indent = where == "top" ? "" : "  ";
  std::string y = where == "top" ? "" : "name: bomb\nnetwork:\n  model: range\n";
  y.append(indent).append("a0: &a0 [\"lol\"]\n");
  for (int i = 1; i <= 9; ++i) {
    const std::string n = std::to_string(i), prev = std::to_string(i - 1);
    y.append(indent).append("a").append(n).append(": &a").append(n).append(" [*a").append(prev);
    for (int k = 1; k < 9; ++k) y.append(",*a").append(prev);
    y.append("]\n");
  }
  return y;
}

// Refused, not expanded: without the node budget this test does not end (ctest's timeout catches that); how fast
// the refusal is belongs to no unit test (tests/cli/hostile_input_test.sh bounds the command at 10 s).
TEST(ScenarioLimits, AliasBombIsRefused) {
  for (const std::string where : {"top", "network"}) {
    const std::string e = error_of(billion_laughs(where));
    EXPECT_NE(e.find("hostile.yaml:"), std::string::npos) << e;
    EXPECT_NE(e.find("expands to more than 1000000 YAML nodes"), std::string::npos) << e;
  }
}

TEST(ScenarioLimits, ModestAliasesStillWork) {
  const auto sc = parse_scenario(
      "name: aliases\nhome: &h {lat_deg: 43.0, lon_deg: -78.7, alt_m: 180}\n"
      "vehicles:\n  - {id: 1, mission: takeoff-loiter-land, params: &p {loiter_s: 3}}\n"
      "  - {id: 2, mission: takeoff-loiter-land, params: *p}\n",
      "aliases.yaml");
  EXPECT_EQ(sc.vehicles.size(), 2u);
}

TEST(ScenarioLimits, TextThatIsNotUtf8NamesItsLine) {
  const std::string e = error_of("description: fine\nname: \"caf\xE9\"\n");
  EXPECT_NE(e.find("hostile.yaml:2: 'caf...' is not valid UTF-8"), std::string::npos) << e;
}

// `skyweave validate` used to call these ok and `run` failed later without file or line, leaving a run folder.
TEST(ScenarioLimits, ArduPilotParametersAreCheckedWhereTheyAreWritten) {
  EXPECT_EQ(error_of("name: t\nautopilot:\n  WPNAV_SPED: 500\nvehicles: [{id: 1}]\n"),
            "hostile.yaml:3: field 'autopilot.WPNAV_SPED': unknown ArduCopter parameter 'WPNAV_SPED' (did you mean "
            "WPNAV_SPEED?)");
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    autopilot: {FORMAT_VERSION: 3}\n"),
            "hostile.yaml:4: field 'vehicles.0.autopilot.FORMAT_VERSION': parameter 'FORMAT_VERSION' is read-only");
  try {
    (void)parse_parm_text("# defaults\nRTL_ALT 1500\nNOPE_PARAM 1\n", "site.parm");
    ADD_FAILURE() << "an unknown name in a .parm file was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "site.parm:3: unknown ArduCopter parameter 'NOPE_PARAM'");
  }
}

TEST(ScenarioLimits, EndlessOrMissingFilesAreConfigErrors) {
  auto load_error = [](auto&& load) -> std::string {
    try {
      load();
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(load_error([] { (void)load_scenario("/dev/zero"); }), "/dev/zero: scenario file is larger than 16 MiB; not a file skyweave reads");
  EXPECT_EQ(load_error([] { (void)mission::read_mission_file("/dev/zero"); }),
            "/dev/zero: mission file is larger than 16 MiB; not a file skyweave reads");
  EXPECT_EQ(load_error([] { (void)load_parm_file("/dev/zero"); }),
            "/dev/zero: parameter file is larger than 16 MiB; not a file skyweave reads");
  EXPECT_EQ(load_error([] { (void)load_scenario("/"); }), "/: cannot read scenario file: it is a directory");
}

}  // namespace
}  // namespace skyweave::engine

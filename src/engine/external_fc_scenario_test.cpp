// The scenario's `fc:` key: built-in by default, `fc: {connect: ...}` for an external flight controller.
#include <gtest/gtest.h>

#include "skyweave/engine/scenario.hpp"

namespace skyweave::engine {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_scenario(yaml, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExternalFcScenario, BuiltinIsTheDefaultAndMixesWithExternalOnes) {
  const ScenarioConfig sc = parse_scenario(R"(name: t
vehicles:
  - id: 1
  - id: 2
    fc: {connect: tcp:127.0.0.1:5770}
  - id: 3
    fc: builtin
)", "s.yaml");
  ASSERT_EQ(sc.vehicles.size(), 3u);
  EXPECT_FALSE(sc.vehicles[0].fc.external());
  EXPECT_TRUE(sc.vehicles[1].fc.external());
  EXPECT_EQ(sc.vehicles[1].fc.connect, "tcp:127.0.0.1:5770");
  EXPECT_EQ(sc.vehicles[1].fc.where, "s.yaml:5: field 'vehicles.1.fc.connect'");
  EXPECT_FALSE(sc.vehicles[2].fc.external());
  EXPECT_TRUE(sc.has_external_fc());
  EXPECT_FALSE(parse_scenario("name: t\nvehicles: [{id: 1}, {id: 2, fc: builtin}]\n", "s.yaml").has_external_fc());
}

TEST(ExternalFcScenario, OverridableFromTheCommandLine) {
  const ScenarioConfig sc =
      parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml", {{"vehicles.0.fc.connect", "udp:10.0.0.2:14550"}});
  EXPECT_EQ(sc.vehicles[0].fc.connect, "udp:10.0.0.2:14550");
}

TEST(ExternalFcScenario, BadValuesNameFileLineAndField) {
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    fc: sitl\n"),
            "s.yaml:4: field 'vehicles.0.fc': 'sitl': expected builtin or {connect: ENDPOINT}, e.g. {connect: "
            "tcp:127.0.0.1:5760}");
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    fc: {conect: tcp:a:1}\n"),
            "s.yaml:4: field 'vehicles.0.fc.conect': unknown field (did you mean connect?); expected one of: connect");
  EXPECT_NE(error_of("name: t\nvehicles:\n  - id: 1\n    fc: {}\n").find("s.yaml:4: field 'vehicles.0.fc': missing 'connect'"),
            std::string::npos);
  EXPECT_NE(error_of("name: t\nvehicles:\n  - id: 1\n    fc: [tcp:a:1]\n").find("s.yaml:4: field 'vehicles.0.fc': expected"),
            std::string::npos);
  EXPECT_NE(error_of("name: t\nvehicles:\n  - id: 1\n    fc: {connect: [1]}\n").find("field 'vehicles.0.fc.connect': expected a single value"),
            std::string::npos);
}

TEST(ExternalFcScenario, OneExternalControllerPerEntryAndNoParametersForIt) {
  EXPECT_NE(error_of("name: t\nvehicles:\n  - count: 2\n    fc: {connect: tcp:127.0.0.1:5760}\n")
                .find("s.yaml:3: field 'vehicles.0.count': an external flight controller"),
            std::string::npos);
  EXPECT_NE(error_of("name: t\nvehicles:\n  - id: 1\n    fc: {connect: tcp:127.0.0.1:5760}\n    autopilot: {RTL_ALT: 100}\n")
                .find("s.yaml:5: field 'vehicles.0.autopilot': not applied to an external flight controller"),
            std::string::npos);
}

}  // namespace
}  // namespace skyweave::engine

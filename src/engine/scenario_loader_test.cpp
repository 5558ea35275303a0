#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "skyweave/engine/scenario.hpp"

namespace skyweave::engine {
namespace {

const char* kGood = R"(name: t
seed: 7
duration_s: 60
home: {lat_deg: 43.0, lon_deg: -78.0, alt_m: 100}
network:
  model: range
  range_m: 50
vehicles:
  - id: 1
    mission: takeoff-loiter-land
    params: {altitude_m: 5}
  - count: 3
    north_m: 9
    spacing_north_m: 9
    mission: takeoff-loiter-land
    params: {wait_for_message: true}
)";

std::string error_of(const std::string& yaml, const std::vector<Override>& o = {}) {
  try {
    (void)parse_scenario(yaml, "s.yaml", o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, ParsesVehiclesCountShorthandAndNetwork) {
  const ScenarioConfig sc = parse_scenario(kGood, "s.yaml");
  EXPECT_EQ(sc.name, "t");
  EXPECT_EQ(sc.seed, 7u);
  ASSERT_TRUE(sc.duration);
  EXPECT_EQ(*sc.duration, Duration::s(60));
  ASSERT_EQ(sc.vehicles.size(), 4u);
  EXPECT_EQ(sc.vehicles[1].id, 2);
  EXPECT_DOUBLE_EQ(sc.vehicles[1].north_m, 9.0);
  EXPECT_DOUBLE_EQ(sc.vehicles[3].north_m, 27.0);
  EXPECT_EQ(sc.vehicles[3].id, 4);
  EXPECT_EQ(sc.vehicles[3].mission_params.get_string("wait_for_message", ""), "true");
  EXPECT_EQ(sc.network_model, "range");
  EXPECT_DOUBLE_EQ(sc.network.get_double("range_m", 0), 50.0);
}

// Ids above 255 (issue 12, item 3): up to 65534 (65535 is kBroadcastId); their flight controllers' MAVLink system ids
// repeat 1..255
TEST(ScenarioLoader, VehicleIdsRunTo65534WithEightBitSystemIds) {
  const ScenarioConfig sc = parse_scenario("name: t\nvehicles:\n  - {id: 255, count: 2}\n  - id: 65534\n", "s.yaml");
  ASSERT_EQ(sc.vehicles.size(), 3u);
  EXPECT_EQ(sc.vehicles[1].id, 256);
  EXPECT_EQ(sc.vehicles[2].id, 65534);
  EXPECT_EQ(mavlink_sysid_of(255), 255);
  EXPECT_EQ(mavlink_sysid_of(256), 1);
  EXPECT_EQ(mavlink_sysid_of(510), 255);
  EXPECT_EQ(mavlink_sysid_of(511), 1);
  EXPECT_EQ(mavlink_sysid_of(65534), 1 + 65533 % 255);
  EXPECT_NE(error_of("name: t\nvehicles: [{id: 65535}]\n").find("field 'vehicles.0.id'"), std::string::npos);
  EXPECT_NE(error_of("name: t\nvehicles: [{id: 65534, count: 2}]\n").find("vehicles.0"), std::string::npos);
}

TEST(ScenarioLoader, BatteryAndEnergyModelDefaultsTopLevelAndPerVehicle) {
  const ScenarioConfig d = parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml");
  EXPECT_EQ(d.vehicles[0].battery.capacity_mah, 10000.0);
  EXPECT_FALSE(d.vehicles[0].battery.unlimited);
  EXPECT_EQ(d.energy_model.a_j_per_m, 0.1164);
  const ScenarioConfig sc = parse_scenario(
      "name: t\nbattery: {capacity_mah: 5000, cells: 3}\nenergy_model: {a_j_per_m: 50, b_j_per_deg: 0.5}\n"
      "vehicles:\n  - id: 1\n  - {id: 2, battery: {unlimited: true}}\n",
      "s.yaml");
  EXPECT_EQ(sc.vehicles[0].battery.capacity_mah, 5000.0);
  EXPECT_EQ(sc.vehicles[0].battery.cells, 3);
  EXPECT_EQ(sc.vehicles[1].battery.capacity_mah, 5000.0);  // the top level's, keys left out
  EXPECT_TRUE(sc.vehicles[1].battery.unlimited);
  EXPECT_EQ(sc.energy_model.a_j_per_m, 50.0);
  EXPECT_EQ(sc.energy_model.b_j_per_deg, 0.5);
  EXPECT_NE(error_of("name: t\nbattery: {capacity_ma: 5}\nvehicles: [{id: 1}]\n")
                .find("s.yaml:2: field 'battery.capacity_ma': unknown field (did you mean capacity_mah?)"),
            std::string::npos);
  EXPECT_NE(error_of("name: t\nbattery: {cells: 0}\nvehicles: [{id: 1}]\n").find("field 'battery.cells'"), std::string::npos);
}

TEST(ScenarioLoader, ErrorsNameFileLineAndField) {
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    nrth_m: 3\n"),
            "s.yaml:4: field 'vehicles.0.nrth_m': unknown field (did you mean north_m?); expected one of: autopilot, "
            "battery, columns, companion_failsafe, count, defaults, east_m, ekf_warmup_s, fc, id, mission, ncu_port, net, "
            "north_m, params, spacing_east_m, spacing_north_m, start_s, yaw_deg");
  EXPECT_EQ(error_of("name: t\nseed: abc\nvehicles: [{id: 1}]\n"), "s.yaml:2: field 'seed': expected an integer in [0, 18446744073709551615], got 'abc'");
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n  - id: 1\n"), "s.yaml:4: field 'vehicles.1.id': duplicate vehicle id 1");
  EXPECT_EQ(error_of("name: t\nhome: {lat_deg: 95}\nvehicles: [{id: 1}]\n"),
            "s.yaml:2: field 'home.lat_deg': value 95 is outside [-89.9, 89.9]");
  EXPECT_NE(error_of("name: t\nvehicles: [\n").find("s.yaml:"), std::string::npos);  // syntax error has a line
  EXPECT_EQ(error_of("name: t\n"), "s.yaml:1: field 'vehicles': expected a non-empty list");
  EXPECT_EQ(error_of("name: t\nnetwork:\n  range_m: 50\n  range_m: 80\nvehicles: [{id: 1}]\n"),
            "s.yaml:4: field 'network.range_m': given twice in the same mapping");
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    params: {a: 1, a: 2}\n"),
            "s.yaml:4: field 'vehicles.0.params.a': given twice in the same mapping");
}

TEST(ScenarioLoader, CompanionFailsafeDefaultsTopLevelAndPerVehicle) {
  using Action = autopilot::CompanionFailsafe::Action;
  const ScenarioConfig d = parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml");
  EXPECT_EQ(d.vehicles[0].companion_failsafe.action, Action::Land);
  EXPECT_EQ(d.vehicles[0].companion_failsafe.timeout, Duration::s(5));
  const ScenarioConfig sc = parse_scenario(
      "name: t\ncompanion_failsafe: {action: rtl, timeout_s: 8}\nvehicles:\n  - id: 1\n"
      "  - id: 2\n    companion_failsafe: {action: off}\n  - id: 3\n    companion_failsafe: {timeout_s: 2.5}\n",
      "s.yaml");
  EXPECT_EQ(sc.vehicles[0].companion_failsafe.action, Action::Rtl);
  EXPECT_EQ(sc.vehicles[0].companion_failsafe.timeout, Duration::s(8));
  EXPECT_EQ(sc.vehicles[1].companion_failsafe.action, Action::Off);
  EXPECT_EQ(sc.vehicles[1].companion_failsafe.timeout, Duration::s(8)) << "keys left out keep the top level's";
  EXPECT_EQ(sc.vehicles[2].companion_failsafe.action, Action::Rtl);
  EXPECT_EQ(sc.vehicles[2].companion_failsafe.timeout, Duration::ms(2500));
  const ScenarioConfig set = parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml", {{"companion_failsafe.action", "off"}});
  EXPECT_EQ(set.vehicles[0].companion_failsafe.action, Action::Off);
}

TEST(ScenarioLoader, CompanionFailsafeErrorsNameTheField) {
  EXPECT_EQ(error_of("name: t\ncompanion_failsafe: {action: hover}\nvehicles: [{id: 1}]\n"),
            "s.yaml:2: field 'companion_failsafe.action': expected land, rtl or off, got 'hover'");
  EXPECT_EQ(error_of("name: t\ncompanion_failsafe: {timeout_s: 1}\nvehicles: [{id: 1}]\n"),
            "s.yaml:2: field 'companion_failsafe.timeout_s': value 1 is outside [2, 120]");
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    companion_failsafe: {actoin: land}\n"),
            "s.yaml:4: field 'vehicles.0.companion_failsafe.actoin': unknown field (did you mean action?); expected one "
            "of: action, timeout_s");
  EXPECT_EQ(error_of("name: t\ncompanion_failsafe: land\nvehicles: [{id: 1}]\n"),
            "s.yaml:2: field 'companion_failsafe': expected a mapping (key: value lines)");
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    fc: {connect: 'tcp:127.0.0.1:5760'}\n"
                     "    companion_failsafe: {action: rtl}\n"),
            "s.yaml:5: field 'vehicles.0.companion_failsafe': the built-in flight controller's; an external one applies "
            "its own failsafes");
}

TEST(ScenarioLoader, EkfWarmupIsOffByDefaultTopLevelAndPerVehicle) {
  EXPECT_EQ(parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml").vehicles[0].ekf_warmup_s, 0.0);
  const ScenarioConfig sc =
      parse_scenario("name: t\nekf_warmup_s: 42\nvehicles:\n  - id: 1\n  - id: 2\n    ekf_warmup_s: 0\n", "s.yaml");
  EXPECT_EQ(sc.vehicles[0].ekf_warmup_s, 42.0);
  EXPECT_EQ(sc.vehicles[1].ekf_warmup_s, 0.0);
  EXPECT_EQ(parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml", {{"ekf_warmup_s", "30"}}).vehicles[0].ekf_warmup_s, 30.0);
  EXPECT_EQ(error_of("name: t\nekf_warmup_s: -1\nvehicles: [{id: 1}]\n"),
            "s.yaml:2: field 'ekf_warmup_s': value -1 is outside [0, 3600]");
  EXPECT_EQ(error_of("name: t\nvehicles:\n  - id: 1\n    fc: {connect: 'tcp:127.0.0.1:5760'}\n    ekf_warmup_s: 42\n"),
            "s.yaml:5: field 'vehicles.0.ekf_warmup_s': the built-in flight controller's; an external one has its own "
            "start-up");
}

TEST(ScenarioLoader, OverridesAndSeed) {
  const ScenarioConfig sc = parse_scenario(kGood, "s.yaml", {{"network.range_m", "80"}, {"vehicles.0.params.altitude_m", "7"},
                                                            {"network.latency_ms", "3"}},
                                           99);
  EXPECT_DOUBLE_EQ(sc.network.get_double("range_m", 0), 80.0);
  EXPECT_DOUBLE_EQ(sc.network.get_double("latency_ms", 0), 3.0);
  EXPECT_DOUBLE_EQ(sc.vehicles[0].mission_params.get_double("altitude_m", 0), 7.0);
  EXPECT_EQ(sc.seed, 99u);
  EXPECT_NE(error_of(kGood, {{"vehicles.9.id", "3"}}), "");
  EXPECT_NE(error_of(kGood, {{"seed.x", "3"}}), "");
}

TEST(ScenarioLoader, ParmFiles) {
  const std::string path = ::testing::TempDir() + "/t.parm";
  {
    std::ofstream f(path);
    f << "# comment\nWPNAV_SPEED 500\nRTL_ALT,2000  # trailing\n\n";
  }
  const auto p = load_parm_file(path);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].first, "WPNAV_SPEED");
  EXPECT_DOUBLE_EQ(p[1].second, 2000);
  {
    std::ofstream f(path);
    f << "WPNAV_SPEED fast\n";
  }
  try {
    (void)load_parm_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.parm:1"), std::string::npos);
  }
}

TEST(ScenarioLoader, ShippedScenariosLoad) {
  const char* src = std::getenv("SKYWEAVE_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const ScenarioConfig sc = load_scenario(std::string(src) + "/scenarios/three-mav.yaml");
  EXPECT_EQ(sc.vehicles.size(), 3u);
  EXPECT_DOUBLE_EQ(sc.vehicles[2].north_m, 18.0);
}

TEST(ScenarioLoader, SigningKey) {
  const std::string hex = "00112233445566778899aabbccddeeffFFEEDDCCBBAA99887766554433221100";
  const ScenarioConfig sc = parse_scenario("name: t\nsigning_key: " + hex + "\nvehicles: [{id: 1}]\n", "s.yaml");
  ASSERT_TRUE(sc.signing_key);
  EXPECT_EQ((*sc.signing_key)[0], 0x00);
  EXPECT_EQ((*sc.signing_key)[1], 0x11);
  EXPECT_EQ((*sc.signing_key)[15], 0xFF);
  EXPECT_EQ((*sc.signing_key)[16], 0xFF);
  EXPECT_EQ((*sc.signing_key)[31], 0x00);
  EXPECT_FALSE(parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml").signing_key);
  // all digits stays text (not a YAML number), and --set can supply the key
  const std::string digits(64, '7');
  const auto over = parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml", {{"signing_key", digits}});
  ASSERT_TRUE(over.signing_key);
  EXPECT_EQ((*over.signing_key)[5], 0x77);

  const std::string expected = "s.yaml:2: field 'signing_key': expected 64 hex digits (a 32-byte MAVLink signing key)";
  EXPECT_EQ(error_of("name: t\nsigning_key: " + hex.substr(1) + "\nvehicles: [{id: 1}]\n"), expected);  // 63 digits
  EXPECT_EQ(error_of("name: t\nsigning_key: " + hex + "0\nvehicles: [{id: 1}]\n"), expected);          // 65 digits
  EXPECT_EQ(error_of("name: t\nsigning_key: " + hex.substr(0, 63) + "g\nvehicles: [{id: 1}]\n"), expected);
  EXPECT_EQ(error_of("name: t\nsigning_key: [1, 2]\nvehicles: [{id: 1}]\n"),
            "s.yaml:2: field 'signing_key': expected a single value");
  EXPECT_FALSE(parse_signing_key_hex("0x" + hex.substr(2)));
}

// The scenario's folder is a typed field (handed to missions as MissionSetup::scenario_dir), never a key
// mixed into the user's mission parameters; a text scenario has none.
TEST(ScenarioLoader, ScenarioFolderIsAFieldNotAMissionParameter) {
  const char* src = std::getenv("SKYWEAVE_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const ScenarioConfig sc = load_scenario(std::string(src) + "/scenarios/fly-mission.yaml");
  EXPECT_EQ(sc.base_dir, std::string(src) + "/scenarios/");
  for (const VehicleConfig& v : sc.vehicles) {
    EXPECT_FALSE(v.mission_params.has("scenario_dir")) << "vehicle " << v.id;
    EXPECT_TRUE(v.mission_params.has("file")) << "vehicle " << v.id;
  }
  EXPECT_EQ(parse_scenario(kGood, "s.yaml").base_dir, "");
  EXPECT_EQ(parse_scenario(kGood, "s.yaml").vehicles[1].mission_params.values().size(), 1u);  // wait_for_message
}

TEST(ScenarioLoader, MissionLibrariesResolveAgainstTheScenarioFolderAndKeepTheirLine) {
  const std::string path = ::testing::TempDir() + "/m.yaml";
  {
    std::ofstream f(path);
    f << "name: m\nmissions:\n  - build/libmine.so\n  - /opt/x/libtheirs.so\nvehicles:\n  - mission: square\n";
  }
  const ScenarioConfig sc = load_scenario(path);
  ASSERT_EQ(sc.mission_libraries.size(), 2u);
  EXPECT_EQ(sc.mission_libraries[0].path, ::testing::TempDir() + "/build/libmine.so");
  EXPECT_EQ(sc.mission_libraries[0].where, path + ":3: field 'missions.0'");
  EXPECT_EQ(sc.mission_libraries[1].path, "/opt/x/libtheirs.so");
  EXPECT_EQ(sc.mission_libraries[1].where, path + ":4: field 'missions.1'");
  EXPECT_TRUE(parse_scenario(kGood, "s.yaml").mission_libraries.empty());
}

TEST(ScenarioLoader, MissionLibrariesMustBeAListOfFileNames) {
  const std::string vehicles = "vehicles:\n  - mission: square\n";
  EXPECT_NE(error_of("name: m\nmissions: libmine.so\n" + vehicles).find("s.yaml:2: field 'missions': expected a list"),
            std::string::npos);
  EXPECT_NE(error_of("name: m\nmissions: ['']\n" + vehicles).find("s.yaml:2: field 'missions.0': expected a file name"),
            std::string::npos);
  EXPECT_NE(error_of("name: m\nmissions: [{a: b}]\n" + vehicles).find("field 'missions.0': expected a single value"),
            std::string::npos);
}

}  // namespace
}  // namespace skyweave::engine

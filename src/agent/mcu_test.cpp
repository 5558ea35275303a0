// The MCU against a scripted flight controller: only MAVLink frames cross the transport. What it sends is decoded with
// the real codec and checked against the meaning the MAVLink spec gives each field (common.xml: COMMAND_LONG,
// COMMAND_ACK, HEARTBEAT, SET_POSITION_TARGET_GLOBAL_INT; the command protocol's retry rules), and what it reports is
// checked against the frames the test played as the autopilot.
#include "skyweave/agent/mcu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "protocol_test_support.hpp"
#include "skyweave/agent/mission_client.hpp"
#include "skyweave/agent/param_client.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavCmd;
using mavlink::MavResult;
using mavlink::to_wire;
using test::of_type;

/// The MCU on a capturing transport, with a clock the test moves.
struct Rig {
  explicit Rig(Mcu::Options o = {}) : mcu(wire, o, [this] { return now; }) {}
  test::WireCapture wire;
  Mcu mcu;
  SimTime now;

  /// A frame from the flight controller this MCU talks to.
  template <class M>
  void from_autopilot(const M& m) {
    from_other(m, mcu.options().target_sysid, mcu.options().target_compid);
  }
  /// A frame from any system and component on the link.
  template <class M>
  void from_other(const M& m, uint8_t sysid, uint8_t compid) {
    mcu.on_bytes(test::from_autopilot(m, sysid, compid).bytes());
  }
  void ack(MavCmd command, MavResult result) {
    mavlink::CommandAck a{};
    a.command = to_wire(command);
    a.result = to_wire(result);
    a.target_system = mcu.options().own_sysid;
    a.target_component = mcu.options().own_compid;
    from_autopilot(a);
  }
  std::vector<mavlink::CommandLong> commands_sent() { return of_type<mavlink::CommandLong>(wire.drain()); }
  /// Moves the clock in 100 ms steps, polling the MCU as the runtime does every tick.
  void advance(Duration d) {
    const SimTime end = now + d;
    while (now < end) {
      now += Duration::ms(100);
      mcu.poll();
    }
  }
};

mavlink::Heartbeat autopilot_heartbeat(bool armed, CopterMode mode) {
  mavlink::Heartbeat hb{};
  hb.type = to_wire(mavlink::MavType::Quadrotor);
  hb.autopilot = to_wire(mavlink::MavAutopilot::Ardupilotmega);
  auto flags = mavlink::MavModeFlag::CustomModeEnabled | mavlink::MavModeFlag::Stabilize;
  if (armed) flags = flags | mavlink::MavModeFlag::SafetyArmed;
  hb.base_mode = to_wire(flags);
  hb.custom_mode = static_cast<uint32_t>(mode);
  hb.system_status = to_wire(armed ? mavlink::MavState::Active : mavlink::MavState::Standby);
  return hb;
}

TEST(Mcu, HeartbeatGivesArmingModeAndStatus) {
  Rig rig;
  std::vector<std::pair<VehicleState, VehicleState>> changes;
  rig.mcu.on_state_change([&](const VehicleState& a, const VehicleState& b) { changes.emplace_back(a, b); });
  EXPECT_FALSE(rig.mcu.state().connected);

  rig.from_autopilot(autopilot_heartbeat(true, CopterMode::Guided));
  EXPECT_TRUE(rig.mcu.state().connected);
  EXPECT_TRUE(rig.mcu.state().armed);
  EXPECT_EQ(rig.mcu.state().custom_mode, static_cast<uint32_t>(CopterMode::Guided));
  EXPECT_STREQ(copter_mode_name(rig.mcu.state().custom_mode), "GUIDED");
  EXPECT_EQ(rig.mcu.state().system_status, to_wire(mavlink::MavState::Active));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].first.connected);
  EXPECT_TRUE(changes[0].second.connected);

  rig.from_autopilot(autopilot_heartbeat(true, CopterMode::Guided));  // nothing changed: no callback
  EXPECT_EQ(changes.size(), 1u);

  rig.from_autopilot(autopilot_heartbeat(false, CopterMode::Land));  // MAV_MODE_FLAG_SAFETY_ARMED cleared
  EXPECT_FALSE(rig.mcu.state().armed);
  EXPECT_STREQ(copter_mode_name(rig.mcu.state().custom_mode), "LAND");
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_TRUE(changes[1].first.armed);
  EXPECT_FALSE(changes[1].second.armed);

  mavlink::ExtendedSysState ess{};
  ess.landed_state = to_wire(mavlink::MavLandedState::OnGround);
  rig.from_autopilot(ess);
  EXPECT_EQ(rig.mcu.state().landed_state, to_wire(mavlink::MavLandedState::OnGround));
}

TEST(Mcu, FramesFromOtherSystemsOrComponentsAreIgnored) {
  Rig rig;
  rig.from_autopilot(autopilot_heartbeat(false, CopterMode::Stabilize));
  rig.from_other(autopilot_heartbeat(true, CopterMode::Auto), 7, 1);    // another vehicle
  rig.from_other(autopilot_heartbeat(true, CopterMode::Auto), 1, 190);  // a ground station on our vehicle
  EXPECT_FALSE(rig.mcu.state().armed);
  EXPECT_EQ(rig.mcu.state().custom_mode, static_cast<uint32_t>(CopterMode::Stabilize));
  // a COMMAND_ACK from the wrong system does not complete our command
  std::vector<CommandResult> got;
  rig.mcu.arm([&](CommandResult r) { got.push_back(r); });
  mavlink::CommandAck a{};
  a.command = to_wire(MavCmd::ComponentArmDisarm);
  a.result = to_wire(MavResult::Accepted);
  rig.from_other(a, 7, 1);
  EXPECT_TRUE(got.empty());
}

TEST(Mcu, LinkIsLostWithoutHeartbeatsAndRegained) {
  Rig rig;
  std::vector<std::pair<VehicleState, VehicleState>> changes;
  rig.mcu.on_state_change([&](const VehicleState& a, const VehicleState& b) { changes.emplace_back(a, b); });
  rig.from_autopilot(autopilot_heartbeat(false, CopterMode::Stabilize));
  rig.advance(Duration::s(3));  // three missed 1 Hz heartbeats are tolerated (the header's "within the last 3 s")
  EXPECT_TRUE(rig.mcu.state().connected);
  rig.advance(Duration::s(2));  // five missed: lost
  EXPECT_FALSE(rig.mcu.state().connected);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_TRUE(changes[1].first.connected);
  EXPECT_FALSE(changes[1].second.connected);
  rig.advance(Duration::s(5));
  EXPECT_EQ(changes.size(), 2u);  // reported once
  rig.from_autopilot(autopilot_heartbeat(false, CopterMode::Stabilize));
  EXPECT_TRUE(rig.mcu.state().connected);
  EXPECT_EQ(changes.size(), 3u);
}

TEST(Mcu, PositionIsConvertedFromMavlinkUnits) {
  Rig rig;
  EXPECT_FALSE(rig.mcu.telemetry().has_position);
  rig.now = SimTime::from_seconds(2.5);
  mavlink::GlobalPositionInt g{};
  g.lat = 430007550;     // degE7
  g.lon = -787760230;
  g.alt = 185250;        // mm AMSL
  g.relative_alt = 5250;  // mm above home
  g.vx = 120;            // cm/s
  g.vy = -45;
  g.vz = -30;
  g.hdg = 27050;         // cdeg
  rig.from_autopilot(g);
  const Telemetry& t = rig.mcu.telemetry();
  EXPECT_TRUE(t.has_position);
  EXPECT_EQ(t.position_time, rig.now);
  EXPECT_NEAR(t.position.lat_deg, 43.000755, 1e-9);
  EXPECT_NEAR(t.position.lon_deg, -78.776023, 1e-9);
  EXPECT_NEAR(t.position.alt_m, 185.25, 1e-9);
  EXPECT_NEAR(t.relative_alt_m, 5.25, 1e-9);
  EXPECT_NEAR(t.velocity_ned_m_s.x(), 1.2, 1e-9);
  EXPECT_NEAR(t.velocity_ned_m_s.y(), -0.45, 1e-9);
  EXPECT_NEAR(t.velocity_ned_m_s.z(), -0.30, 1e-9);
  EXPECT_NEAR(t.heading_deg, 270.5, 1e-9);
  g.hdg = UINT16_MAX;  // "unknown" per the spec: the last heading stays
  rig.from_autopilot(g);
  EXPECT_NEAR(rig.mcu.telemetry().heading_deg, 270.5, 1e-9);
}

TEST(Mcu, AttitudeAndHudAreReported) {
  Rig rig;
  const Telemetry& t = rig.mcu.telemetry();
  mavlink::Attitude att{};
  att.roll = 0.1f;
  att.pitch = -0.2f;
  att.yaw = 3.0f;
  rig.from_autopilot(att);
  EXPECT_NEAR(t.roll_rad, 0.1, 1e-6);
  EXPECT_NEAR(t.pitch_rad, -0.2, 1e-6);
  EXPECT_NEAR(t.yaw_rad, 3.0, 1e-6);

  mavlink::VfrHud hud{};
  hud.groundspeed = 4.5f;
  hud.climb = -1.25f;
  rig.from_autopilot(hud);
  EXPECT_NEAR(t.groundspeed_m_s, 4.5, 1e-6);
  EXPECT_NEAR(t.climb_m_s, -1.25, 1e-6);
}

TEST(Mcu, BatteryIsConvertedFromSysStatusUnits) {
  Rig rig;
  const Telemetry& t = rig.mcu.telemetry();
  EXPECT_EQ(t.battery_remaining_pct, -1);  // unknown until reported
  mavlink::SysStatus s{};
  s.voltage_battery = 12600;  // mV
  s.current_battery = 1530;   // cA
  s.battery_remaining = 87;
  rig.from_autopilot(s);
  EXPECT_NEAR(t.battery_voltage_v, 12.6, 1e-9);
  EXPECT_NEAR(t.battery_current_a, 15.3, 1e-9);
  EXPECT_EQ(t.battery_remaining_pct, 87);
  s.current_battery = -1;  // "not measured" per the spec
  rig.from_autopilot(s);
  EXPECT_EQ(t.battery_current_a, 0.0);
}

TEST(Mcu, ScuReadingsComeFromBatteryStatusSysStatusPressureAndHud) {
  Rig rig;
  mavlink::BatteryStatus b{};
  b.id = 0;
  b.current_consumed = 1234;   // mAh
  b.energy_consumed = 5678;    // hJ
  rig.from_autopilot(b);
  mavlink::BatteryStatus other = b;  // a second battery is not the one SYS_STATUS reports
  other.id = 1;
  other.energy_consumed = 1;
  rig.from_autopilot(other);
  mavlink::SysStatus s{};
  s.voltage_battery = 15210;
  s.current_battery = 1825;
  s.battery_remaining = 64;
  rig.from_autopilot(s);
  mavlink::ScaledPressure p{};
  p.press_abs = 991.25f;
  rig.from_autopilot(p);
  mavlink::VfrHud hud{};
  hud.groundspeed = 5.0f;
  rig.from_autopilot(hud);
  const SensorReadings r = sensor_readings(rig.mcu.telemetry());
  EXPECT_NEAR(r.battery_current_a, 18.25, 1e-9);
  EXPECT_NEAR(r.battery_voltage_v, 15.21, 1e-9);
  EXPECT_EQ(r.battery_remaining_pct, 64);
  EXPECT_EQ(r.consumed_mah, 1234.0);
  EXPECT_EQ(r.energy_j, 567800.0);
  EXPECT_NEAR(r.pressure_pa, 99125.0, 0.01);
  EXPECT_NEAR(r.groundspeed_m_s, 5.0, 1e-9);
  b.energy_consumed = -1;  // "not measured": keeps the last value
  rig.from_autopilot(b);
  EXPECT_EQ(sensor_readings(rig.mcu.telemetry()).energy_j, 567800.0);
}

TEST(Mcu, PressureGpsAndHomeAreReported) {
  Rig rig;
  const Telemetry& t = rig.mcu.telemetry();
  mavlink::ScaledPressure p{};
  p.press_abs = 1001.5f;  // hPa
  p.temperature = 2150;   // cdegC
  rig.from_autopilot(p);
  EXPECT_NEAR(t.pressure_hpa, 1001.5, 1e-4);
  EXPECT_NEAR(t.temperature_c, 21.5, 1e-9);

  mavlink::GpsRawInt gps{};
  gps.fix_type = to_wire(mavlink::GpsFixType::Fix3d);
  rig.from_autopilot(gps);
  EXPECT_EQ(t.gps_fix_type, to_wire(mavlink::GpsFixType::Fix3d));

  EXPECT_FALSE(t.home.has_value());
  mavlink::HomePosition h{};
  h.latitude = 430001000;
  h.longitude = -787002000;
  h.altitude = 180000;  // mm
  rig.from_autopilot(h);
  ASSERT_TRUE(t.home.has_value());
  EXPECT_NEAR(t.home->lat_deg, 43.0001, 1e-9);
  EXPECT_NEAR(t.home->lon_deg, -78.7002, 1e-9);
  EXPECT_NEAR(t.home->alt_m, 180.0, 1e-9);
}

TEST(Mcu, SendsItsOwnHeartbeatOncePerSecond) {
  Rig rig;
  rig.mcu.poll();
  rig.advance(Duration::s(10));
  const auto frames = rig.wire.all();
  const auto hbs = of_type<mavlink::Heartbeat>(frames);
  ASSERT_GE(hbs.size(), 10u);  // 1 Hz, the MAVLink heartbeat microservice's default rate
  ASSERT_LE(hbs.size(), 11u);
  for (const auto& f : frames) {
    EXPECT_EQ(f.sysid, rig.mcu.options().own_sysid);
    EXPECT_EQ(f.compid, rig.mcu.options().own_compid);
  }
  // a companion computer, not a second autopilot: ground stations must not take it for the vehicle
  EXPECT_EQ(hbs[0].autopilot, to_wire(mavlink::MavAutopilot::Invalid));
  EXPECT_NE(hbs[0].type, to_wire(mavlink::MavType::Quadrotor));
  EXPECT_NE(hbs[0].type, to_wire(mavlink::MavType::Gcs));
  EXPECT_EQ(hbs[0].mavlink_version, 3);
}

/// Sends one command through `issue`, returns the COMMAND_LONG that went out, and acks it.
mavlink::CommandLong sent_by(Rig& rig, const std::function<void(Mcu&)>& issue) {
  issue(rig.mcu);
  const auto cmds = rig.commands_sent();
  if (cmds.size() != 1) {
    ADD_FAILURE() << "expected one COMMAND_LONG, got " << cmds.size();
    return {};
  }
  rig.ack(static_cast<MavCmd>(cmds[0].command), MavResult::Accepted);
  return cmds[0];
}

TEST(Mcu, ArmAndDisarmSendWhatTheSpecDefines) {
  Mcu::Options o;
  o.target_sysid = 3;
  o.own_sysid = 3;
  Rig rig(o);
  const auto addressed = [&](const mavlink::CommandLong& c) {
    EXPECT_EQ(c.target_system, 3);
    EXPECT_EQ(c.target_component, to_wire(mavlink::MavComponent::Autopilot1));
    EXPECT_EQ(c.confirmation, 0);  // first transmission
  };

  auto c = sent_by(rig, [](Mcu& m) { m.arm(); });
  addressed(c);
  EXPECT_EQ(c.command, to_wire(MavCmd::ComponentArmDisarm));
  EXPECT_EQ(c.param1, 1.0f);  // 1 = arm
  EXPECT_EQ(c.param2, 0.0f);  // not forced

  c = sent_by(rig, [](Mcu& m) { m.disarm(); });
  EXPECT_EQ(c.command, to_wire(MavCmd::ComponentArmDisarm));
  EXPECT_EQ(c.param1, 0.0f);
  EXPECT_EQ(c.param2, 0.0f);
  c = sent_by(rig, [](Mcu& m) { m.disarm({}, true); });
  EXPECT_EQ(c.param2, 21196.0f);  // the spec's "force" magic number (also ArduPilot's)
}

TEST(Mcu, FlightCommandsSendWhatTheSpecDefines) {
  Rig rig;
  mavlink::CommandLong c;

  c = sent_by(rig, [](Mcu& m) { m.set_mode(CopterMode::Loiter); });
  EXPECT_EQ(c.command, to_wire(MavCmd::DoSetMode));
  EXPECT_TRUE(mavlink::has_flag(static_cast<uint8_t>(c.param1), mavlink::MavModeFlag::CustomModeEnabled));
  EXPECT_EQ(c.param2, static_cast<float>(CopterMode::Loiter));

  c = sent_by(rig, [](Mcu& m) { m.takeoff(7.5); });
  EXPECT_EQ(c.command, to_wire(MavCmd::NavTakeoff));
  EXPECT_EQ(c.param7, 7.5f);  // altitude
  EXPECT_TRUE(std::isnan(c.param4));  // yaw: NaN = keep the current one

  c = sent_by(rig, [](Mcu& m) { m.land(); });
  EXPECT_EQ(c.command, to_wire(MavCmd::NavLand));
  EXPECT_TRUE(std::isnan(c.param5) && std::isnan(c.param6));  // lat/lon NaN = land where it is

  c = sent_by(rig, [](Mcu& m) { m.return_to_launch(); });
  EXPECT_EQ(c.command, to_wire(MavCmd::NavReturnToLaunch));
}

TEST(Mcu, MessageIntervalAndRawCommandsSendWhatTheSpecDefines) {
  Mcu::Options o;
  o.target_sysid = 4;
  Rig rig(o);
  mavlink::CommandLong c;

  c = sent_by(rig, [](Mcu& m) { m.set_message_interval(mavlink::GlobalPositionInt::kId, Duration::ms(250)); });
  EXPECT_EQ(c.command, to_wire(MavCmd::SetMessageInterval));
  EXPECT_EQ(c.param1, static_cast<float>(mavlink::GlobalPositionInt::kId));
  EXPECT_EQ(c.param2, 250000.0f);  // microseconds
  c = sent_by(rig, [](Mcu& m) { m.set_message_interval(mavlink::Attitude::kId, Duration()); });
  EXPECT_EQ(c.param2, -1.0f);  // -1 disables the message

  c = sent_by(rig, [](Mcu& m) { m.command_long(to_wire(MavCmd::ConditionYaw), {90, 20, 1, 0, 0, 0, 0}); });
  EXPECT_EQ(c.target_system, 4);
  EXPECT_EQ(c.confirmation, 0);
  EXPECT_EQ(c.command, to_wire(MavCmd::ConditionYaw));
  EXPECT_EQ(c.param1, 90.0f);
  EXPECT_EQ(c.param2, 20.0f);
  EXPECT_EQ(c.param3, 1.0f);
}

TEST(Mcu, EveryAckResultIsReportedAsWhatItIs) {
  const std::vector<std::pair<MavResult, CommandResult>> cases = {
      {MavResult::Accepted, CommandResult::Accepted},   {MavResult::TemporarilyRejected, CommandResult::TemporarilyRejected},
      {MavResult::Denied, CommandResult::Denied},       {MavResult::Unsupported, CommandResult::Unsupported},
      {MavResult::Failed, CommandResult::Failed},       {MavResult::Cancelled, CommandResult::Cancelled},
  };
  for (const auto& [wire_result, expected] : cases) {
    Rig rig;
    std::vector<CommandResult> got;
    rig.mcu.takeoff(5.0, [&](CommandResult r) { got.push_back(r); });
    rig.ack(MavCmd::NavTakeoff, wire_result);
    ASSERT_EQ(got.size(), 1u) << to_string(wire_result);
    EXPECT_EQ(got[0], expected) << to_string(wire_result) << " reported as " << to_string(got[0]);
    rig.advance(Duration::s(10));  // completed: never retried, never reported again
    EXPECT_EQ(got.size(), 1u);
    EXPECT_EQ(of_type<mavlink::CommandLong>(rig.wire.all()).size(), 1u);
  }
}

TEST(Mcu, DeniedResultIsReported) {
  Rig rig;
  std::vector<CommandResult> got;
  rig.mcu.takeoff(5.0, [&](CommandResult r) { got.push_back(r); });
  rig.ack(MavCmd::NavTakeoff, MavResult::Denied);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], CommandResult::Denied);
  EXPECT_STREQ(to_string(got[0]), "DENIED");
}

TEST(Mcu, UnknownResultIsAFailureNotASuccess) {
  Rig rig;
  std::vector<CommandResult> got;
  rig.mcu.arm([&](CommandResult r) { got.push_back(r); });
  mavlink::CommandAck a{};
  a.command = to_wire(MavCmd::ComponentArmDisarm);
  a.result = 200;  // not a MAV_RESULT
  rig.from_autopilot(a);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NE(got[0], CommandResult::Accepted);
  EXPECT_NE(got[0], CommandResult::InProgress);
}

TEST(Mcu, InProgressWaitsForTheFinalAck) {
  Rig rig;
  std::vector<CommandResult> got;
  rig.mcu.takeoff(5.0, [&](CommandResult r) { got.push_back(r); });
  rig.ack(MavCmd::NavTakeoff, MavResult::InProgress);
  EXPECT_TRUE(got.empty());
  rig.advance(Duration::ms(500));
  rig.ack(MavCmd::NavTakeoff, MavResult::InProgress);
  EXPECT_TRUE(got.empty());
  rig.ack(MavCmd::NavTakeoff, MavResult::Accepted);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], CommandResult::Accepted);
}

TEST(Mcu, CommandsGoOutOneAtATimeInOrder) {
  Rig rig;
  std::vector<std::string> done;
  rig.mcu.set_mode(CopterMode::Guided, [&](CommandResult r) { done.push_back(std::string("mode ") + to_string(r)); });
  rig.mcu.arm([&](CommandResult r) { done.push_back(std::string("arm ") + to_string(r)); });
  rig.mcu.takeoff(5.0, [&](CommandResult r) { done.push_back(std::string("takeoff ") + to_string(r)); });
  auto cmds = rig.commands_sent();
  ASSERT_EQ(cmds.size(), 1u);  // the rest wait for its ACK
  EXPECT_EQ(cmds[0].command, to_wire(MavCmd::DoSetMode));

  rig.ack(MavCmd::ComponentArmDisarm, MavResult::Accepted);  // an ACK for a command not in flight changes nothing
  EXPECT_TRUE(done.empty());
  EXPECT_TRUE(rig.commands_sent().empty());

  rig.ack(MavCmd::DoSetMode, MavResult::Accepted);
  cmds = rig.commands_sent();
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].command, to_wire(MavCmd::ComponentArmDisarm));
  rig.ack(MavCmd::ComponentArmDisarm, MavResult::Failed);  // a failure does not stop the queue
  cmds = rig.commands_sent();
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].command, to_wire(MavCmd::NavTakeoff));
  rig.ack(MavCmd::NavTakeoff, MavResult::Denied);
  EXPECT_EQ(done, (std::vector<std::string>{"mode ACCEPTED", "arm FAILED", "takeoff DENIED"}));
}

TEST(Mcu, UnansweredCommandIsRetriedWithRisingConfirmationThenTimesOut) {
  Mcu::Options o;
  o.ack_timeout = Duration::ms(1000);
  o.max_retries = 2;
  Rig rig(o);
  std::vector<CommandResult> got;
  rig.mcu.poll();
  rig.mcu.takeoff(6.0, [&](CommandResult r) { got.push_back(r); });
  rig.mcu.land([&](CommandResult r) { got.push_back(r); });
  std::vector<std::pair<SimTime, mavlink::CommandLong>> sent;
  const auto collect = [&] {
    for (const auto& c : rig.commands_sent()) sent.emplace_back(rig.now, c);
  };
  collect();
  for (int i = 0; i < 40 && got.empty(); ++i) {
    rig.advance(Duration::ms(100));
    collect();
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], CommandResult::Timeout);
  // 1 + max_retries transmissions of the same command, ack_timeout apart, confirmation 0, 1, 2 (command protocol)
  ASSERT_GE(sent.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(sent[i].second.command, to_wire(MavCmd::NavTakeoff));
    EXPECT_EQ(sent[i].second.param7, 6.0f);
    EXPECT_EQ(sent[i].second.confirmation, i);
    if (i > 0) {
      EXPECT_EQ(sent[i].first - sent[i - 1].first, o.ack_timeout);
    }
  }
  // the timeout came one ack_timeout after the last try; the next command starts afresh
  EXPECT_EQ(rig.now - sent[2].first, o.ack_timeout);
  ASSERT_EQ(sent.size(), 4u);
  EXPECT_EQ(sent[3].second.command, to_wire(MavCmd::NavLand));
  EXPECT_EQ(sent[3].second.confirmation, 0);
  // a late ACK for the timed-out takeoff is not taken for the land's
  rig.ack(MavCmd::NavTakeoff, MavResult::Accepted);
  EXPECT_EQ(got.size(), 1u);
  rig.ack(MavCmd::NavLand, MavResult::Accepted);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1], CommandResult::Accepted);
}

// poll() skips its checks until the earliest of its deadlines (heartbeat out, link timeout, ack timeout): polled
// every millisecond, each still fires at its exact instant, including a command sent from a callback poll() ran.
TEST(Mcu, EveryPollDeadlineFiresAtItsInstantWhenPolledEveryMillisecond) {
  Mcu::Options o;
  o.ack_timeout = Duration::ms(200);  // sooner than the next HEARTBEAT out: a deadline of its own
  o.max_retries = 1;
  Rig rig(o);
  std::vector<SimTime> lost_at;
  rig.mcu.on_state_change([&](const VehicleState& before, const VehicleState& now) {
    if (before.connected && !now.connected) {
      lost_at.push_back(rig.now);
      rig.mcu.land();  // sent from inside poll(): its ack timeout must still be watched
    }
  });
  rig.from_autopilot(autopilot_heartbeat(false, CopterMode::Guided));  // the only one, at t = 0
  std::vector<SimTime> heartbeats;
  std::vector<std::pair<SimTime, uint16_t>> commands;
  for (int ms = 0; ms <= 5200; ++ms) {
    rig.now = SimTime() + Duration::ms(ms);
    if (ms == 700) {  // between two polls, as a mission timer would; the land waits behind the arm
      rig.mcu.arm();
      rig.mcu.land();
    }
    rig.mcu.poll();
    for (const auto& f : rig.wire.drain()) {
      if (f.msgid == mavlink::Heartbeat::kId) heartbeats.push_back(rig.now);
      if (f.msgid == mavlink::CommandLong::kId)
        commands.emplace_back(rig.now, mavlink::decode<mavlink::CommandLong>(f)->command);
    }
  }
  const auto at = [](int ms) { return SimTime() + Duration::ms(ms); };
  EXPECT_EQ(heartbeats, (std::vector<SimTime>{at(0), at(1000), at(2000), at(3000), at(4000), at(5000)}));
  EXPECT_EQ(lost_at, std::vector<SimTime>{at(3501)});  // more than 3.5 s after the last HEARTBEAT
  const uint16_t arm = to_wire(MavCmd::ComponentArmDisarm), land = to_wire(MavCmd::NavLand);
  // the arm at 700 and its one retry 200 ms later; its timeout at 1100 sends the first land (from inside poll),
  // retried at 1300; the link-lost callback's land at 3501 and its retry
  const std::vector<std::pair<SimTime, uint16_t>> expected = {{at(700), arm},   {at(900), arm},   {at(1100), land},
                                                               {at(1300), land}, {at(3501), land}, {at(3701), land}};
  EXPECT_EQ(commands, expected);
}

TEST(Mcu, AckedRetryCompletesTheCommandOnce) {
  Rig rig;
  std::vector<CommandResult> got;
  rig.mcu.poll();
  rig.mcu.arm([&](CommandResult r) { got.push_back(r); });
  rig.advance(rig.mcu.options().ack_timeout + Duration::ms(100));  // the first try went unanswered
  ASSERT_EQ(of_type<mavlink::CommandLong>(rig.wire.all()).size(), 2u);
  rig.ack(MavCmd::ComponentArmDisarm, MavResult::Accepted);
  rig.ack(MavCmd::ComponentArmDisarm, MavResult::Accepted);  // the answer to the first try, late
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], CommandResult::Accepted);
  rig.advance(Duration::s(10));
  EXPECT_EQ(of_type<mavlink::CommandLong>(rig.wire.all()).size(), 2u);
}

// The MCU runs on the agent's clock: a mission may send between two batches of flight-controller frames (a timer,
// a packet), and the command's ack timeout and retries count from that instant, not from the last frame.
TEST(Mcu, AckTimeoutIsMeasuredFromTheSendInstantNotTheLastFrame) {
  Rig rig;  // ack_timeout 1500 ms
  rig.from_autopilot(autopilot_heartbeat(false, CopterMode::Guided));  // the last frame arrives at t = 0
  rig.now = SimTime() + Duration::ms(700);                              // ... the mission arms at t = 700 ms
  rig.mcu.arm();
  ASSERT_EQ(rig.commands_sent().size(), 1u);
  rig.now = SimTime() + Duration::ms(1600);  // 1500 ms after the last frame, 900 ms after the send
  rig.mcu.poll();
  EXPECT_TRUE(rig.commands_sent().empty());
  rig.now = SimTime() + Duration::ms(2199);
  rig.mcu.poll();
  EXPECT_TRUE(rig.commands_sent().empty());
  rig.now = SimTime() + Duration::ms(2200);  // 1500 ms after the send: the first retry
  rig.mcu.poll();
  const auto retry = rig.commands_sent();
  ASSERT_EQ(retry.size(), 1u);
  EXPECT_EQ(retry[0].command, to_wire(MavCmd::ComponentArmDisarm));
  EXPECT_EQ(retry[0].confirmation, 1);
}

TEST(Mcu, PositionTargetIsStampedWhenSent) {
  Rig rig;
  rig.from_autopilot(autopilot_heartbeat(true, CopterMode::Guided));  // last frame at t = 0
  rig.now = SimTime() + Duration::ms(1234);
  rig.mcu.go_to_relative(43.0001, -78.0002, 5.0);
  const auto t = of_type<mavlink::SetPositionTargetGlobalInt>(rig.wire.drain());
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].time_boot_ms, 1234u);
}

// POSITION_TARGET_TYPEMASK bits (common.xml): set = ignore that field
constexpr uint16_t kIgnorePosition = to_wire(mavlink::kIgnorePositionMask);
constexpr uint16_t kIgnoreVelocity = to_wire(mavlink::kIgnoreVelocityMask);
constexpr uint16_t kIgnoreAcceleration = to_wire(mavlink::kIgnoreAccelerationMask);
constexpr uint16_t kIgnoreYaw = to_wire(mavlink::PositionTargetTypemask::YawIgnore);
constexpr uint16_t kIgnoreYawRate = to_wire(mavlink::PositionTargetTypemask::YawRateIgnore);

mavlink::SetPositionTargetGlobalInt only_target(Rig& rig) {
  const auto all = of_type<mavlink::SetPositionTargetGlobalInt>(rig.wire.drain());
  if (all.size() != 1) {
    ADD_FAILURE() << "expected one SET_POSITION_TARGET_GLOBAL_INT, got " << all.size();
    return {};
  }
  return all[0];
}

TEST(Mcu, GoToSendsAPositionTargetWithoutWaitingForAnAck) {
  Rig rig;
  rig.mcu.arm();  // a command in flight does not hold back a position target (SET_POSITION_TARGET has no ACK)
  rig.wire.drain();
  rig.mcu.go_to_relative(43.0001, -78.0002, 5.0);
  auto t = only_target(rig);
  EXPECT_EQ(t.target_system, 1);
  EXPECT_EQ(t.target_component, to_wire(mavlink::MavComponent::Autopilot1));
  EXPECT_EQ(t.lat_int, 430001000);  // degE7
  EXPECT_EQ(t.lon_int, -780002000);
  EXPECT_FLOAT_EQ(t.alt, 5.0f);
  EXPECT_EQ(t.coordinate_frame, to_wire(mavlink::MavFrame::GlobalRelativeAltInt));
  EXPECT_EQ(t.type_mask & kIgnorePosition, 0);
  EXPECT_EQ(t.type_mask & kIgnoreVelocity, kIgnoreVelocity);
  EXPECT_EQ(t.type_mask & kIgnoreAcceleration, kIgnoreAcceleration);
  EXPECT_EQ(t.type_mask & (kIgnoreYaw | kIgnoreYawRate), kIgnoreYaw | kIgnoreYawRate);

  rig.mcu.go_to(GeoPoint{43.0002, -78.0003, 190.0});
  t = only_target(rig);
  EXPECT_EQ(t.coordinate_frame, to_wire(mavlink::MavFrame::GlobalInt));  // altitude AMSL
  EXPECT_EQ(t.lat_int, 430002000);
  EXPECT_FLOAT_EQ(t.alt, 190.0f);

  rig.mcu.go_to_relative_with_velocity(43.0003, -78.0004, 6.0, Vec3(1.5, -0.5, 0.25));
  t = only_target(rig);
  EXPECT_EQ(t.coordinate_frame, to_wire(mavlink::MavFrame::GlobalRelativeAltInt));
  EXPECT_EQ(t.type_mask & (kIgnorePosition | kIgnoreVelocity), 0);  // position and velocity both used
  EXPECT_EQ(t.type_mask & kIgnoreAcceleration, kIgnoreAcceleration);
  EXPECT_FLOAT_EQ(t.vx, 1.5f);
  EXPECT_FLOAT_EQ(t.vy, -0.5f);
  EXPECT_FLOAT_EQ(t.vz, 0.25f);
}

TEST(Mcu, ChunkedAndCorruptBytesAreHandled) {
  Rig rig;
  auto hb = test::from_autopilot(autopilot_heartbeat(true, CopterMode::Auto));
  const auto bytes = hb.bytes();
  for (size_t i = 0; i < bytes.size(); ++i) rig.mcu.on_bytes(bytes.subspan(i, 1));  // one byte at a time
  EXPECT_TRUE(rig.mcu.state().armed);
  EXPECT_EQ(rig.mcu.frames_received(), 1u);
  std::vector<uint8_t> corrupt(bytes.begin(), bytes.end());
  corrupt[12] ^= 0xFF;  // payload byte: the CRC no longer matches
  rig.mcu.on_bytes(corrupt);
  EXPECT_EQ(rig.mcu.frames_received(), 1u);
  EXPECT_EQ(rig.mcu.frames_dropped(), 1u);
  EXPECT_TRUE(rig.mcu.state().armed);
}

TEST(Mcu, ProtocolClientsShareTheLinkAndItsSequence) {
  Rig rig;
  std::vector<uint32_t> heard;
  rig.mcu.add_frame_listener([&](const mavlink::Frame& f, SimTime) { heard.push_back(f.msgid); });
  std::vector<uint16_t> current;
  rig.mcu.missions().on_current([&](uint16_t s) { current.push_back(s); });
  mavlink::MissionCurrent mc{};
  mc.seq = 2;
  rig.from_autopilot(mc);
  rig.from_other(autopilot_heartbeat(false, CopterMode::Auto), 9, 1);  // not ours: not passed on either
  EXPECT_EQ(current, (std::vector<uint16_t>{2}));
  EXPECT_EQ(heard, (std::vector<uint32_t>{mavlink::MissionCurrent::kId}));

  // heartbeat, command, mission and parameter frames leave with consecutive sequence numbers (one MAVLink link)
  rig.mcu.poll();
  rig.mcu.arm();
  rig.mcu.missions().clear([](const MissionResult&) {});
  rig.mcu.params().read("RTL_ALT", [](const ParamResult&, const ParamEntry&) {});
  const auto frames = rig.wire.all();
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0].msgid, mavlink::Heartbeat::kId);
  EXPECT_EQ(frames[1].msgid, mavlink::CommandLong::kId);
  EXPECT_EQ(frames[2].msgid, mavlink::MissionClearAll::kId);
  EXPECT_EQ(frames[3].msgid, mavlink::ParamRequestRead::kId);
  for (size_t i = 1; i < frames.size(); ++i) EXPECT_EQ(frames[i].seq, static_cast<uint8_t>(frames[0].seq + i));
}

}  // namespace
}  // namespace skyweave::agent

// The paper's "takeoff, loiter and land" mission. A MAV waits (unless it is the first), arms, climbs to
// altitude_m, flies east_m/north_m from where it started, loiters loiter_s while telling MAV `notify`
// once a second, then lands. A waiting MAV starts when it first hears from another MAV.
#include "takeoff_loiter_land.hpp"

#include "mission_steps.hpp"

#include <string>

#include "skyweave/agent/coroutine_mission.hpp"

namespace skyweave::agent {
namespace {

struct Params {
  double altitude_m, east_m, north_m, loiter_s;
  bool wait_for_message;
  int notify;  // < 0: the next MAV id
  double reach_tolerance_m;
  std::string message;
};

const ParamSpecs& param_specs() {
  static const ParamSpecs specs{
      ParamSpec::number("altitude_m", 5.0, "height to climb to, above the start", "m").in(1.0, 500.0),
      ParamSpec::number("east_m", 5.0, "loiter point, east of the start", "m"),
      ParamSpec::number("north_m", 0.0, "loiter point, north of the start", "m"),
      ParamSpec::number("loiter_s", 20.0, "time spent at the loiter point", "s").in(0.0, 1e6),
      ParamSpec::flag("wait_for_message", false, "start only when another MAV is first heard"),
      ParamSpec::integer("notify", -1, "MAV messaged each second while loitering; < 0: the next MAV id, 0: none"),
      ParamSpec::number("reach_tolerance_m", 0.5, "distance at which the loiter point counts as reached", "m")
          .in(0.05, 50.0),
      ParamSpec::text("message", "hello", "text sent to MAV `notify`"),
  };
  return specs;
}

Params read_params(const Settings& p) {
  const ParamValues v = param_specs().read(p);
  return {v.number("altitude_m"),        v.number("east_m"),
          v.number("north_m"),           v.number("loiter_s"),
          v.flag("wait_for_message"),    static_cast<int>(v.integer("notify")),
          v.number("reach_tolerance_m"), v.text("message")};
}

Task<void> takeoff_loiter_land(MissionContext& m, Params p) {
  const int notify = p.notify < 0 ? static_cast<int>(m.id()) + 1 : p.notify;
  if (p.wait_for_message) {
    m.log("waiting", "for a message from another MAV");
    const auto first = co_await m.net().receive();
    m.log("mission_start", "message from MAV " + std::to_string(first->src));
  } else {
    m.log("mission_start", "start");
  }
  Vehicle& v = m.vehicle();
  co_await v.arm_and_takeoff(p.altitude_m);
  m.log("reached_altitude", steps::metres(v.telemetry().relative_alt_m));
  const double off_m = co_await v.go_to(m.start().offset(p.north_m, p.east_m), p.altitude_m, p.reach_tolerance_m);
  m.log("loiter_start", steps::metres(off_m));
  const Deadline loiter = m.after(Duration::from_seconds(p.loiter_s));
  while (!loiter.done()) {
    if (notify > 0) m.net().send(static_cast<MavId>(notify), p.message);
    co_await m.sleep(Duration::s(1));
  }
  m.log("loiter_end");
  co_await v.land();
}

}  // namespace

void register_takeoff_loiter_land(MissionRegistry& r) {
  r.add("takeoff-loiter-land",
        "The paper's mission: take off to altitude_m, fly east_m, loiter loiter_s while messaging MAV `notify` "
        "each second, land. wait_for_message: true starts it when another MAV is first heard.",
        param_specs(), [](const MissionSetup& s) {
          return std::make_unique<CoroutineMission>(
              [p = read_params(s.params)](MissionContext& m) { return takeoff_loiter_land(m, p); });
        });
}

}  // namespace skyweave::agent

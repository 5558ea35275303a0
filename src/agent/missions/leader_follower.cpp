// The UB-ANC Emulator paper's leader-follower mission (section "Drone emulation evaluation", "Extensibility"):
// MAV 1 flies a route; MAV i+1 follows gap_m (10 m) behind MAV i, knowing MAV i only from the position beacons
// MAV i broadcasts over the network (never from the emulator's ground truth), so the network decides how well
// the swarm keeps formation. Every MAV broadcasts its own position (follow_geometry.hpp's Beacon) at rate_hz.
//
// A follower steers every tick with a guided position + velocity target (SET_POSITION_TARGET_GLOBAL_INT) to
// the point gap_m behind its leader, extrapolated from the last beacons: along the path the leader flew (default;
// on a straight leg that is along the leader's heading) or, with `follow: heading`, along the leader's current
// velocity, which swings the chain out on every turn (follow_geometry.hpp). The route leader speeds up and slows
// down gently, since a chain that only sees its predecessor amplifies every jolt down the line. It lands
// when its leader's beacons say the leader is landing (so landing runs down the chain), and lands with a
// failed outcome when its leader is not heard for lost_timeout_s.
#include "leader_follower.hpp"

#include <cmath>
#include <string>

#include "follow_geometry.hpp"
#include "mission_steps.hpp"
#include "skyweave/agent/coroutine_mission.hpp"

namespace skyweave::agent {
namespace {

using follow::Beacon;

// the follow point may sweep faster than the leader on a turn, but never faster than this
constexpr double kMaxPointSpeed_m_s = 8.0;
// the route leader's guided target runs this far ahead of its position on the route (as relay-circle does)
constexpr double kRouteLead_s = 0.5;
// the route leader speeds up and slows down this gently (ArduCopter's WPNAV_ACCEL default is 2.5 m/s^2)
constexpr double kRouteAccel_m_s2 = 0.4;
// steering period: guided targets are refreshed this often
constexpr Duration kTick = Duration::ms(50);

struct Params {
  double altitude_m;
  int leader;  // -1: id - 1; 0: this MAV flies the route
  double gap_m;
  std::vector<Vec3> route;
  double speed_m_s, turn_radius_m, hold_s, rate_hz, lost_timeout_s;
  follow::LeaderTrack::Mode mode;
};

const ParamSpecs& param_specs() {
  static const ParamSpecs specs{
      ParamSpec::number("altitude_m", 10.0, "flight height above the start", "m").in(2.0, 200.0),
      ParamSpec::integer("leader", -1, "MAV followed (by its beacons); < 0: this id - 1; 0: fly the route"),
      ParamSpec::number("gap_m", 10.0, "distance kept behind the leader", "m").in(1.0, 200.0),
      ParamSpec::choice("follow", "path", {"path", "heading"},
                        "follower: gap_m behind along the leader's flown path, or along its current velocity"),
      ParamSpec::text("route", "0,0;0,60;-40,60;-40,0;0,0",
                      "route leader: corners NORTH,EAST (m from the start) separated by ';'"),
      ParamSpec::number("speed_m_s", 2.0, "route leader: ground speed along the route", "m/s").in(0.1, 10.0),
      ParamSpec::number("turn_radius_m", 10.0, "route leader: corners rounded with this radius", "m").in(0.0, 500.0),
      ParamSpec::number("hold_s", 10.0, "route leader: hover before the route (the followers climb)", "s")
          .in(0.0, 3600.0),
      ParamSpec::number("rate_hz", 5.0, "position beacons broadcast per second", "Hz").in(0.1, 50.0),
      ParamSpec::number("lost_timeout_s", 10.0, "follower: land (failed) when the leader is silent this long", "s")
          .in(0.5, 3600.0),
  };
  return specs;
}

Params read_params(const Settings& s, MavId id) {
  const ParamValues v = param_specs().read(s);
  Params p{v.number("altitude_m"), static_cast<int>(v.integer("leader")), v.number("gap_m"), {},
           v.number("speed_m_s"),  v.number("turn_radius_m"),             v.number("hold_s"),
           v.number("rate_hz"),    v.number("lost_timeout_s"),
           v.text("follow") == "path" ? follow::LeaderTrack::Mode::Path : follow::LeaderTrack::Mode::Heading};
  if (p.leader < 0) p.leader = static_cast<int>(id) - 1;
  if (p.leader == static_cast<int>(id)) s.fail("leader", "a MAV cannot follow itself");
  if (p.leader > 0xFFFE) s.fail("leader", "not a MAV id (1..65534)");
  std::string why;
  const auto route = follow::parse_route(v.text("route"), why);
  if (!route) s.fail("route", why);
  p.route = *route;
  return p;
}

/// What the mission's branches share.
struct State {
  uint32_t seq = 0;
  bool airborne = false;
  bool landing = false;         // own beacons say so from now on
  bool leader_landing = false;  // the leader's beacons said so
};

double seconds(SimTime t) { return (t - SimTime()).seconds(); }

/// Broadcasts this MAV's own position (its flight controller's GLOBAL_POSITION_INT as the MCU last saw it).
Task<void> beacon(MissionContext& m, const Params& p, State& st) {
  // MAVs that start together would otherwise beacon in the same instant every period and, on a radio with carrier
  // sense, collide every time; a phase per id (golden-ratio spacing keeps any number of ids apart) avoids that
  const Duration period = Duration::from_hz(p.rate_hz);
  const double phase = std::fmod(static_cast<double>(m.id()) * 0.6180339887498949, 1.0);
  co_await m.sleep(Duration::from_seconds(period.seconds() * phase));
  for (;; co_await m.sleep(period)) {
    const Telemetry& t = m.vehicle().telemetry();
    if (!t.has_position) continue;
    Beacon b;
    b.id = m.id();
    b.seq = st.seq++;
    b.flags = static_cast<uint8_t>((st.airborne ? Beacon::kFlagAirborne : 0) | (st.landing ? Beacon::kFlagLanding : 0));
    b.lat_deg = t.position.lat_deg;
    b.lon_deg = t.position.lon_deg;
    b.rel_alt_m = t.relative_alt_m;
    b.velocity_ned_m_s = t.velocity_ned_m_s;
    b.age_ms = static_cast<uint16_t>(std::clamp((m.now() - t.position_time).seconds() * 1e3, 0.0, 65535.0));
    m.net().broadcast(follow::encode(b));
  }
}

Task<void> fly_route(MissionContext& m, const Params& p, State& st) {
  Vehicle& v = m.vehicle();
  const LocalFrame frame(m.start().point);
  const follow::Route route(p.route, p.turn_radius_m);
  auto geo = [&](const Vec3& ned) { return frame.to_geo(ned); };
  co_await v.go_to(geo(route.position(0.0)), p.altitude_m, 1.0);
  co_await m.sleep(Duration::from_seconds(p.hold_s));
  m.log("route_start", steps::metres(route.length_m()));
  const SimTime t0 = m.now();
  for (;;) {
    co_await m.next_tick();
    const follow::Progress at = follow::route_progress((m.now() - t0).seconds(), route.length_m(), p.speed_m_s,
                                                       kRouteAccel_m_s2);
    if (at.done) break;
    const GeoPoint target = geo(route.position(std::min(route.length_m(), at.s_m + at.speed_m_s * kRouteLead_s)));
    v.mcu().go_to_relative_with_velocity(target.lat_deg, target.lon_deg, p.altitude_m,
                                         route.tangent(at.s_m) * at.speed_m_s);
  }
  m.log("route_end");
  co_await v.go_to(geo(route.position(route.length_m())), p.altitude_m, 0.5);
  st.landing = true;
}

/// Reads the leader's beacons into `track` (other packets and other MAVs' beacons are skipped).
Task<void> listen(MissionContext& m, const Params& p, State& st, follow::LeaderTrack& track, const LocalFrame& frame) {
  for (;;) {
    const auto pk = co_await m.net().receive();
    if (!pk || pk->src != static_cast<MavId>(p.leader)) continue;
    const auto b = follow::decode(pk->payload);
    if (!b || b->id != static_cast<MavId>(p.leader)) continue;
    if (b->landing()) st.leader_landing = true;
    const Vec3 leader_ned = frame.to_ned(GeoPoint{b->lat_deg, b->lon_deg, frame.origin().alt_m});
    const Vec3 own_ned = frame.to_ned(m.vehicle().telemetry().position);
    track.add(leader_ned, b->velocity_ned_m_s, b->seq, seconds(pk->rx_time) - b->age_ms * 1e-3, own_ned);
  }
}

/// Steers to the follow point every tick until the leader lands; throws when the leader goes silent.
Task<void> steer(MissionContext& m, const Params& p, State& st, const follow::LeaderTrack& track,
                 const LocalFrame& frame) {
  const double since_s = seconds(m.now());
  for (;;) {
    co_await m.next_tick();
    if (st.leader_landing) co_return;
    const double now_s = seconds(m.now());
    const double heard_s = track.has_fix() ? track.last_fix_s() : since_s;
    if (now_s - heard_s > p.lost_timeout_s) co_return;
    if (!track.has_fix()) continue;
    const GeoPoint target = frame.to_geo(track.target(now_s).position_ned_m);
    m.vehicle().mcu().go_to_relative_with_velocity(target.lat_deg, target.lon_deg, p.altitude_m,
                                                   track.target_velocity_ned_m_s(now_s));
  }
}

Task<void> fly_follow(MissionContext& m, const Params& p, State& st) {
  const LocalFrame frame(m.start().point);
  follow::LeaderTrack track(p.gap_m, kMaxPointSpeed_m_s, p.mode);
  m.log("following", "MAV " + std::to_string(p.leader) + " at " + steps::metres(p.gap_m));
  co_await when_any(listen(m, p, st, track, frame), steer(m, p, st, track, frame));
  st.landing = true;
  if (!st.leader_landing) {
    m.log("leader_lost", "MAV " + std::to_string(p.leader) + " silent for " + std::to_string(p.lost_timeout_s) + " s");
    co_await m.vehicle().land();
    throw MissionError("leader MAV " + std::to_string(p.leader) + " lost");
  }
  m.log("leader_landing", "MAV " + std::to_string(p.leader));
}

Task<void> fly(MissionContext& m, const Params& p, State& st) {
  Vehicle& v = m.vehicle();
  co_await v.arm_and_takeoff(p.altitude_m);
  st.airborne = true;
  m.log("reached_altitude", steps::metres(v.telemetry().relative_alt_m));
  if (p.leader == 0) {
    co_await fly_route(m, p, st);
  } else {
    co_await fly_follow(m, p, st);
  }
  co_await v.land();
}

Task<void> leader_follower(MissionContext& m, Params p) {
  State st;
  // the beacon keeps going while the MAV lands, so the landing flag runs down the chain
  co_await when_any(fly(m, p, st), beacon(m, p, st));
}

}  // namespace

void register_leader_follower(MissionRegistry& r) {
  r.add("leader-follower",
        "The paper's leader-follower mission: leader 0 flies `route` at speed_m_s; the others follow gap_m behind "
        "MAV `leader` using only the position beacons it broadcasts at rate_hz; all land when the route is done",
        param_specs(), [](const MissionSetup& s) {
          return std::make_unique<CoroutineMission>(
              [p = read_params(s.params, s.id)](MissionContext& m) { return leader_follower(m, p); },
              CoroutineMission::Options{.tick_period = kTick});
        });
}

}  // namespace skyweave::agent

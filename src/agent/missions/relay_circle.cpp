// The paper's end-to-end experiment: every MAV takes off, flies to its station (station_north_m /
// station_east_m from where it started), circles `laps` times at speed_m_s on a circle of radius_m,
// then lands. A MAV with send_to > 0 sends packet_bytes datagrams to that MAV at rate_hz while it circles
// (sequence number and send time in the payload); receivers log nothing per packet: packets.csv has it.
#include "relay_circle.hpp"

#include <cmath>
#include <cstring>

#include "mission_steps.hpp"
#include "skyweave/agent/coroutine_mission.hpp"

namespace skyweave::agent {
namespace {

struct Params {
  double altitude_m, station_north_m, station_east_m, radius_m, speed_m_s, laps;
  bool clockwise;
  int send_to;
  double rate_hz;
  size_t packet_bytes;
};

const ParamSpecs& param_specs() {
  static const ParamSpecs specs{
      ParamSpec::number("altitude_m", 5.0, "flight height above the start", "m").in(1.0, 200.0),
      ParamSpec::number("station_north_m", 0.0, "circle centre, north of the start", "m"),
      ParamSpec::number("station_east_m", 0.0, "circle centre, east of the start", "m"),
      ParamSpec::number("radius_m", 10.0, "circle radius", "m").in(1.0, 1000.0),
      ParamSpec::number("speed_m_s", 5.0, "ground speed while circling", "m/s").in(0.1, 20.0),
      ParamSpec::number("laps", 20.0, "laps to fly (fractions allowed)").in(0.0, 10000.0),
      ParamSpec::choice("direction", "cw", {"cw", "ccw"}, "circling direction seen from above"),
      ParamSpec::integer("send_to", 0, "MAV that gets the data stream while circling; 0: none"),
      ParamSpec::number("rate_hz", 1.0, "packets per second to `send_to`", "Hz").in(0.001, 10000.0),
      ParamSpec::integer("packet_bytes", 64, "datagram size", "bytes").in(12, 60000),
  };
  return specs;
}

Params read_params(const Settings& p) {
  const ParamValues v = param_specs().read(p);
  return {v.number("altitude_m"),
          v.number("station_north_m"),
          v.number("station_east_m"),
          v.number("radius_m"),
          v.number("speed_m_s"),
          v.number("laps"),
          v.text("direction") == "cw",
          static_cast<int>(v.integer("send_to")),
          v.number("rate_hz"),
          static_cast<size_t>(v.integer("packet_bytes"))};
}

/// 'D', the sequence number, 56 bits of the send time in ns (2.28 years), zero padding.
std::vector<uint8_t> datagram(size_t bytes, uint32_t seq, SimTime now) {
  std::vector<uint8_t> payload(bytes, 0);
  const int64_t tx_ns = now.count_ns();
  payload[0] = 'D';
  std::memcpy(payload.data() + 1, &seq, sizeof seq);
  std::memcpy(payload.data() + 5, &tx_ns, 7);
  return payload;
}

/// Steers round the circle every tick, leading the target slightly, until `laps` are flown.
Task<void> circle(MissionContext& m, const Params& p, const StartPoint& centre) {
  const double omega = p.speed_m_s / p.radius_m * (p.clockwise ? 1.0 : -1.0);
  const SimTime start = m.now();
  for (;;) {
    co_await m.next_tick();
    const double elapsed_s = (m.now() - start).seconds();
    if (std::abs(omega) * elapsed_s >= p.laps * 2.0 * M_PI) co_return;
    const double a = omega * (elapsed_s + 0.5);  // angle from north, clockwise seen from above (north -> east)
    const GeoPoint t = centre.offset(p.radius_m * std::cos(a), p.radius_m * std::sin(a));
    const Vec3 v(-p.radius_m * omega * std::sin(a), p.radius_m * omega * std::cos(a), 0.0);
    m.vehicle().mcu().go_to_relative_with_velocity(t.lat_deg, t.lon_deg, p.altitude_m, v);
  }
}

Task<void> stream(MissionContext& m, const Params& p, uint32_t& sent) {
  for (;; co_await m.sleep(Duration::from_hz(p.rate_hz)))
    m.net().send(static_cast<MavId>(p.send_to), datagram(p.packet_bytes, sent++, m.now()));
}

Task<void> relay_circle(MissionContext& m, Params p) {
  Vehicle& v = m.vehicle();
  co_await v.arm_and_takeoff(p.altitude_m);
  const StartPoint centre{StartPoint{v.telemetry().position}.offset(p.station_north_m, p.station_east_m)};
  co_await v.go_to(centre.offset(p.radius_m, 0.0), p.altitude_m, 1.0);  // enter at the circle's northern point
  m.log("circle_start");
  uint32_t sent = 0;
  if (p.send_to > 0) co_await when_any(circle(m, p, centre), stream(m, p, sent));
  else co_await circle(m, p, centre);
  m.log("circle_end");
  co_await v.land();
  m.log("packets_sent", std::to_string(sent));
}

}  // namespace

void register_relay_circle(MissionRegistry& r) {
  r.add("relay-circle",
        "End-to-end experiment: fly to a station, circle `laps` times at speed_m_s (radius_m), land; "
        "send_to > 0 sends packet_bytes at rate_hz to that MAV while circling",
        param_specs(), [](const MissionSetup& s) {
          // steers every 50 ms while circling
          return std::make_unique<CoroutineMission>(
              [p = read_params(s.params)](MissionContext& m) { return relay_circle(m, p); },
              CoroutineMission::Options{.tick_period = Duration::ms(50)});
        });
}

}  // namespace skyweave::agent

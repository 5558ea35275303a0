// The paper's end-to-end experiment: every MAV takes off, flies to its station (station_north_m /
// station_east_m from where it started), circles `laps` times at speed_m_s on a circle of radius_m,
// then lands. A MAV with send_to > 0 sends packet_bytes datagrams to that MAV at rate_hz while it circles
// (sequence number and send time in the payload); receivers log nothing per packet: packets.csv has it.
#include "relay_circle.hpp"

#include <cmath>
#include <cstring>

#include "mission_steps.hpp"

namespace skyweave::agent {
namespace {

class RelayCircle final : public Agent {
 public:
  explicit RelayCircle(const Settings& p)
      : altitude_m_(p.get_double_in("altitude_m", 5.0, 1.0, 200.0)),
        station_north_m_(p.get_double("station_north_m", 0.0)),
        station_east_m_(p.get_double("station_east_m", 0.0)),
        radius_m_(p.get_double_in("radius_m", 10.0, 1.0, 1000.0)),
        speed_m_s_(p.get_double_in("speed_m_s", 5.0, 0.1, 20.0)),
        laps_(p.get_double_in("laps", 20.0, 0.0, 10000.0)),
        clockwise_(p.get_choice("direction", "cw", {"cw", "ccw"}) == "cw"),
        send_to_(static_cast<int>(p.get_int("send_to", 0))),
        rate_hz_(p.get_double_in("rate_hz", 1.0, 0.001, 10000.0)),
        packet_bytes_(static_cast<size_t>(p.get_int("packet_bytes", 64))) {
    if (packet_bytes_ < 12 || packet_bytes_ > 60000) p.fail("packet_bytes", "must be 12..60000");
  }

  Duration tick_period() const override { return Duration::ms(50); }

  void on_start(AgentContext& ctx) override {
    steps::guided_takeoff(
        ctx, altitude_m_, [this] { phase_ = Phase::Climbing; },
        [this, &ctx](const std::string& why) {
          phase_ = Phase::Done;
          ctx.finish("failed: " + why);
        });
  }

  void on_tick(AgentContext& ctx) override {
    const Telemetry& t = ctx.mcu().telemetry();
    switch (phase_) {
      case Phase::Climbing:
        if (steps::reached_altitude(t, altitude_m_) && t.has_position) {
          origin_ = t.position;
          centre_ = steps::offset(origin_, station_north_m_, station_east_m_);
          // enter the circle at its northern point
          const GeoPoint entry = steps::offset(centre_, radius_m_, 0.0);
          ctx.mcu().go_to_relative(entry.lat_deg, entry.lon_deg, altitude_m_);
          phase_ = Phase::Transit;
          target_ = entry;
        }
        break;
      case Phase::Transit:
        if (steps::horizontal_distance_m(target_, t.position) <= 1.0) {
          phase_ = Phase::Circling;
          circle_start_ = ctx.now();
          ctx.lu().log("circle_start");
          if (send_to_ > 0) send(ctx);
        }
        break;
      case Phase::Circling: {
        const double omega = speed_m_s_ / radius_m_ * (clockwise_ ? 1.0 : -1.0);
        const double elapsed_s = (ctx.now() - circle_start_).seconds();
        if (std::abs(omega) * elapsed_s >= laps_ * 2.0 * M_PI) {
          phase_ = Phase::Landing;
          ctx.lu().log("circle_end");
          ctx.mcu().land();
          break;
        }
        // angle from north, clockwise seen from above (north -> east)
        const double a = omega * (elapsed_s + 0.5);  // lead the target slightly
        const GeoPoint p = steps::offset(centre_, radius_m_ * std::cos(a), radius_m_ * std::sin(a));
        const Vec3 v(-radius_m_ * omega * std::sin(a), radius_m_ * omega * std::cos(a), 0.0);
        ctx.mcu().go_to_relative_with_velocity(p.lat_deg, p.lon_deg, altitude_m_, v);
        break;
      }
      case Phase::Landing:
        if (ctx.mcu().state().connected && !ctx.mcu().state().armed) {
          phase_ = Phase::Done;
          ctx.lu().log("packets_sent", std::to_string(sent_));
          ctx.finish("completed");
        }
        break;
      default:
        break;
    }
  }

 private:
  enum class Phase { Idle, Climbing, Transit, Circling, Landing, Done };

  void send(AgentContext& ctx) {
    if (phase_ != Phase::Circling) return;
    std::vector<uint8_t> payload(packet_bytes_, 0);
    const uint32_t seq = sent_++;
    const int64_t tx_ns = ctx.now().count_ns();
    payload[0] = 'D';
    std::memcpy(payload.data() + 1, &seq, sizeof seq);
    std::memcpy(payload.data() + 5, &tx_ns, 7);  // 56 bits of ns is 2.28 years
    ctx.ncu().send(static_cast<MavId>(send_to_), payload);
    ctx.schedule_after(Duration::from_hz(rate_hz_), [this, &ctx] { send(ctx); });
  }

  double altitude_m_, station_north_m_, station_east_m_, radius_m_, speed_m_s_, laps_;
  bool clockwise_;
  int send_to_;
  double rate_hz_;
  size_t packet_bytes_;
  Phase phase_ = Phase::Idle;
  GeoPoint origin_, centre_, target_;
  SimTime circle_start_;
  uint32_t sent_ = 0;
};

}  // namespace

void register_relay_circle(MissionRegistry& r) {
  r.add("relay-circle",
        "End-to-end experiment: fly to a station, circle `laps` times at speed_m_s (radius_m), land; "
        "send_to > 0 sends packet_bytes at rate_hz to that MAV while circling",
        [](const MissionSetup& s) { return std::make_unique<RelayCircle>(s.params); });
}

}  // namespace skyweave::agent

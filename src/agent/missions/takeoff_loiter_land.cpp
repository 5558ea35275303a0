// The paper's "takeoff, loiter and land" mission. A MAV waits (unless it is the first), arms, climbs to
// altitude_m, flies east_m/north_m from where it started, loiters loiter_s while telling MAV `notify`
// once a second, then lands. A waiting MAV starts when it first hears from another MAV.
#include "takeoff_loiter_land.hpp"

#include "mission_steps.hpp"

#include <cmath>
#include <string>

namespace skyweave::agent {
namespace {

class TakeoffLoiterLand final : public Agent {
 public:
  explicit TakeoffLoiterLand(const Settings& p)
      : altitude_m_(p.get_double_in("altitude_m", 5.0, 1.0, 500.0)),
        east_m_(p.get_double("east_m", 5.0)),
        north_m_(p.get_double("north_m", 0.0)),
        loiter_s_(p.get_double_in("loiter_s", 20.0, 0.0, 1e6)),
        wait_for_message_(p.get_bool("wait_for_message", false)),
        notify_(static_cast<int>(p.get_int("notify", -1))),
        reach_tolerance_m_(p.get_double_in("reach_tolerance_m", 0.5, 0.05, 50.0)),
        message_(p.get_string("message", "hello")) {}

  void on_start(AgentContext& ctx) override {
    if (notify_ < 0) notify_ = ctx.id() + 1;
    if (!wait_for_message_) begin(ctx, "start");
    else ctx.lu().log("waiting", "for a message from another MAV");
  }

  void on_packet(AgentContext& ctx, const ReceivedPacket& p) override {
    if (phase_ == Phase::Waiting && wait_for_message_) begin(ctx, "message from MAV " + std::to_string(p.src));
  }

  void on_tick(AgentContext& ctx) override {
    const Telemetry& t = ctx.mcu().telemetry();
    switch (phase_) {
      case Phase::Climbing:
        if (steps::reached_altitude(t, altitude_m_)) {
          phase_ = Phase::Transit;
          ctx.lu().log("reached_altitude", steps::metres(t.relative_alt_m));
          target_ = steps::offset(origin_, north_m_, east_m_);
          ctx.mcu().go_to_relative(target_.lat_deg, target_.lon_deg, altitude_m_);
        }
        break;
      case Phase::Transit: {
        const double off_m = steps::horizontal_distance_m(target_, t.position);
        if (off_m <= reach_tolerance_m_) {
          phase_ = Phase::Loiter;
          ctx.lu().log("loiter_start", steps::metres(off_m));
          notify_once(ctx);
          ctx.schedule_after(Duration::from_seconds(loiter_s_), [this, &ctx] { land(ctx); });
        }
        break;
      }
      case Phase::Loiter:
        if (ctx.now() >= next_notify_) notify_once(ctx);
        break;
      case Phase::Landing:
        if (ctx.mcu().state().connected && !ctx.mcu().state().armed) {
          phase_ = Phase::Done;
          ctx.finish("completed");
        }
        break;
      default:
        break;
    }
  }

 private:
  enum class Phase { Waiting, Arming, Climbing, Transit, Loiter, Landing, Done };

  void begin(AgentContext& ctx, const std::string& why) {
    phase_ = Phase::Arming;
    ctx.lu().log("mission_start", why);
    steps::guided_takeoff(
        ctx, altitude_m_,
        [this, &ctx] {
          if (!ctx.mcu().telemetry().has_position) return fail(ctx, "no position telemetry");
          origin_ = ctx.mcu().telemetry().position;
          phase_ = Phase::Climbing;
        },
        [this, &ctx](const std::string& why_failed) { fail(ctx, why_failed); });
  }

  void fail(AgentContext& ctx, const std::string& why) {
    if (phase_ == Phase::Done) return;
    ctx.lu().log("command_failed", why);
    phase_ = Phase::Done;
    ctx.finish("failed: " + why);
  }

  void notify_once(AgentContext& ctx) {
    next_notify_ = ctx.now() + Duration::s(1);
    if (notify_ <= 0) return;
    ctx.ncu().send(static_cast<MavId>(notify_), message_);
  }

  void land(AgentContext& ctx) {
    if (phase_ != Phase::Loiter) return;
    phase_ = Phase::Landing;
    ctx.lu().log("loiter_end");
    ctx.mcu().land([this, &ctx](CommandResult r) {
      if (r != CommandResult::Accepted) fail(ctx, std::string("land ") + to_string(r));
    });
  }

  double altitude_m_, east_m_, north_m_, loiter_s_;
  bool wait_for_message_;
  int notify_;
  double reach_tolerance_m_;
  std::string message_;
  Phase phase_ = Phase::Waiting;
  GeoPoint origin_;
  GeoPoint target_;
  SimTime next_notify_;
};

}  // namespace

void register_takeoff_loiter_land(MissionRegistry& r) {
  r.add("takeoff-loiter-land",
        "The paper's mission: take off to altitude_m, fly east_m, loiter loiter_s while messaging MAV `notify` "
        "each second, land. wait_for_message: true starts it when another MAV is first heard.",
        [](const MissionSetup& s) { return std::make_unique<TakeoffLoiterLand>(s.params); });
}

}  // namespace skyweave::agent

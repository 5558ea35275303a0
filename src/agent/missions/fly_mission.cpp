// "fly-mission": flies a QGroundControl .plan or QGC WPL .waypoints mission the way a ground station starts one on
// ArduCopter: upload it, GUIDED, arm, MISSION_START (accepted armed on the ground in GUIDED; the first item after
// home should be NAV_TAKEOFF), or just AUTO when already flying. Each MISSION_ITEM_REACHED is logged. The mission
// is over when the vehicle has landed and disarmed at the mission's end (ArduCopter disarms after a final LAND or
// RTL), or when a plan that does not land reports its last item done; any refusal or early disarm is a failure
// with a reason. With `start: auto` the agent uploads and then waits for someone (a ground station, RC) to switch
// to AUTO, and follows the mission from there.
#include "fly_mission.hpp"

#include <filesystem>
#include <memory>
#include <set>
#include <string>

#include "skyweave/agent/mission_client.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mission/mission_files.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavCmd;
using mavlink::to_wire;

constexpr uint32_t kModeAuto = to_wire(CopterMode::Auto);
constexpr Duration kLinkWait = Duration::s(30);
constexpr Duration kArmRetry = Duration::s(2);

std::string resolve(const std::string& file, const std::string& scenario_dir) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || scenario_dir.empty()) return p.string();
  return (std::filesystem::path(scenario_dir) / p).lexically_normal().string();
}

struct Params {
  std::string path;  // resolved against the scenario's folder
  bool start_auto;
  Duration arm_timeout;
};

Params read_params(const Settings& p, const std::string& scenario_dir) {
  return {resolve(p.require_string("file"), scenario_dir), p.get_choice("start", "now", {"now", "auto"}) == "auto",
          Duration::from_seconds(p.get_double_in("arm_timeout_s", 60.0, 0.0, 3600.0))};
}

class FlyMission final : public Agent {
 public:
  explicit FlyMission(const MissionSetup& setup)
      : FlyMission(setup.params, read_params(setup.params, setup.scenario_dir)) {}
  // `p` only to name a bad `file` in the error
  FlyMission(const Settings& p, Params params)
      : path_(std::move(params.path)), start_auto_(params.start_auto), arm_timeout_(params.arm_timeout) {
    try {
      plan_ = mission::read_mission_file(path_);
    } catch (const ConfigError& e) {
      p.fail("file", e.what());
    }
    if (plan_.items.size() < 2) p.fail("file", path_ + ": the mission has no items after home (item 0)");
    for (size_t i = 1; i < plan_.items.size(); ++i) {
      if (mavlink::is_nav_command(plan_.items[i].command)) {
        first_nav_is_takeoff_ = plan_.items[i].command == to_wire(MavCmd::NavTakeoff);
        break;
      }
    }
    const uint16_t last = plan_.items.back().command;
    ends_on_ground_ = last == to_wire(MavCmd::NavLand) || last == to_wire(MavCmd::NavReturnToLaunch);
  }

  void on_start(AgentContext& ctx) override {
    started_at_ = ctx.now();
    // the MCU owns the mission client; its host destroys the MCU (and these callbacks) before the agent
    mission_client_ = &ctx.mcu().missions();
    ctx.mcu().add_frame_listener([this, &ctx](const mavlink::Frame& f, SimTime) { on_frame(ctx, f); });
    ctx.mcu().missions().on_item_reached([this, &ctx](uint16_t seq) { item_reached(ctx, seq); });
    ctx.mcu().missions().on_current([this, &ctx](uint16_t seq) {
      if (phase_ == Phase::Running) ctx.lu().log("mission_current", describe(seq));
    });
    ctx.lu().log("plan_loaded", path_ + " (" + std::to_string(plan_.items.size() - 1) + " items after home)");
    if (!first_nav_is_takeoff_ && !start_auto_)
      ctx.lu().log("warning", "the first navigation item is not NAV_TAKEOFF: ArduCopter refuses AUTO on the ground");
    if (ctx.mcu().state().connected) upload(ctx);
  }

  void on_tick(AgentContext& ctx) override {
    if (phase_ == Phase::Done) return;
    if (phase_ == Phase::WaitLink) {
      if (ctx.mcu().state().connected) upload(ctx);
      else if (ctx.now() - started_at_ > kLinkWait) fail(ctx, "no heartbeat from the flight controller");
    }
  }

  void on_vehicle_state(AgentContext& ctx, const VehicleState& prev, const VehicleState& cur) override {
    if (phase_ == Phase::Done) return;
    if (phase_ == Phase::WaitAuto && cur.custom_mode == kModeAuto && prev.custom_mode != kModeAuto) {
      ctx.lu().log("mission_started", "vehicle switched to AUTO");
      run();
      return;
    }
    if (phase_ != Phase::Running) {
      if (phase_ == Phase::Starting && prev.armed && !cur.armed) fail(ctx, "disarmed before the mission started");
      return;
    }
    if (prev.custom_mode != cur.custom_mode)
      ctx.lu().log("mode_change", std::string(copter_mode_name(prev.custom_mode)) + " -> " +
                                      copter_mode_name(cur.custom_mode));
    if (prev.armed && !cur.armed) ended_disarmed(ctx, cur);
  }

 private:
  enum class Phase { WaitLink, Uploading, Starting, WaitAuto, Running, Done };

  // "seq 3 NAV_WAYPOINT (of 6)" (appends only: GCC 12 warns falsely on some string operator+ chains)
  std::string describe(uint16_t seq) const {
    std::string s = "seq ";
    s.append(std::to_string(seq));
    if (seq < plan_.items.size()) s.append(" ").append(mission::command_name(plan_.items[seq].command));
    s.append(" (of ").append(std::to_string(plan_.items.size() - 1)).append(")");
    return s;
  }

  void on_frame(AgentContext& ctx, const mavlink::Frame& f) {
    if (phase_ == Phase::Done || f.msgid != mavlink::Statustext::kId) return;
    // the autopilot's warnings explain refusals ("Auto: Missing Takeoff Cmd", "PreArm: ...")
    const auto t = mavlink::decode<mavlink::Statustext>(f);
    if (t->severity <= to_wire(mavlink::MavSeverity::Warning)) ctx.lu().log("statustext", mavlink::get_string(t->text));
  }

  void upload(AgentContext& ctx) {
    phase_ = Phase::Uploading;
    mission_client_->upload(plan_, [this, &ctx](const MissionResult& r) {
      if (phase_ == Phase::Done) return;
      if (!r.ok()) return fail(ctx, "mission upload " + to_string(r));
      ctx.lu().log("plan_uploaded", std::to_string(plan_.items.size()) + " items incl. home");
      if (start_auto_) {
        phase_ = Phase::WaitAuto;
        ctx.lu().log("waiting", "for the vehicle to be switched to AUTO");
        if (ctx.mcu().state().custom_mode == kModeAuto) run();
      } else {
        start(ctx);
      }
    });
  }

  void start(AgentContext& ctx) {
    phase_ = Phase::Starting;
    const VehicleState& s = ctx.mcu().state();
    if (s.armed && s.landed_state == to_wire(mavlink::MavLandedState::InAir)) {
      // already flying (e.g. taken off from a ground station): AUTO starts the mission from the air
      ctx.mcu().set_mode(CopterMode::Auto, [this, &ctx](CommandResult r) {
        if (phase_ != Phase::Starting) return;
        if (r != CommandResult::Accepted) return fail(ctx, std::string("set AUTO ") + to_string(r));
        ctx.lu().log("mission_started", "AUTO from the air");
        run();
      });
      return;
    }
    ctx.mcu().set_mode(CopterMode::Guided, [this, &ctx](CommandResult r) {
      if (phase_ != Phase::Starting) return;
      if (r != CommandResult::Accepted) return fail(ctx, std::string("set GUIDED ") + to_string(r));
      arm_since_ = ctx.now();
      arm(ctx);
    });
  }

  void arm(AgentContext& ctx) {
    ctx.mcu().arm([this, &ctx](CommandResult r) {
      if (phase_ != Phase::Starting) return;
      if (r == CommandResult::Accepted) return mission_start(ctx);
      // SITL refuses to arm until its EKF has GPS; keep trying for arm_timeout_s
      const bool retryable = r == CommandResult::Failed || r == CommandResult::TemporarilyRejected;
      if (!retryable || ctx.now() - arm_since_ + kArmRetry > arm_timeout_)
        return fail(ctx, std::string("arm ") + to_string(r));
      ctx.schedule_after(kArmRetry, [this, &ctx] {
        if (phase_ == Phase::Starting) arm(ctx);
      });
    });
  }

  void mission_start(AgentContext& ctx) {
    ctx.mcu().command_long(300, {0, 0, 0, 0, 0, 0, 0}, [this, &ctx](CommandResult r) {
      if (phase_ != Phase::Starting) return;
      if (r != CommandResult::Accepted) {
        std::string why = std::string("MISSION_START ") + to_string(r);
        if (!first_nav_is_takeoff_) why += " (the first item after home is not NAV_TAKEOFF)";
        return fail(ctx, why);
      }
      ctx.lu().log("mission_started", "GUIDED, armed, MISSION_START");
      run();
    });
  }

  void run() { phase_ = Phase::Running; }

  void item_reached(AgentContext& ctx, uint16_t seq) {
    if (phase_ != Phase::Running || seq == 0) return;  // GUIDED arrivals report seq 0
    reached_.insert(seq);
    ctx.lu().log("item_reached", describe(seq));
    const uint16_t last = static_cast<uint16_t>(plan_.items.size() - 1);
    if (seq == last && !ends_on_ground_ && ctx.mcu().state().armed)
      finish(ctx, "completed (the plan does not land: vehicle holds position in AUTO)");
  }

  void ended_disarmed(AgentContext& ctx, const VehicleState& cur) {
    const uint16_t last = static_cast<uint16_t>(plan_.items.size() - 1);
    const auto current = mission_client_->current_seq();
    // ArduCopter keeps a final LAND current and disarms once landed, so "at the last item" is the end
    const bool at_end = reached_.count(last) != 0 || (current && *current == last) ||
                        mission_client_->mission_state() == to_wire(mavlink::MissionState::Complete);
    if (at_end && cur.custom_mode == kModeAuto) return finish(ctx, "completed");
    std::string where = current ? describe(*current) : "an unknown item";
    fail(ctx, "disarmed at " + where + " in " + copter_mode_name(cur.custom_mode) +
                  (at_end ? "" : " before the mission's end"));
  }

  void finish(AgentContext& ctx, const std::string& outcome) {
    if (phase_ == Phase::Done) return;
    phase_ = Phase::Done;
    ctx.lu().log("mission_end", outcome);
    ctx.finish(outcome);
  }

  void fail(AgentContext& ctx, const std::string& why) {
    if (phase_ == Phase::Done) return;
    ctx.lu().log("command_failed", why);
    phase_ = Phase::Done;
    if (mission_client_ && mission_client_->busy()) mission_client_->cancel();
    ctx.finish("failed: " + why);
  }

  std::string path_;
  bool start_auto_;
  Duration arm_timeout_;
  mission::MissionPlan plan_;
  bool first_nav_is_takeoff_ = false;
  bool ends_on_ground_ = false;
  MissionClient* mission_client_ = nullptr;  // the MCU's
  Phase phase_ = Phase::WaitLink;
  SimTime started_at_;
  SimTime arm_since_;
  std::set<uint16_t> reached_;
};

}  // namespace

// Declared for `skyweave list` and unknown-key errors; FlyMission's constructor reads them with the same getters.
static const ParamSpecs& fly_mission_specs() {
  static const ParamSpecs specs{
      ParamSpec::required_text("file", "QGroundControl .plan or QGC WPL .waypoints file, relative to the scenario"),
      ParamSpec::choice("start", "now", {"now", "auto"},
                        "now: GUIDED, arm, MISSION_START; auto: wait for a ground station to switch to AUTO"),
      ParamSpec::number("arm_timeout_s", 60.0, "give up when the vehicle has not armed by then", "s").in(0.0, 3600.0),
  };
  return specs;
}

void register_fly_mission(MissionRegistry& r) {
  r.add("fly-mission",
        "Upload a QGroundControl .plan or QGC WPL .waypoints mission (`file`, relative to the scenario) and fly it "
        "in AUTO: start: now (GUIDED, arm, MISSION_START; default) or auto (wait for a ground station to switch to "
        "AUTO). Ends when the vehicle has landed and disarmed at the mission's end.",
        fly_mission_specs(), [](const MissionSetup& s) {
          fly_mission_specs().read(s.params);  // the declaration's checks, in its order, before the plan is read
          return std::make_unique<FlyMission>(s);
        });
}

}  // namespace skyweave::agent

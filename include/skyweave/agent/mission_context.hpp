#pragma once
// What a coroutine mission sees: its vehicle (MCU commands as awaitables), the network, simulated time and the
// log. Everything resumes from the agent's own callbacks (see task.hpp), so a mission reads like a script
//   co_await m.vehicle().arm_and_takeoff(5.0);
//   co_await m.vehicle().go_to(m.start().offset(0, 5), 5.0);
//   co_await m.vehicle().land();
// and still runs deterministically in simulated time.
//
// Waits on vehicle state (climb, arrival, disarm, wait_until) are judged on the mission's tick (every
// CoroutineMission::Options::tick_period), like a callback mission polling in on_tick; Vehicle::wait and the
// subscriptions (on_state_change, on_item_reached, ...) run at the instant the vehicle's frame arrives; sleep() and
// receive() timeouts use timers and are exact.
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "skyweave/agent/agent.hpp"
#include "skyweave/agent/mission_client.hpp"
#include "skyweave/agent/param_client.hpp"
#include "skyweave/agent/task.hpp"
#include "skyweave/agent/vehicle_events.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::agent {

/// A mission step that cannot go on (ends the mission unless caught).
class MissionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A command the flight controller refused or never acknowledged: what() is "<command> <MAV_RESULT>", or
/// "<command> <MAV_RESULT> (<hint>)" when the mission knows why.
class CommandError : public MissionError {
 public:
  CommandError(std::string command, CommandResult result, const std::string& hint = {});
  const std::string& command() const { return command_; }
  CommandResult result() const { return result_; }

 private:
  std::string command_;
  CommandResult result_;
};

/// A mission upload the vehicle refused (MISSION_ACK with an error) or never answered: what() is
/// "mission upload <result>", e.g. "mission upload rejected: NO_SPACE ...".
class MissionUploadError : public MissionError {
 public:
  MissionUploadError(const std::string& name, const MissionResult& result);
  const MissionResult& result() const { return result_; }

 private:
  MissionResult result_;
};

/// What get_param / set_param resolve with: the client's result and the PARAM_VALUE it got.
struct ParamReply {
  ParamResult result;
  ParamEntry entry;
  bool ok() const { return result.ok(); }
};

/// A parameter read or PARAM_SET echo that failed; what() is "<get_param|set_param> <NAME> <result>".
class ParamError : public MissionError {
 public:
  ParamError(const std::string& name, const ParamResult& result);
  ParamError(const std::string& name, const ParamReply& reply) : ParamError(name, reply.result) {}
  const ParamResult& result() const { return result_; }

 private:
  ParamResult result_;
};

/// Whether an exchange's answer is a success: COMMAND_ACK ACCEPTED, or the protocol result's ok().
inline bool succeeded(CommandResult r) { return r == CommandResult::Accepted; }
template <class R>
bool succeeded(const R& r) {
  return r.ok();
}

/// One exchange with the flight controller (an MCU command, a mission upload, a parameter read or set) awaiting its
/// answer: co_await gives the result `R`; a result that is not succeeded() throws `Error(name, result)` unless
/// unchecked() was called.
template <class R, class Error>
class Exchange {
 public:
  using Issue = std::function<void(std::function<void(R)>)>;
  Exchange(Scheduler& s, std::string name, Issue issue) : scheduler_(&s), name_(std::move(name)), issue_(std::move(issue)) {}
  /// Returns any result instead of throwing.
  Exchange&& unchecked() && {
    checked_ = false;
    return std::move(*this);
  }
  const std::string& name() const { return name_; }

  class Awaiter : public ParkedAwaiter {
   public:
    explicit Awaiter(Exchange& e) : ParkedAwaiter(*e.scheduler_), exchange_(e) {}
    bool await_ready() const noexcept { return false; }
    bool await_suspend(std::coroutine_handle<> h) {
      auto s = scheduler();
      const Scheduler::WaitId id = s->park(h);
      parked_as(id);
      issuing_ = true;
      exchange_.issue_([weak = weak_scheduler(), id, this](R r) {
        // `this` is only touched while the wait is parked, i.e. while the awaiter is alive
        if (auto sched = weak.lock(); sched && sched->parked(id)) on_result(id, std::move(r));
      });
      issuing_ = false;
      if (!result_) return true;
      s->unpark(id);  // answered during the call (a synchronous transport): continue at once
      return false;
    }
    R await_resume() {
      if (exchange_.checked_ && !succeeded(*result_)) throw Error(exchange_.name_, *result_);
      return std::move(*result_);
    }

   private:
    void on_result(Scheduler::WaitId id, R r) {
      result_ = std::move(r);
      if (!issuing_) scheduler()->wake(id);
    }
    Exchange& exchange_;
    std::optional<R> result_;
    bool issuing_ = false;
  };
  Awaiter operator co_await() & { return Awaiter(*this); }
  Awaiter operator co_await() && { return Awaiter(*this); }

 private:
  Scheduler* scheduler_;
  std::string name_;
  Issue issue_;
  bool checked_ = true;
};

/// One MCU command awaiting its COMMAND_ACK; anything but ACCEPTED throws CommandError unless unchecked().
using Command = Exchange<CommandResult, CommandError>;
using MissionUpload = Exchange<MissionResult, MissionUploadError>;
using ParamExchange = Exchange<ParamReply, ParamError>;

/// A point in time `done()` once simulated time reaches it.
class Deadline {
 public:
  Deadline(const AgentContext& ctx, SimTime at) : ctx_(&ctx), at_(at) {}
  bool done() const { return ctx_->now() >= at_; }
  SimTime at() const { return at_; }

 private:
  const AgentContext* ctx_;
  SimTime at_;
};

/// Where the mission started, with local offsets from it.
struct StartPoint {
  GeoPoint point;
  /// The point `north_m`/`east_m` from the start (same altitude).
  GeoPoint offset(double north_m, double east_m) const;
};

/// co_await sleep(d): resumes after `d` of simulated time (an agent timer).
class SleepAwaiter : public ParkedAwaiter {
 public:
  SleepAwaiter(AgentContext& ctx, Scheduler& s, Duration d) : ParkedAwaiter(s), ctx_(ctx), delay_(d) {}
  bool await_ready() const noexcept { return delay_ <= Duration(); }
  void await_suspend(std::coroutine_handle<> h);
  void await_resume() const noexcept {}

 private:
  AgentContext& ctx_;
  Duration delay_;
};

/// co_await wait_until(pred, timeout): true once `pred` holds (checked each tick), false when the timeout
/// passes first.
class UntilAwaiter : public ParkedAwaiter {
 public:
  UntilAwaiter(AgentContext& ctx, Scheduler& s, std::function<bool()> pred, std::optional<Duration> timeout,
               bool check_now);
  bool await_ready();
  void await_suspend(std::coroutine_handle<> h);
  bool await_resume() const noexcept { return held_; }

 private:
  bool check();
  AgentContext& ctx_;
  std::function<bool()> pred_;
  std::optional<SimTime> deadline_;
  bool check_now_;
  bool held_ = false;
};

/// What the vehicle reported, shared by a Vehicle's subscriptions and the MCU callbacks that feed them (which may
/// outlive the Vehicle: they hold it weakly).
struct VehicleReports {
  Listeners<const VehicleState&, const VehicleState&> state;  // previous, current
  Listeners<uint16_t> item_reached;                           // MISSION_ITEM_REACHED.seq
  Listeners<uint16_t> mission_current;                        // MISSION_CURRENT.seq
  Listeners<uint8_t, std::string_view> statustext;            // severity (MAV_SEVERITY), text
  Listeners<> changed;                                        // after each of the above: Vehicle::wait
  std::set<uint16_t> reached;                                 // every MISSION_ITEM_REACHED seq seen
};

/// co_await vehicle.wait(pred, timeout): true once `pred` holds, judged now and each time the vehicle reports
/// something (VehicleReports::changed); false when the timeout passes first.
class VehicleWait : public ParkedAwaiter {
 public:
  VehicleWait(AgentContext& ctx, Scheduler& s, std::shared_ptr<VehicleReports> reports, std::function<bool()> pred,
              std::optional<Duration> timeout);
  bool await_ready();
  void await_suspend(std::coroutine_handle<> h);
  bool await_resume() const noexcept { return held_; }

 private:
  AgentContext& ctx_;
  std::shared_ptr<VehicleReports> reports_;
  std::function<bool()> pred_;
  std::optional<SimTime> deadline_;
  bool held_ = false;
  Subscription subscription_;  // to reports_->changed while parked
};

/// How arm_and_takeoff arms: ArduPilot answers MAV_CMD_COMPONENT_ARM_DISARM with MAV_RESULT_FAILED while its
/// pre-arm checks fail (AP_Arming, e.g. SITL's EKF still settling), so it retries every `arm_retry`. The default
/// 90 attempts 1 s apart outlast ArduCopter SITL's GPS/EKF start-up (about 42 s; the scenario's ekf_warmup_s).
struct TakeoffOptions {
  int arm_attempts = 90;
  Duration arm_retry = Duration::s(1);
  /// Also give up when the next attempt would start later than this after the first one.
  std::optional<Duration> arm_timeout;
};

/// The vehicle, through its MCU.
class Vehicle {
 public:
  Vehicle(AgentContext& ctx, Scheduler& s) : ctx_(ctx), scheduler_(s) {}

  // MCU commands (each resolves with the COMMAND_ACK result; see Command).
  Command arm();
  Command disarm(bool force = false);
  Command set_mode(CopterMode mode);
  Command takeoff(double rel_alt_m);  // NAV_TAKEOFF only; arm_and_takeoff also waits for the climb
  Command command_long(mavlink::MavCmd command, const std::array<float, 7>& params);
  Command set_message_interval(uint32_t msgid, Duration interval);

  // Mission protocol (the MCU's MissionClient).
  /// Uploads `plan.items` (item 0 = home); resolves with the MISSION_ACK result (see MissionUpload).
  MissionUpload upload_mission(const mission::MissionPlan& plan);
  MissionUpload upload_mission(std::vector<mission::MissionItem> items);
  /// Starts the uploaded mission as a ground station does on ArduCopter: when armed and in the air just AUTO;
  /// else GUIDED, arm (retrying as TakeoffOptions says) and MAV_CMD_MISSION_START, which ArduCopter accepts
  /// armed on the ground in GUIDED when the first item after home is NAV_TAKEOFF. Throws CommandError.
  Task<void> start_mission(TakeoffOptions options = {});
  /// True once MISSION_ITEM_REACHED has reported `seq` since the first upload_mission / wait_item_reached /
  /// on_item_reached (checked now, then as each report arrives); false if `timeout` passes first.
  VehicleWait wait_item_reached(uint16_t seq, std::optional<Duration> timeout = std::nullopt);

  // Parameter protocol (the MCU's ParamClient). Resolve with the PARAM_VALUE; throw ParamError on failure.
  ParamExchange get_param(const std::string& name);
  /// PARAM_SET, complete once the vehicle echoes the value (Rejected when it echoes another one).
  ParamExchange set_param(const std::string& name, float value);

  /// GUIDED, arm (retrying as TakeoffOptions says), NAV_TAKEOFF to `rel_alt_m`, then the climb (within
  /// 0.25 m, as ArduCopter ends its takeoff). Remembers where it took off for MissionContext::start().
  Task<void> arm_and_takeoff(double rel_alt_m, TakeoffOptions options = {});
  /// Guided target at `rel_alt_m` above home; completes once within `tolerance_m` horizontally (checked from
  /// the next tick on) and returns that distance.
  Task<double> go_to(GeoPoint target, double rel_alt_m, double tolerance_m = 0.5);
  /// NAV_LAND / NAV_RETURN_TO_LAUNCH; complete once the vehicle is landed and disarmed.
  Task<void> land();
  Task<void> rtl();

  // Subscriptions, like MAVSDK's subscribe_*: each callback runs as the vehicle's frame arrives, until the
  // Subscription is destroyed. The Vehicle takes the MissionClient's on_item_reached / on_current slots (a
  // coroutine mission subscribes here instead).
  Subscription on_state_change(std::function<void(const VehicleState& previous, const VehicleState& current)> fn);
  Subscription on_item_reached(std::function<void(uint16_t seq)> fn);
  Subscription on_mission_current(std::function<void(uint16_t seq)> fn);
  Subscription on_statustext(std::function<void(uint8_t severity, std::string_view text)> fn);
  /// True once `pred` holds, judged now and each time the vehicle reports something (a state change, an item
  /// reached, a MISSION_CURRENT) at that frame's instant, not on the tick; false if `timeout` passes first.
  VehicleWait wait(std::function<bool()> pred, std::optional<Duration> timeout = std::nullopt);
  /// From CoroutineMission::on_vehicle_state: runs the state subscriptions, then the waits.
  void state_changed(const VehicleState& previous, const VehicleState& current);

  // Telemetry reads (the latest values the MCU has seen).
  const Telemetry& telemetry() const { return ctx_.mcu().telemetry(); }
  const VehicleState& state() const { return ctx_.mcu().state(); }
  const SensorReadings& sensors() const { return ctx_.scu().readings(); }
  bool armed() const { return state().armed; }
  std::optional<GeoPoint> takeoff_point() const { return takeoff_point_; }
  Mcu& mcu() { return ctx_.mcu(); }

 private:
  Task<void> arm_with_retries(TakeoffOptions options);
  Task<void> until_disarmed();
  void hook_mission_reports();  // once: the MissionClient's item-reached and current callbacks feed reports_
  void hook_statustext();       // once: an MCU frame listener feeds reports_
  AgentContext& ctx_;
  Scheduler& scheduler_;
  std::optional<GeoPoint> takeoff_point_;
  std::shared_ptr<VehicleReports> reports_ = std::make_shared<VehicleReports>();
  bool mission_hooked_ = false;
  bool statustext_hooked_ = false;
};

/// The network, through the NCU. Packets are buffered until received (the oldest dropped beyond kInboxSize).
class Net {
 public:
  static constexpr size_t kInboxSize = 256;
  Net(AgentContext& ctx, Scheduler& s) : ctx_(ctx), scheduler_(s) {}

  uint64_t send(MavId dst, std::string_view text) { return ctx_.ncu().send(dst, text); }
  uint64_t send(MavId dst, std::span<const uint8_t> payload) { return ctx_.ncu().send(dst, payload); }
  uint64_t broadcast(std::string_view text) { return ctx_.ncu().broadcast(text); }
  uint64_t broadcast(std::span<const uint8_t> payload) { return ctx_.ncu().broadcast(payload); }

  class ReceiveAwaiter : public ParkedAwaiter {
   public:
    ReceiveAwaiter(Net& net, std::optional<Duration> timeout) : ParkedAwaiter(net.scheduler_), net_(net), timeout_(timeout) {}
    bool await_ready();
    void await_suspend(std::coroutine_handle<> h);
    std::optional<ReceivedPacket> await_resume() { return std::move(packet_); }

   private:
    friend class Net;
    Net& net_;
    std::optional<Duration> timeout_;
    std::optional<ReceivedPacket> packet_;
  };
  /// The next packet (buffered or still to come); nullopt when `timeout` passes first.
  ReceiveAwaiter receive(std::optional<Duration> timeout = std::nullopt) { return ReceiveAwaiter(*this, timeout); }
  /// From CoroutineMission::on_packet: hands the packet to the oldest receiver, or buffers it.
  void deliver(const ReceivedPacket& p);
  uint64_t dropped() const { return dropped_; }

 private:
  struct Receiver {
    Scheduler::WaitId id;
    ReceiveAwaiter* awaiter;  // valid while `id` is parked
  };
  AgentContext& ctx_;
  Scheduler& scheduler_;
  std::deque<ReceivedPacket> inbox_;
  std::deque<Receiver> receivers_;
  uint64_t dropped_ = 0;
};

class MissionContext {
 public:
  MissionContext(AgentContext& ctx, Scheduler& s) : ctx_(ctx), scheduler_(s), vehicle_(ctx, s), net_(ctx, s) {}
  MissionContext(const MissionContext&) = delete;
  MissionContext& operator=(const MissionContext&) = delete;

  MavId id() const { return ctx_.id(); }
  SimTime now() const { return ctx_.now(); }
  Vehicle& vehicle() { return vehicle_; }
  Net& net() { return net_; }

  SleepAwaiter sleep(Duration d) { return SleepAwaiter(ctx_, scheduler_, d); }
  Deadline after(Duration d) const { return Deadline(ctx_, ctx_.now() + d); }
  /// True once `pred` holds (checked now, then each tick); false if `timeout` passes first.
  UntilAwaiter wait_until(std::function<bool()> pred, std::optional<Duration> timeout = std::nullopt) {
    return UntilAwaiter(ctx_, scheduler_, std::move(pred), timeout, true);
  }
  /// Resumes on the mission's next tick (for loops that steer every tick).
  UntilAwaiter next_tick() { return UntilAwaiter(ctx_, scheduler_, [] { return true; }, std::nullopt, false); }
  /// Where the vehicle took off (arm_and_takeoff), else its home, else where it is now.
  StartPoint start() const;
  void log(std::string_view event, std::string_view detail = {}) { ctx_.lu().log(event, detail); }
  /// A figure of the mission's outcome: summary.json's `results` for this MAV in the emulator (Lu::result).
  void result(std::string_view key, double value) { ctx_.lu().result(key, value); }
  void result(std::string_view key, std::string_view text) { ctx_.lu().result(key, text); }
  /// The outcome reported when the mission returns normally (default "completed").
  void set_outcome(std::string outcome) { outcome_ = std::move(outcome); }
  const std::string& outcome() const { return outcome_; }
  /// The callback-level context, for what has no awaitable yet.
  AgentContext& agent() { return ctx_; }
  Scheduler& scheduler() { return scheduler_; }

 private:
  AgentContext& ctx_;
  Scheduler& scheduler_;
  Vehicle vehicle_;
  Net net_;
  std::string outcome_ = "completed";
};

}  // namespace skyweave::agent

namespace skyweave {
using agent::CommandError;
using agent::MissionContext;
using agent::MissionError;
using agent::MissionUploadError;
using agent::ParamError;
}  // namespace skyweave

// MissionContext's awaitables: each parks its coroutine in the mission's Scheduler and is woken by an agent
// callback (timer, COMMAND_ACK result, packet) or by the tick, never from anywhere else.
#include "skyweave/agent/mission_context.hpp"

#include "../missions/mission_steps.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mission/mission_plan.hpp"

namespace skyweave::agent {

CommandError::CommandError(std::string command, CommandResult result, const std::string& hint)
    : MissionError(command + " " + to_string(result) + (hint.empty() ? "" : " (" + hint + ")")),
      command_(std::move(command)),
      result_(result) {}

MissionUploadError::MissionUploadError(const std::string& name, const MissionResult& result)
    : MissionError(name + " " + to_string(result)), result_(result) {}

ParamError::ParamError(const std::string& name, const ParamResult& result)
    : MissionError(name + " " + to_string(result)), result_(result) {}

GeoPoint StartPoint::offset(double north_m, double east_m) const { return steps::offset(point, north_m, east_m); }

void SleepAwaiter::await_suspend(std::coroutine_handle<> h) {
  const Scheduler::WaitId id = scheduler()->park(h);
  parked_as(id);
  // the timer may outlive the awaiter (its mission cancelled): it reaches the scheduler only by weak id
  ctx_.schedule_after(delay_, [weak = weak_scheduler(), id] {
    if (auto s = weak.lock()) s->wake(id);
  });
}

UntilAwaiter::UntilAwaiter(AgentContext& ctx, Scheduler& s, std::function<bool()> pred, std::optional<Duration> timeout,
                           bool check_now)
    : ParkedAwaiter(s), ctx_(ctx), pred_(std::move(pred)), check_now_(check_now) {
  if (timeout) deadline_ = ctx.now() + *timeout;
}

bool UntilAwaiter::check() {
  held_ = pred_();
  return held_ || (deadline_ && ctx_.now() >= *deadline_);
}

bool UntilAwaiter::await_ready() { return check_now_ && check(); }

void UntilAwaiter::await_suspend(std::coroutine_handle<> h) {
  parked_as(scheduler()->park_until(h, [this] { return check(); }));
}

VehicleWait::VehicleWait(AgentContext& ctx, Scheduler& s, std::shared_ptr<VehicleReports> reports,
                         std::function<bool()> pred, std::optional<Duration> timeout)
    : ParkedAwaiter(s), ctx_(ctx), reports_(std::move(reports)), pred_(std::move(pred)) {
  if (timeout) deadline_ = ctx.now() + *timeout;
}

bool VehicleWait::await_ready() {
  held_ = pred_();
  return held_ || (deadline_ && ctx_.now() >= *deadline_);
}

void VehicleWait::await_suspend(std::coroutine_handle<> h) {
  const Scheduler::WaitId id = scheduler()->park(h);
  parked_as(id);
  // called only while subscribed, i.e. while this awaiter lives; nothing touches `this` after the wake
  subscription_ = reports_->changed.add([this, id] {
    if (!pred_()) return;
    held_ = true;
    if (auto s = scheduler()) s->wake(id);
  });
  if (!deadline_) return;
  ctx_.schedule_after(*deadline_ - ctx_.now(), [weak = weak_scheduler(), id] {
    if (auto s = weak.lock()) s->wake(id);  // still parked: the timeout passed first
  });
}

Command Vehicle::arm() {
  return Command(scheduler_, "arm", [this](Mcu::ResultCallback cb) { mcu().arm(std::move(cb)); });
}

Command Vehicle::disarm(bool force) {
  return Command(scheduler_, "disarm", [this, force](Mcu::ResultCallback cb) { mcu().disarm(std::move(cb), force); });
}

Command Vehicle::set_mode(CopterMode mode) {
  return Command(scheduler_, std::string("set ") + copter_mode_name(static_cast<uint32_t>(mode)),
                 [this, mode](Mcu::ResultCallback cb) { mcu().set_mode(mode, std::move(cb)); });
}

Command Vehicle::takeoff(double rel_alt_m) {
  return Command(scheduler_, "takeoff", [this, rel_alt_m](Mcu::ResultCallback cb) { mcu().takeoff(rel_alt_m, std::move(cb)); });
}

Command Vehicle::command_long(mavlink::MavCmd command, const std::array<float, 7>& params) {
  return Command(scheduler_, mission::command_name(mavlink::to_wire(command)), [this, command, params](Mcu::ResultCallback cb) {
    mcu().command_long(mavlink::to_wire(command), params, std::move(cb));
  });
}

Command Vehicle::set_message_interval(uint32_t msgid, Duration interval) {
  return Command(scheduler_, "set_message_interval " + std::to_string(msgid), [this, msgid, interval](Mcu::ResultCallback cb) {
    mcu().set_message_interval(msgid, interval, std::move(cb));
  });
}

MissionUpload Vehicle::upload_mission(const mission::MissionPlan& plan) { return upload_mission(plan.items); }

MissionUpload Vehicle::upload_mission(std::vector<mission::MissionItem> items) {
  hook_mission_reports();
  return MissionUpload(scheduler_, "mission upload", [this, items = std::move(items)](auto done) {
    mcu().missions().upload_items(items, mavlink::to_wire(mavlink::MavMissionType::Mission), std::move(done));
  });
}

void Vehicle::hook_mission_reports() {
  if (mission_hooked_) return;
  mission_hooked_ = true;
  MissionClient& client = mcu().missions();
  client.on_item_reached([weak = std::weak_ptr<VehicleReports>(reports_)](uint16_t seq) {
    if (auto r = weak.lock()) {
      r->reached.insert(seq);
      r->item_reached.notify(seq);
      r->changed.notify();
    }
  });
  client.on_current([weak = std::weak_ptr<VehicleReports>(reports_)](uint16_t seq) {
    if (auto r = weak.lock()) {
      r->mission_current.notify(seq);
      r->changed.notify();
    }
  });
}

void Vehicle::hook_statustext() {
  if (statustext_hooked_) return;
  statustext_hooked_ = true;
  // the MCU keeps its frame listeners for its whole life: this one reaches the reports only while they exist
  mcu().add_frame_listener([weak = std::weak_ptr<VehicleReports>(reports_)](const mavlink::Frame& f, SimTime) {
    if (f.msgid != mavlink::Statustext::kId) return;
    auto r = weak.lock();
    if (!r) return;
    const auto t = mavlink::decode<mavlink::Statustext>(f);
    if (t) r->statustext.notify(t->severity, mavlink::get_string(t->text));
  });
}

Subscription Vehicle::on_state_change(std::function<void(const VehicleState&, const VehicleState&)> fn) {
  return reports_->state.add(std::move(fn));
}

Subscription Vehicle::on_item_reached(std::function<void(uint16_t)> fn) {
  hook_mission_reports();
  return reports_->item_reached.add(std::move(fn));
}

Subscription Vehicle::on_mission_current(std::function<void(uint16_t)> fn) {
  hook_mission_reports();
  return reports_->mission_current.add(std::move(fn));
}

Subscription Vehicle::on_statustext(std::function<void(uint8_t, std::string_view)> fn) {
  hook_statustext();
  return reports_->statustext.add(std::move(fn));
}

VehicleWait Vehicle::wait(std::function<bool()> pred, std::optional<Duration> timeout) {
  return VehicleWait(ctx_, scheduler_, reports_, std::move(pred), timeout);
}

void Vehicle::state_changed(const VehicleState& previous, const VehicleState& current) {
  const std::shared_ptr<VehicleReports> r = reports_;  // a subscriber may end the mission (and this Vehicle)
  r->state.notify(previous, current);
  r->changed.notify();
}

VehicleWait Vehicle::wait_item_reached(uint16_t seq, std::optional<Duration> timeout) {
  hook_mission_reports();
  return VehicleWait(ctx_, scheduler_, reports_, [r = reports_.get(), seq] { return r->reached.count(seq) != 0; },
                     timeout);
}

ParamExchange Vehicle::get_param(const std::string& name) {
  return ParamExchange(scheduler_, "get_param " + name, [this, name](auto done) {
    mcu().params().read(name, [done = std::move(done)](const ParamResult& r, const ParamEntry& e) { done({r, e}); });
  });
}

ParamExchange Vehicle::set_param(const std::string& name, float value) {
  return ParamExchange(scheduler_, "set_param " + name, [this, name, value](auto done) {
    mcu().params().set(name, value,
                       [done = std::move(done)](const ParamResult& r, const ParamEntry& e) { done({r, e}); });
  });
}

namespace {
/// ArduPilot's answer while pre-arm checks fail (GCS_MAVLINK::handle_command_component_arm_disarm) or busy.
bool worth_retrying(CommandResult r) { return r == CommandResult::Failed || r == CommandResult::TemporarilyRejected; }
}  // namespace

Task<void> Vehicle::arm_with_retries(TakeoffOptions options) {
  const SimTime first = ctx_.now();
  for (int attempt = 1;; ++attempt) {
    const CommandResult r = co_await arm().unchecked();
    if (r == CommandResult::Accepted) co_return;
    const bool out_of_time = options.arm_timeout && ctx_.now() - first + options.arm_retry > *options.arm_timeout;
    if (!worth_retrying(r) || attempt >= options.arm_attempts || out_of_time) throw CommandError("arm", r);
    co_await SleepAwaiter(ctx_, scheduler_, options.arm_retry);
  }
}

Task<void> Vehicle::arm_and_takeoff(double rel_alt_m, TakeoffOptions options) {
  co_await set_mode(CopterMode::Guided);
  co_await arm_with_retries(options);
  co_await takeoff(rel_alt_m);
  if (!telemetry().has_position) throw MissionError("no position telemetry");
  takeoff_point_ = telemetry().position;
  co_await UntilAwaiter(ctx_, scheduler_, [this, rel_alt_m] { return steps::reached_altitude(telemetry(), rel_alt_m); },
                        std::nullopt, false);
}

Task<void> Vehicle::start_mission(TakeoffOptions options) {
  if (state().armed && state().landed_state == mavlink::to_wire(mavlink::MavLandedState::InAir)) {
    co_await set_mode(CopterMode::Auto);  // already flying: AUTO starts the mission from the air
    co_return;
  }
  co_await set_mode(CopterMode::Guided);
  co_await arm_with_retries(options);
  co_await command_long(mavlink::MavCmd::MissionStart, {0, 0, 0, 0, 0, 0, 0});
}

Task<double> Vehicle::go_to(GeoPoint target, double rel_alt_m, double tolerance_m) {
  mcu().go_to_relative(target.lat_deg, target.lon_deg, rel_alt_m);
  double off_m = 0.0;
  co_await UntilAwaiter(
      ctx_, scheduler_,
      [&] {
        off_m = steps::horizontal_distance_m(target, telemetry().position);
        return off_m <= tolerance_m;
      },
      std::nullopt, false);
  co_return off_m;
}

Task<void> Vehicle::until_disarmed() {
  co_await UntilAwaiter(ctx_, scheduler_, [this] { return state().connected && !state().armed; }, std::nullopt, false);
}

Task<void> Vehicle::land() {
  co_await Command(scheduler_, "land", [this](Mcu::ResultCallback cb) { mcu().land(std::move(cb)); });
  co_await until_disarmed();
}

Task<void> Vehicle::rtl() {
  co_await Command(scheduler_, "rtl", [this](Mcu::ResultCallback cb) { mcu().return_to_launch(std::move(cb)); });
  co_await until_disarmed();
}

bool Net::ReceiveAwaiter::await_ready() {
  if (net_.inbox_.empty()) return false;
  packet_ = std::move(net_.inbox_.front());
  net_.inbox_.pop_front();
  return true;
}

void Net::ReceiveAwaiter::await_suspend(std::coroutine_handle<> h) {
  const Scheduler::WaitId id = scheduler()->park(h);
  parked_as(id);
  net_.receivers_.push_back({id, this});
  if (!timeout_) return;
  net_.ctx_.schedule_after(*timeout_, [weak = weak_scheduler(), id] {
    if (auto s = weak.lock()) s->wake(id);  // still parked: no packet came, resume with nullopt
  });
}

void Net::deliver(const ReceivedPacket& p) {
  while (!receivers_.empty()) {
    const Receiver r = receivers_.front();
    receivers_.pop_front();
    if (!scheduler_.parked(r.id)) continue;  // timed out or cancelled
    r.awaiter->packet_ = p;
    scheduler_.wake(r.id);
    return;
  }
  if (inbox_.size() >= kInboxSize) {
    inbox_.pop_front();
    ++dropped_;
  }
  inbox_.push_back(p);
}

StartPoint MissionContext::start() const {
  if (auto p = vehicle_.takeoff_point()) return {*p};
  const Telemetry& t = ctx_.mcu().telemetry();
  if (t.home) return {*t.home};
  return {t.position};
}

}  // namespace skyweave::agent

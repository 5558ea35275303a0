#include "skyweave/companion/agent_runtime.hpp"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "recorder.hpp"  // the emulator's run-folder writer (src/engine), so both write the same files
#include "fc_signing.hpp"
#include "run_summary.hpp"
#include "skyweave/companion/flight_events.hpp"
#include "skyweave/core/event_queue.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/mavlink/tlog.hpp"

namespace skyweave::companion {
namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr double kRadToDeg = 180.0 / M_PI;
// The longest sleep: the MCU's heartbeat to the flight controller (1 Hz) and its command retries are judged on
// poll(), so the loop looks at the clock at least this often even when nothing arrives.
constexpr Duration kMaxSleep = Duration::ms(100);
// The link id in the companion's signatures (MAVLink: the sender's channel); the flight controller keeps a replay
// stream per (system, component, link), so any fixed value works.
constexpr uint8_t kFcSigningLinkId = 1;

uint64_t unix_now_us() {
  // tlogs of a real flight carry the real date, as MAVProxy's do
  return static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

/// --fc udpin: answer only a sender whose datagram holds a whole MAVLink frame (valid checksum), so a stray or
/// hostile datagram on the port cannot divert the mission's commands (ArduPilot's udpin follows any sender).
io::ByteLink::Options follow_only_mavlink(io::ByteLink::Options o) {
  o.adopt_sender = [](std::span<const uint8_t> datagram) { return mavlink::holds_frame(datagram); };
  return o;
}

std::string make_log_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError("--log " + dir + ": cannot create the folder: " + ec.message());
  return dir;
}

std::string state_text(const agent::VehicleState& s) {
  return std::string(agent::copter_mode_name(s.custom_mode)) + (s.armed ? ", armed" : ", disarmed");
}

}  // namespace

struct AgentRuntime::Impl final : agent::AgentContext, agent::Ncu, agent::Scu, agent::Lu, agent::MavlinkTransport {
  Impl(RuntimeOptions o, std::unique_ptr<agent::Agent> a)
      : opt(std::move(o)),
        mission(std::move(a)),
        ncu_socket(opt.net),
        log_dir_ready(make_log_dir(opt.log_dir)),
        recorder(opt.log_dir),
        fc(opt.fc, follow_only_mavlink(opt.fc_link)),
        telemetry_period(Duration::from_hz(opt.telemetry_rate_hz)),
        start(SteadyClock::now()) {
    if (opt.write_tlog) tlog = std::make_unique<mavlink::TlogWriter>(opt.log_dir + "/mav-" + std::to_string(opt.id) + ".tlog");
    if (opt.signing_key) signing.emplace(*opt.signing_key, kFcSigningLinkId);
    agent::Mcu::Options mo;
    mo.own_sysid = opt.sysid;  // a companion computer shares its vehicle's system id (MAV_COMP_ID_ONBOARD_COMPUTER)
    mo.target_sysid = opt.sysid;
    mcu_ = std::make_unique<agent::Mcu>(static_cast<agent::MavlinkTransport&>(*this), mo, [this] { return now_; });
    mcu_->on_state_change([this](const agent::VehicleState& prev, const agent::VehicleState& cur) { vehicle_changed(prev, cur); });
  }

  // ---- AgentContext --------------------------------------------------------------------------------------
  MavId id() const override { return opt.id; }
  SimTime now() const override { return now_; }
  agent::Mcu& mcu() override { return *mcu_; }
  agent::Ncu& ncu() override { return *this; }
  const agent::Scu& scu() const override { return *this; }
  agent::Lu& lu() override { return *this; }
  agent::TimerId schedule_after(Duration delay, std::function<void()> fn) override {
    return timers.schedule(now_ + delay, [this, f = std::move(fn)] {
      if (!finished_) f();
    });
  }
  void cancel(agent::TimerId timer) override { timers.cancel(timer); }
  void finish(std::string_view why) override {
    if (finished_) return;
    finished_ = true;
    outcome = std::string(why);
    recorder.event(now_, opt.id, "MISSION_END", outcome);
  }
  bool finished() const override { return finished_; }

  // ---- NCU -----------------------------------------------------------------------------------------------
  uint64_t send(MavId dst, std::span<const uint8_t> payload) override { return send_packet(dst, payload); }
  uint64_t broadcast(std::span<const uint8_t> payload) override { return send_packet(kBroadcastId, payload); }

  uint64_t send_packet(MavId dst, std::span<const uint8_t> payload) {
    const uint64_t packet_id = next_packet_id++;
    ++packets_sent;
    std::optional<net::LossReason> lost;
    if (dst == opt.id) {
      lost = net::LossReason::NoSuchNode;  // as in the emulator: a packet to oneself goes nowhere
    } else if (payload.size() > io::kNcuMaxPayloadBytes) {
      lost = net::LossReason::FrameTooLong;
    } else {
      io::NcuHeader h;
      h.src = opt.id;
      h.dst = dst;
      h.packet_id = packet_id;
      h.send_time_ns = now_.count_ns();
      const UdpNcu::SendResult r = ncu_socket.send(h, payload);
      if (r == UdpNcu::SendResult::NoRoute) lost = net::LossReason::NoRoute;
      if (r == UdpNcu::SendResult::Failed) lost = net::LossReason::Unknown;
    }
    if (lost) record_unsent(packet_id, dst, payload.size(), *lost);
    return packet_id;
  }

  /// The sender's only packets.csv rows: packets that never left (receivers log the others, docs/ncu-protocol.md).
  void record_unsent(uint64_t packet_id, MavId dst, size_t size, net::LossReason why) {
    net::PacketRecord r;
    r.packet_id = packet_id;
    r.src = opt.id;
    r.dst = dst;
    r.size_bytes = size;
    r.tx_time = now_;
    r.distance_m = NAN;
    r.loss = why;
    r.lost_at = opt.id;
    recorder.packet(r);
  }

  // ---- SCU / LU / MAVLink transport ----------------------------------------------------------------------
  const agent::SensorReadings& readings() const override {
    sensor = agent::sensor_readings(mcu_->telemetry());
    return sensor;
  }
  void log(std::string_view event, std::string_view detail) override { note(std::string(event), std::string(detail)); }
  void write(std::span<const uint8_t> frame) override {
    const uint64_t us = unix_now_us();
    if (signing) frame = signing->sign(frame, us);  // as it goes on the wire, in the tlog too
    if (frame.empty()) return;
    if (tlog) tlog->write(us, frame);
    fc.write(frame);
  }

  void note(const std::string& kind, const std::string& detail) { recorder.event(now_, opt.id, kind, detail); }

  // ---- the flight controller -----------------------------------------------------------------------------
  void vehicle_changed(const agent::VehicleState& prev, const agent::VehicleState& cur) {
    for (const FlightEvent& e : flight.update(cur)) note(e.kind, e.detail);
    if (!heard_vehicle && cur.connected) {
      heard_vehicle = true;
      note("fc_heartbeat", "system " + std::to_string(opt.sysid) + ": " + state_text(cur));
    } else if (prev.connected && !cur.connected) {
      note("fc_heartbeat_lost", "no HEARTBEAT for 3 s");
    } else if (!prev.connected && cur.connected) {
      note("fc_heartbeat_restored", state_text(cur));
    }
    if (!prev.connected && cur.connected) request_streams();
    flight_clock();
    if (started && !finished_) mission->on_vehicle_state(*this, prev, cur);
  }

  /// The rates the runtime relies on, asked for on every (re)connection: a real flight controller's port may stream
  /// little by default (ArduPilot SRn_* parameters), and landed_state at EXTENDED_SYS_STATE's default 1 Hz would
  /// date TAKEOFF and LAND late. SET_MESSAGE_INTERVAL (MAV_CMD 511), acknowledged like any command.
  void request_streams() {
    const std::pair<uint32_t, Duration> rates[] = {
        {mavlink::GlobalPositionInt::kId, Duration::ms(100)}, {mavlink::Attitude::kId, Duration::ms(100)},
        {mavlink::ExtendedSysState::kId, Duration::ms(200)}, {mavlink::SysStatus::kId, Duration::ms(500)}};
    for (const auto& [msgid, interval] : rates) mcu_->set_message_interval(msgid, interval);
  }

  void flight_clock() {
    const bool up = flight.airborne();
    if (up && !in_air) airborne_since = now_;
    if (!up && in_air) flight_time_s += (now_ - airborne_since).seconds();
    in_air = up;
  }

  void link_events() {
    for (const io::LinkEvent& e : fc.take_events()) {
      if (e.kind == io::LinkEvent::Kind::Connected) {
        note(link_connections == 0 ? "fc_link" : "fc_link_restored", e.detail);
        ++link_connections;
        from_fc_parser.reset();  // a new connection starts on a frame boundary
      } else {
        note("fc_link_lost", e.detail);
        ++link_losses;
      }
    }
  }

  void bytes_from_fc() {
    rx.clear();
    fc.take_received(rx);
    if (rx.empty()) return;
    if (!signing && !tlog) {
      mcu_->on_bytes(rx);
      return;
    }
    const uint64_t us = unix_now_us();
    if (!signing) {
      from_fc_parser.feed(rx, [&](const mavlink::Frame& f) { tlog->write(us, f.bytes()); });
      mcu_->on_bytes(rx);
      return;
    }
    from_fc_parser.feed(rx, [&](const mavlink::Frame& f) {
      if (tlog) tlog->write(us, f.bytes());  // the tlog keeps what arrived, dropped frames included
      if (signing->accept(f, us)) mcu_->on_bytes(f.bytes());
    });
    say_once_if_dropping();
  }

  /// A flight controller without our key (or none) looks like silence to the mission: say why, once.
  void say_once_if_dropping() {
    if (said_signing_drops || signing->stats().dropped() == 0) return;
    said_signing_drops = true;
    const FcSigningStats& s = signing->stats();
    note("fc_signing_drops", "frames from the flight controller without a valid signature are dropped (" +
                                 std::to_string(s.unsigned_dropped) + " unsigned, " + std::to_string(s.bad_signature) +
                                 " bad signature so far): does it have the same key?");
  }

  // ---- the network ---------------------------------------------------------------------------------------
  void packets_from_peers() {
    datagrams.clear();
    discoveries.clear();
    ncu_socket.receive(datagrams, discoveries);
    for (const auto& d : discoveries)
      note(d.what == PeerTable::Learned::New ? "peer_discovered" : "peer_moved",
           "MAV " + std::to_string(d.id) + " at " + d.address.text());
    for (const auto& d : datagrams) deliver(d);
  }

  void deliver(const io::NcuDatagram& d) {
    net::PacketRecord r;
    r.packet_id = d.header.packet_id;
    r.src = d.header.src;
    r.dst = opt.id;
    r.size_bytes = d.payload.size();
    r.tx_time = SimTime::from_ns(d.header.send_time_ns);  // the sender's clock
    r.rx_time = now_;
    r.distance_m = NAN;  // a socket knows no geometry, power or route
    recorder.packet(r);
    if (!started || finished_) {
      ++packets_before_start;
      return;
    }
    agent::ReceivedPacket p;
    p.src = d.header.src;
    p.payload = d.payload;
    p.tx_time = r.tx_time;
    p.rx_time = now_;
    mission->on_packet(*this, p);
  }

  void hello_if_due() {
    if (now_ < next_hello) return;
    ncu_socket.send_hello(now_.count_ns());
    next_hello = now_ + opt.hello_period;
  }

  // ---- the mission ---------------------------------------------------------------------------------------
  void start_when_ready() {
    if (started) return;
    const auto& s = mcu_->state();
    if (!s.connected) return;
    if (!mcu_->telemetry().has_position) {
      if (!said_waiting_for_position) note("fc_waiting", "for a position (GLOBAL_POSITION_INT)");
      said_waiting_for_position = true;
      return;
    }
    started = true;
    mission->on_start(*this);
    const Duration period = mission->tick_period();
    if (period > Duration()) timers.schedule(now_ + period, [this] { tick(); });
  }

  void tick() {
    if (finished_) return;
    mission->on_tick(*this);
    timers.schedule(now_ + mission->tick_period(), [this] { tick(); });
  }

  bool done() const { return finished_ && mcu_->state().connected && !mcu_->state().armed; }

  // ---- records -------------------------------------------------------------------------------------------
  void telemetry_if_due() {
    if (now_ < next_telemetry) return;
    next_telemetry = now_ + telemetry_period;
    const agent::Telemetry& t = mcu_->telemetry();
    // rows only while bytes flow: a gap in telemetry.csv is a gap in what the vehicle told us
    if (!t.has_position || !mcu_->state().connected || !fc.connected()) return;
    engine::TelemetryRow row;
    row.mav = opt.id;
    row.position = t.position;
    row.rel_alt_m = t.relative_alt_m;
    row.velocity_ned_m_s = t.velocity_ned_m_s;
    row.roll_deg = t.roll_rad * kRadToDeg;
    row.pitch_deg = t.pitch_rad * kRadToDeg;
    row.yaw_deg = t.yaw_rad * kRadToDeg;
    row.mode = agent::copter_mode_name(mcu_->state().custom_mode);
    row.armed = mcu_->state().armed;
    row.current_a = t.battery_current_a;
    row.energy_j = t.energy_j;
    row.pressure_pa = t.pressure_hpa * 100.0;
    row.speed_m_s = t.groundspeed_m_s;
    row.battery_v = t.battery_voltage_v;
    recorder.telemetry(now_, row);
  }

  // ---- the loop ------------------------------------------------------------------------------------------
  void clock_tick() { now_ = SimTime() + Duration::ns(std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now() - start).count()); }

  /// One pass: everything that is due now, in a fixed order (bytes in, timers, start, MCU upkeep, bytes out).
  void pass() {
    clock_tick();
    fc.poll(SteadyClock::now());
    link_events();
    bytes_from_fc();
    packets_from_peers();
    const SimTime t = now_;
    timers.run_until(t, now_);  // each timer runs at its own due time, like the emulator's event queue
    now_ = t;
    start_when_ready();
    mcu_->poll();
    hello_if_due();
    telemetry_if_due();
    fc.poll(SteadyClock::now());  // what the mission and the MCU wrote leaves now, not a sleep later
    recorder.maybe_flush(now_);
  }

  /// Sleeps until the next thing is due or bytes arrive on the flight-controller link or an NCU socket.
  void sleep() {
    clock_tick();
    SimTime due = std::min({timers.next_time(), next_hello, next_telemetry, now_ + kMaxSleep});
    const int64_t wait_ms = std::clamp<int64_t>((due - now_).count_ns() / 1'000'000 + 1, 0, kMaxSleep.count_ns() / 1'000'000);
    std::vector<pollfd> fds;
    if (const int h = fc.native_handle(); h >= 0) fds.push_back({h, POLLIN, 0});
    for (int h : ncu_socket.native_handles()) fds.push_back({h, POLLIN, 0});
    ::poll(fds.data(), fds.size(), static_cast<int>(wait_ms));  // EINTR (a signal) just ends the sleep early
  }

  RunResult run(const std::atomic<int>& stop) {
    clock_tick();
    note("fc_waiting", "for the flight controller at " + opt.fc.text);
    note("ncu", "listening on udp:" + ncu_socket.local_address() + ", broadcast " + ncu_socket.broadcast_address());
    RunResult result;
    for (;;) {
      if (const int s = stop.load()) {
        result.signal = s;
        break;
      }
      pass();
      if (done()) break;
      sleep();
    }
    clock_tick();
    if (result.signal) note("interrupted", signal_name(result.signal));
    result.mission_finished = finished_;
    result.outcome = outcome;
    close(result);
    return result;
  }

  void close(const RunResult& result) {
    if (in_air) flight_time_s += (now_ - airborne_since).seconds();
    if (tlog) tlog->flush();
    recorder.flush_all();
    SummaryInputs in{opt, now_, result, recorder, flight_time_s, packets_sent, packets_before_start,
                     ncu_socket, fc, link_connections, link_losses, *mcu_, signing ? &signing->stats() : nullptr};
    write_summary(in);
  }

  RuntimeOptions opt;
  std::unique_ptr<agent::Agent> mission;
  UdpNcu ncu_socket;          // first: a --net that cannot bind leaves no half-made log folder
  std::string log_dir_ready;  // created before the files in it
  engine::Recorder recorder;
  io::ByteLink fc;
  std::unique_ptr<mavlink::TlogWriter> tlog;
  std::unique_ptr<agent::Mcu> mcu_;
  EventQueue timers;
  Duration telemetry_period;
  SteadyClock::time_point start;
  SimTime now_;
  SimTime next_telemetry;
  SimTime next_hello;
  mavlink::Parser from_fc_parser;  // splits the flight controller's bytes into frames for the tlog and signing
  std::optional<FcSigning> signing;  // --signing-key
  bool said_signing_drops = false;
  std::vector<uint8_t> rx;
  std::vector<io::NcuDatagram> datagrams;
  std::vector<UdpNcu::Discovery> discoveries;
  mutable agent::SensorReadings sensor;
  uint64_t next_packet_id = 1;
  uint64_t packets_sent = 0;
  uint64_t packets_before_start = 0;
  uint64_t link_connections = 0;
  uint64_t link_losses = 0;
  FlightEventTracker flight;
  bool heard_vehicle = false;
  bool said_waiting_for_position = false;
  bool started = false;
  bool finished_ = false;
  std::string outcome;
  bool in_air = false;
  SimTime airborne_since;
  double flight_time_s = 0.0;
};

AgentRuntime::AgentRuntime(RuntimeOptions options, std::unique_ptr<agent::Agent> mission)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(mission))) {}
AgentRuntime::~AgentRuntime() = default;
RunResult AgentRuntime::run(const std::atomic<int>& stop) { return impl_->run(stop); }

}  // namespace skyweave::companion

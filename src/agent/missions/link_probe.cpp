// The paper's node-to-node link measurement. `link-receiver` hovers at altitude and counts probes;
// `link-sender` hovers at successive stops step_east_m apart and sends packets_per_stop probes of
// packet_bytes at rate_hz from each, then flies back next to the receiver and tells it to land.
// Stops are logged (stop_begin/stop_end with the index) so analysis can group packets.csv rows by stop.
#include "link_probe.hpp"

#include <cstring>

#include "mission_steps.hpp"

namespace skyweave::agent {
namespace {

constexpr uint8_t kReady = 'R';
constexpr uint8_t kProbe = 'P';
constexpr uint8_t kEnd = 'E';

class LinkReceiver final : public Agent {
 public:
  explicit LinkReceiver(const Settings& p) : altitude_m_(p.get_double_in("altitude_m", 5.0, 1.0, 200.0)) {}

  void on_start(AgentContext& ctx) override {
    steps::guided_takeoff(
        ctx, altitude_m_, [this] { climbing_ = true; }, [&ctx](const std::string& why) { ctx.finish("failed: " + why); });
  }

  void on_tick(AgentContext& ctx) override {
    if (climbing_ && steps::reached_altitude(ctx.mcu().telemetry(), altitude_m_)) {
      climbing_ = false;
      hovering_ = true;
      ctx.lu().log("ready");
    }
    if (hovering_ && !heard_probe_ && ctx.now() >= next_ready_) {
      const uint8_t msg = kReady;
      ctx.ncu().broadcast(std::span(&msg, 1));
      next_ready_ = ctx.now() + Duration::s(1);
    }
    if (landing_ && ctx.mcu().state().connected && !ctx.mcu().state().armed) {
      landing_ = false;
      ctx.lu().log("probes_received", std::to_string(received_));
      ctx.finish("completed");
    }
  }

  void on_packet(AgentContext& ctx, const ReceivedPacket& p) override {
    if (p.payload.empty()) return;
    if (p.payload[0] == kProbe) {
      heard_probe_ = true;
      ++received_;
    } else if (p.payload[0] == kEnd && hovering_) {
      hovering_ = false;
      landing_ = true;
      ctx.mcu().land();
    }
  }

 private:
  double altitude_m_;
  bool climbing_ = false, hovering_ = false, landing_ = false, heard_probe_ = false;
  SimTime next_ready_;
  uint64_t received_ = 0;
};

class LinkSender final : public Agent {
 public:
  explicit LinkSender(const Settings& p)
      : altitude_m_(p.get_double_in("altitude_m", 5.0, 1.0, 200.0)),
        packets_per_stop_(p.get_int("packets_per_stop", 1000)),
        rate_hz_(p.get_double_in("rate_hz", 1.0, 0.001, 10000.0)),
        packet_bytes_(static_cast<size_t>(p.get_int("packet_bytes", 7))),
        stops_(static_cast<int>(p.get_int("stops", 20))),
        step_east_m_(p.get_double("step_east_m", 5.0)),
        settle_s_(p.get_double_in("settle_s", 2.0, 0.0, 600.0)),
        peer_(static_cast<MavId>(p.get_int("peer", 1))) {
    if (packets_per_stop_ < 1) p.fail("packets_per_stop", "must be at least 1");
    if (stops_ < 1 || stops_ > 255) p.fail("stops", "must be 1..255");
    if (packet_bytes_ < 6 || packet_bytes_ > 65000) p.fail("packet_bytes", "must be 6..65000 (probe header is 6 bytes)");
  }

  void on_start(AgentContext& ctx) override { ctx.lu().log("waiting", "for the receiver's READY"); }

  void on_packet(AgentContext& ctx, const ReceivedPacket& p) override {
    if (phase_ != Phase::Waiting || p.payload.empty() || p.payload[0] != kReady) return;
    phase_ = Phase::Climbing;
    steps::guided_takeoff(
        ctx, altitude_m_, [] {}, [this, &ctx](const std::string& why) {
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
          begin_stop(ctx);
        }
        break;
      case Phase::Moving:
        if (steps::horizontal_distance_m(target_, t.position) <= 0.3) {
          phase_ = Phase::Settling;
          ctx.schedule_after(Duration::from_seconds(settle_s_), [this, &ctx] { begin_stop(ctx); });
        }
        break;
      case Phase::Returning:
        if (steps::horizontal_distance_m(target_, t.position) <= 0.5) {
          phase_ = Phase::Ending;
          for (int i = 0; i < 10; ++i)
            ctx.schedule_after(Duration::ms(200) * i, [&ctx, this] {
              const uint8_t msg = kEnd;
              ctx.ncu().send(peer_, std::span(&msg, 1));
            });
          ctx.schedule_after(Duration::s(3), [&ctx] { ctx.mcu().land(); });
        }
        break;
      case Phase::Ending:
        if (ctx.mcu().state().connected && !ctx.mcu().state().armed && ctx.mcu().state().landed_state == 1) {
          phase_ = Phase::Done;
          ctx.finish("completed");
        }
        break;
      default:
        break;
    }
  }

 private:
  enum class Phase { Waiting, Climbing, Sending, Moving, Settling, Returning, Ending, Done };

  void begin_stop(AgentContext& ctx) {
    phase_ = Phase::Sending;
    sent_in_stop_ = 0;
    ctx.lu().log("stop_begin", std::to_string(stop_));
    send_probe(ctx);
  }

  void send_probe(AgentContext& ctx) {
    std::vector<uint8_t> payload(packet_bytes_, 0);
    payload[0] = kProbe;
    payload[1] = static_cast<uint8_t>(stop_);
    const uint32_t seq = static_cast<uint32_t>(sent_in_stop_);
    std::memcpy(payload.data() + 2, &seq, sizeof seq);
    ctx.ncu().send(peer_, payload);
    ++sent_in_stop_;
    if (sent_in_stop_ < packets_per_stop_) {
      ctx.schedule_after(Duration::from_hz(rate_hz_), [this, &ctx] { send_probe(ctx); });
      return;
    }
    // the last probe's interval still belongs to this stop
    ctx.schedule_after(Duration::from_hz(rate_hz_), [this, &ctx] { end_stop(ctx); });
  }

  void end_stop(AgentContext& ctx) {
    ctx.lu().log("stop_end", std::to_string(stop_));
    ++stop_;
    if (stop_ < stops_) {
      phase_ = Phase::Moving;
      target_ = steps::offset(origin_, 0.0, step_east_m_ * stop_);
    } else {
      phase_ = Phase::Returning;
      target_ = steps::offset(origin_, 0.0, 0.0);
    }
    ctx.mcu().go_to_relative(target_.lat_deg, target_.lon_deg, altitude_m_);
  }

  double altitude_m_;
  long long packets_per_stop_;
  double rate_hz_;
  size_t packet_bytes_;
  int stops_;
  double step_east_m_;
  double settle_s_;
  MavId peer_;
  Phase phase_ = Phase::Waiting;
  GeoPoint origin_, target_;
  int stop_ = 0;
  long long sent_in_stop_ = 0;
};

}  // namespace

void register_link_probe(MissionRegistry& r) {
  r.add("link-receiver", "Node-to-node receiver: hovers at altitude_m, announces READY, lands when the sender says END",
        [](const MissionSetup& s) { return std::make_unique<LinkReceiver>(s.params); });
  r.add("link-sender",
        "Node-to-node sender: packets_per_stop probes of packet_bytes at rate_hz from each of `stops` stops "
        "step_east_m apart, to MAV `peer`",
        [](const MissionSetup& s) { return std::make_unique<LinkSender>(s.params); });
}

}  // namespace skyweave::agent

// The paper's node-to-node link measurement. `link-receiver` hovers at altitude and counts probes;
// `link-sender` hovers at successive stops step_east_m apart and sends packets_per_stop probes of
// packet_bytes at rate_hz from each, then flies back next to the receiver and tells it to land.
// Stops are logged (stop_begin/stop_end with the index) so analysis can group packets.csv rows by stop.
// Probes go unicast to `peer` (the MAC retries each up to its retry limit: packet success) or, with
// broadcast: true, as broadcasts (one try each: per-frame reception, what Pei & Henderson's ns-3 curves show);
// the sender logs which (link_variant) and analyze link reports it.
#include "link_probe.hpp"

#include <cstring>

#include "mission_steps.hpp"
#include "skyweave/agent/coroutine_mission.hpp"

namespace skyweave::agent {
namespace {

constexpr uint8_t kReady = 'R';
constexpr uint8_t kProbe = 'P';
constexpr uint8_t kEnd = 'E';

bool starts_with(const std::optional<ReceivedPacket>& p, uint8_t tag) { return p && !p->payload.empty() && p->payload[0] == tag; }

Task<void> link_receiver(MissionContext& m, double altitude_m) {
  co_await m.vehicle().arm_and_takeoff(altitude_m);
  m.log("ready");
  uint64_t received = 0;
  bool heard_probe = false;
  auto announce = [&]() -> Task<void> {  // READY once a second until the first probe
    for (const uint8_t ready = kReady; !heard_probe; co_await m.sleep(Duration::s(1))) m.net().broadcast(std::span(&ready, 1));
    co_await m.wait_until([] { return false; });  // done announcing; the listener decides the end
  };
  auto listen = [&]() -> Task<void> {
    for (auto p = co_await m.net().receive(); !starts_with(p, kEnd); p = co_await m.net().receive()) {
      if (!starts_with(p, kProbe)) continue;
      heard_probe = true;
      ++received;
    }
  };
  co_await when_any(listen(), announce());
  co_await m.vehicle().land();
  m.log("probes_received", std::to_string(received));
}

struct SenderParams {
  double altitude_m;
  long long packets_per_stop;
  double rate_hz;
  size_t packet_bytes;
  int stops;
  double step_east_m, settle_s;
  MavId peer;
  bool broadcast;
};

const ParamSpecs& sender_specs() {
  static const ParamSpecs specs{
      ParamSpec::number("altitude_m", 5.0, "flight height above the start", "m").in(1.0, 200.0),
      ParamSpec::integer("packets_per_stop", 1000, "probes sent from each stop").at_least(1),
      ParamSpec::number("rate_hz", 1.0, "probes per second", "Hz").in(0.001, 10000.0),
      ParamSpec::integer("packet_bytes", 7, "probe size", "bytes").in(6, 65000, "probe header is 6 bytes"),
      ParamSpec::integer("stops", 20, "stops, each step_east_m further east").in(1, 255),
      ParamSpec::number("step_east_m", 5.0, "distance between stops", "m"),
      ParamSpec::number("settle_s", 2.0, "wait at each stop before probing", "s").in(0.0, 600.0),
      ParamSpec::integer("peer", 1, "the receiving MAV"),
      ParamSpec::flag("broadcast", false, "send probes as broadcasts (no MAC retries) instead of unicast to peer"),
  };
  return specs;
}

const ParamSpecs& receiver_specs() {
  static const ParamSpecs specs{
      ParamSpec::number("altitude_m", 5.0, "hover height above the start", "m").in(1.0, 200.0),
  };
  return specs;
}

SenderParams read_sender_params(const Settings& p) {
  const ParamValues v = sender_specs().read(p);
  return {v.number("altitude_m"),
          v.integer("packets_per_stop"),
          v.number("rate_hz"),
          static_cast<size_t>(v.integer("packet_bytes")),
          static_cast<int>(v.integer("stops")),
          v.number("step_east_m"),
          v.number("settle_s"),
          static_cast<MavId>(v.integer("peer")),
          v.flag("broadcast")};
}

/// 'P', the stop index, the probe's sequence number in its stop (host order), zero padding.
std::vector<uint8_t> probe(size_t bytes, int stop, long long seq_in_stop) {
  std::vector<uint8_t> payload(bytes, 0);
  payload[0] = kProbe;
  payload[1] = static_cast<uint8_t>(stop);
  const uint32_t seq = static_cast<uint32_t>(seq_in_stop);
  std::memcpy(payload.data() + 2, &seq, sizeof seq);
  return payload;
}

Task<void> link_sender(MissionContext& m, SenderParams p) {
  m.log("link_variant", p.broadcast ? "broadcast" : "unicast");
  m.log("waiting", "for the receiver's READY");
  while (!starts_with(co_await m.net().receive(), kReady)) {
  }
  Vehicle& v = m.vehicle();
  co_await v.arm_and_takeoff(p.altitude_m);
  const StartPoint origin{v.telemetry().position};  // where the climb ended
  for (int stop = 0; stop < p.stops; ++stop) {
    if (stop > 0) {
      co_await v.go_to(origin.offset(0.0, p.step_east_m * stop), p.altitude_m, 0.3);
      co_await m.sleep(Duration::from_seconds(p.settle_s));
    }
    m.log("stop_begin", std::to_string(stop));
    for (long long i = 0; i < p.packets_per_stop; ++i) {
      const std::vector<uint8_t> payload = probe(p.packet_bytes, stop, i);
      if (p.broadcast) {
        m.net().broadcast(payload);
      } else {
        m.net().send(p.peer, payload);
      }
      co_await m.sleep(Duration::from_hz(p.rate_hz));  // the last probe's interval still belongs to this stop
    }
    m.log("stop_end", std::to_string(stop));
  }
  co_await v.go_to(origin.offset(0.0, 0.0), p.altitude_m, 0.5);
  const uint8_t end = kEnd;
  for (int i = 0; i < 10; ++i, co_await m.sleep(Duration::ms(200))) m.net().send(p.peer, std::span(&end, 1));
  co_await m.sleep(Duration::s(1));  // the receiver lands first
  co_await v.land();
  co_await m.wait_until([&] { return v.state().landed_state == mavlink::to_wire(mavlink::MavLandedState::OnGround); });
}

}  // namespace

void register_link_probe(MissionRegistry& r) {
  r.add("link-receiver", "Node-to-node receiver: hovers at altitude_m, announces READY, lands when the sender says END",
        receiver_specs(), [](const MissionSetup& s) {
          return std::make_unique<CoroutineMission>(
              [alt = receiver_specs().read(s.params).number("altitude_m")](MissionContext& m) { return link_receiver(m, alt); });
        });
  r.add("link-sender",
        "Node-to-node sender: packets_per_stop probes of packet_bytes at rate_hz from each of `stops` stops "
        "step_east_m apart, to MAV `peer`",
        sender_specs(), [](const MissionSetup& s) {
          return std::make_unique<CoroutineMission>(
              [p = read_sender_params(s.params)](MissionContext& m) { return link_sender(m, p); });
        });
}

}  // namespace skyweave::agent

#pragma once
// The network-model interface: the paper's Table 4 in skyweave's terms.
//   submit()          = netDataReady: the NCU hands the model a packet at the current time
//   advance_to()      = netSendData: the model delivers every packet due by then
//   update_node()     = globalPositionChanged: the engine pushes each MAV's true position and velocity
// Positions are NED metres in the scenario's shared local frame. A packet submitted at time t is never
// delivered before the engine's next tick. Randomness comes only from the streams given at construction.
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "skyweave/core/geo.hpp"
#include "skyweave/core/ids.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::net {

using Payload = std::shared_ptr<const std::vector<uint8_t>>;

struct Packet {
  uint64_t id = 0;       // unique per run, assigned by the engine in submit order
  MavId src = 0;
  MavId dst = kBroadcastId;
  Payload payload;
  SimTime tx_time;
  size_t size_bytes() const { return payload ? payload->size() : 0; }
};

/// A packet handed to a destination MAV, with what the model knows about its reception.
struct Delivery {
  uint64_t packet_id = 0;
  MavId src = 0;
  MavId dst = 0;        // the receiving MAV (never kBroadcastId)
  Payload payload;
  SimTime tx_time;
  SimTime rx_time;
  double rss_dbm = NAN;  // NaN where the model has no radio
  double snr_db = NAN;   // SNR/SINR where the model has one
  int hops = -1;         // -1 unknown; 1 = direct
};

/// Why a packet did not reach an intended receiver, as far as the model can tell (packets.csv `loss`).
enum class LossReason : uint8_t {
  None = 0,       // delivered
  Unknown,        // the model cannot tell (or did not look)
  NotReceived,    // on the air, but the receiver's radio did not decode it (weak signal, noise, collision)
  OutOfRange,     // never reachable: beyond the model's range / below the receiver's preamble gate
  RandomLoss,     // an explicit loss probability (range model)
  RetryLimit,     // unicast: the MAC gave up after its retries on some hop
  NoRoute,        // no route to the destination (routing protocol or static table)
  TtlExpired,     // IP TTL reached zero (a routing loop)
  QueueOverflow,  // a full queue (MAC, routing-protocol or ARP) dropped it
  QueueTimeout,   // waited too long in a queue (MAC lifetime, routing buffer)
  ArpFailed,      // the next hop's address never resolved
  ChannelBusy,    // CSMA/CA gave up: the medium stayed busy (802.15.4)
  FrameTooLong,   // payload plus headers exceed the radio's largest frame (802.15.4: 127 bytes)
  NoSuchNode,     // the destination is not in the scenario, or a packet to oneself
  InFlight,       // still travelling when the run or the model's loss timeout ended
  TotalLoss,      // sent during a scheduled total-loss window (network faults, skyweave/net/faults.hpp)
  Partition,      // sent across a scheduled partition (network faults)
};
inline constexpr size_t kLossReasonCount = static_cast<size_t>(LossReason::Partition) + 1;

/// Stable snake_case name for CSV and JSON ("" for None).
const char* to_string(LossReason reason);

/// One row of packets.csv: the fate of one packet at one intended receiver.
struct PacketRecord {
  uint64_t packet_id = 0;
  MavId src = 0;
  MavId dst = 0;  // the intended receiver (for broadcasts: each other MAV)
  size_t size_bytes = 0;
  SimTime tx_time;
  std::optional<SimTime> rx_time;  // empty when lost
  double distance_m = 0.0;         // 3-D distance at send time
  double rss_dbm = NAN;
  double snr_db = NAN;
  int hops = -1;
  LossReason loss = LossReason::None;  // set by the model when rx_time is empty
  MavId lost_at = 0;                   // the MAV where it was dropped, 0 when unknown
  bool delivered() const { return rx_time.has_value(); }
};

struct NodeState {
  Vec3 position_ned_m = Vec3::Zero();
  Vec3 velocity_ned_m_s = Vec3::Zero();
};

/// Per-MAV traffic counters, for overhead figures: bytes put on the air — whole MPDUs (802.11: MAC header,
/// LLC, IP, UDP, wire header, payload, FCS; 802.15.4: the PSDU) with every retry and forward, so the built-in
/// wifi model and the ns-3 backend count the same; the range model (no radio) counts application bytes.
struct TrafficCounters {
  uint64_t data_tx_bytes = 0;
  uint64_t routing_tx_bytes = 0;
  uint64_t data_tx_packets = 0;
  uint64_t routing_tx_packets = 0;
};

class NetworkModel {
 public:
  NetworkModel() = default;
  NetworkModel(const NetworkModel&) = delete;
  NetworkModel& operator=(const NetworkModel&) = delete;
  virtual ~NetworkModel() = default;

  /// Short registry name ("range", "wifi", "ns3").
  virtual std::string name() const = 0;
  /// Called once per MAV, in id order, before the first tick.
  virtual void add_node(MavId id, const NodeState& initial) = 0;
  /// globalPositionChanged: called every tick for every MAV, in id order, before submits.
  virtual void update_node(MavId id, const NodeState& state) = 0;
  /// Every MAV's update_node of one tick at once (ids[i] gets states[i], same order and sizes): one virtual call a
  /// tick instead of one a MAV, in the engine's serial phase. A model may override it with a plain copy.
  virtual void update_nodes(std::span<const MavId> ids, std::span<const NodeState> states) {
    for (size_t i = 0; i < ids.size(); ++i) update_node(ids[i], states[i]);
  }
  /// netDataReady: queue a packet for transmission at packet.tx_time (the current time).
  virtual void submit(const Packet& packet) = 0;
  /// netSendData: advance the model to `until`, appending deliveries with rx_time <= until (in rx_time
  /// order) and the packet records that became final.
  virtual void advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) = 0;
  /// End of run: append records still pending (e.g. packets never received) as lost.
  virtual void finish(SimTime end, std::vector<PacketRecord>& records) = 0;
  /// Per-MAV traffic counters, where the model knows them (default: none).
  virtual std::optional<TrafficCounters> counters(MavId) const { return std::nullopt; }
};

}  // namespace skyweave::net

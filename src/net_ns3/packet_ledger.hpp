#pragma once
// The fate of every packet handed to an ns-3 backend: which intended receivers still wait for it, the drops
// seen on its way, and the Delivery / PacketRecord rows this turns into. Radio-independent (no ns-3 here):
// the 802.11b and 802.15.4 scenes both report arrivals and drops to it.
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "skyweave/net/network_model.hpp"

namespace skyweave::net_ns3 {

/// What the receiving radio knew about an arrival.
struct ArrivalInfo {
  double rss_dbm = NAN;
  double snr_db = NAN;
  int hops = -1;
};

class PacketLedger {
 public:
  /// A packet was submitted; `receivers` maps each intended receiver to its 3-D distance at send time
  /// (empty for a unicast to a MAV not in the scenario, recorded lost as no_such_node).
  void open(const net::Packet& packet, std::map<MavId, double> receivers);

  /// A copy of packet `id` from `src` with `payload_bytes` reached `dst` at `at`: the first copy for an
  /// intended receiver becomes a Delivery and a delivered record; anything else is ignored.
  void arrive(uint64_t id, MavId src, size_t payload_bytes, MavId dst, SimTime at, const ArrivalInfo& info);

  /// A drop of packet `id` from `src` at MAV `at` (0 = at the source). For a unicast it is the fate at its one
  /// receiver; a broadcast dropped before the air is lost for every receiver still waiting.
  void note_loss(uint64_t id, MavId src, net::LossReason why, MavId at = 0);

  /// Packets sent `timeout` or longer before `now` become final as lost, in packet id then receiver order.
  void expire(SimTime now, Duration timeout);
  /// End of run: everything still waiting becomes lost as in_flight (unless a drop already explained it).
  void finish();

  /// Moves out what became final since the last call.
  void take(std::vector<net::Delivery>& deliveries, std::vector<net::PacketRecord>& records);

 private:
  struct Target {
    double distance_m = NAN;
    net::LossReason loss = net::LossReason::None;  // the last drop seen on its way, if any
    MavId lost_at = 0;
  };
  struct Pending {
    net::Packet packet;
    std::map<MavId, Target> dsts;  // intended receivers still waiting
  };

  // `unseen`: the reason for receivers no drop accounted for
  void emit_lost(const Pending& p, net::LossReason unseen);
  static net::PacketRecord record_of(const Pending& p, MavId dst, double distance_m);

  void erase(std::map<uint64_t, Pending>::iterator it);

  std::map<uint64_t, Pending> pending_;  // by packet id
  // (tx time ns, packet id) of every pending packet: expire() touches only the due ones (a full scan per
  // tick cost the 100-MAV ns-3 benchmark half its speed with thousands of broadcasts waiting)
  std::set<std::pair<int64_t, uint64_t>> by_tx_time_;
  std::vector<net::Delivery> deliveries_;
  std::vector<net::PacketRecord> records_;
};

}  // namespace skyweave::net_ns3

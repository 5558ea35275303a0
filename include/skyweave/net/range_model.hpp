#pragma once
// The paper's default "range" network: a packet reaches every MAV within range_m of the sender (3-D distance at
// send time) after a fixed latency, each receiver independently losing it with probability loss_prob (stream
// "net/range", index = receiver id). No radio: rss/snr are NaN, hops 1 when delivered.
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "skyweave/core/rng.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net {

struct RangeConfig {
  double range_m = 100.0;                 // key range_m
  Duration latency = Duration::ms(1);     // key latency_ms
  double loss_prob = 0.0;                 // key loss_prob, in [0, 1]
};

/// Reads range_m, latency_ms, loss_prob (does not call reject_unused).
RangeConfig range_config_from_settings(const Settings& settings);

class RangeModel final : public NetworkModel {
 public:
  RangeModel(const RangeConfig& config, const RngStreams& streams);

  std::string name() const override { return "range"; }
  void add_node(MavId id, const NodeState& initial) override;
  void update_node(MavId id, const NodeState& state) override;
  void update_nodes(std::span<const MavId> ids, std::span<const NodeState> states) override;
  void submit(const Packet& packet) override;
  void advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) override;
  void finish(SimTime end, std::vector<PacketRecord>& records) override;
  std::optional<TrafficCounters> counters(MavId id) const override;

 private:
  struct Node {
    NodeState state;
    Rng loss_rng;
    TrafficCounters counters;
  };
  struct Pending {
    PacketRecord record;  // rx_time set iff it will be delivered
    SimTime due;
    Payload payload;
  };
  using Key = std::tuple<SimTime, uint64_t, MavId>;  // (due time, packet id, receiver)

  Node* find(MavId id);
  const Node* find(MavId id) const;

  RangeConfig config_;
  RngStreams streams_;
  // nodes in the order they were added, found by id through slot_ (index + 1, 0 = none): the per-tick position
  // updates of every MAV are an array access, not a tree walk; ids_ keeps them in id order for broadcasts
  std::vector<Node> nodes_;
  std::vector<uint32_t> slot_;
  std::vector<MavId> ids_;
  std::map<Key, Pending> pending_;
};

}  // namespace skyweave::net

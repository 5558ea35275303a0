#include "skyweave/net/range_model.hpp"

#include <algorithm>
#include <cmath>

namespace skyweave::net {

RangeConfig range_config_from_settings(const Settings& s) {
  RangeConfig c;
  c.range_m = s.get_double_in("range_m", c.range_m, 0.0, 1e9);
  const double latency_ms = s.get_double_in("latency_ms", 1.0, 0.0, 3.6e6);
  c.latency = Duration::from_seconds(latency_ms * 1e-3);
  c.loss_prob = s.get_double_in("loss_prob", c.loss_prob, 0.0, 1.0);
  return c;
}

RangeModel::RangeModel(const RangeConfig& config, const RngStreams& streams) : config_(config), streams_(streams) {}

RangeModel::Node* RangeModel::find(MavId id) {
  return id < slot_.size() && slot_[id] != 0 ? &nodes_[slot_[id] - 1] : nullptr;
}

const RangeModel::Node* RangeModel::find(MavId id) const {
  return id < slot_.size() && slot_[id] != 0 ? &nodes_[slot_[id] - 1] : nullptr;
}

void RangeModel::add_node(MavId id, const NodeState& initial) {
  if (Node* n = find(id)) {
    n->state = initial;
    return;
  }
  nodes_.push_back(Node{initial, streams_.derive("net/range", id), {}});
  if (slot_.size() <= id) slot_.resize(static_cast<size_t>(id) + 1, 0);
  slot_[id] = static_cast<uint32_t>(nodes_.size());
  ids_.insert(std::lower_bound(ids_.begin(), ids_.end(), id), id);
}

void RangeModel::update_node(MavId id, const NodeState& state) {
  if (Node* n = find(id)) n->state = state;
}

void RangeModel::update_nodes(std::span<const MavId> ids, std::span<const NodeState> states) {
  for (size_t i = 0; i < ids.size(); ++i)
    if (Node* n = find(ids[i])) n->state = states[i];
}

void RangeModel::submit(const Packet& packet) {
  Node* src = find(packet.src);
  if (src) {
    src->counters.data_tx_packets += 1;
    src->counters.data_tx_bytes += packet.size_bytes();
  }
  const SimTime due = packet.tx_time + config_.latency;
  auto add_target = [&](MavId dst) {
    PacketRecord r;
    r.packet_id = packet.id;
    r.src = packet.src;
    r.dst = dst;
    r.size_bytes = packet.size_bytes();
    r.tx_time = packet.tx_time;
    r.distance_m = NAN;
    r.loss = LossReason::NoSuchNode;
    Node* rx = find(dst);
    // unknown sender or receiver, or a packet to oneself: lost, distance unknown
    if (src && rx && dst != packet.src) {
      r.distance_m = (rx->state.position_ned_m - src->state.position_ned_m).norm();
      bool ok = r.distance_m <= config_.range_m;
      r.loss = ok ? LossReason::None : LossReason::OutOfRange;
      // draw only for in-range receivers so each receiver's stream advances once per packet it could get
      if (ok && config_.loss_prob > 0.0 && rx->loss_rng.bernoulli(config_.loss_prob)) {
        ok = false;
        r.loss = LossReason::RandomLoss;
      }
      if (ok) {
        r.rx_time = due;
        r.hops = 1;
      }
    }
    pending_[Key{due, packet.id, dst}] = Pending{r, due, packet.payload};
  };
  if (packet.dst == kBroadcastId) {
    for (const MavId id : ids_)
      if (id != packet.src) add_target(id);
  } else {
    add_target(packet.dst);
  }
}

void RangeModel::advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) {
  // pending_ is ordered by (due, packet id, dst): exactly the delivery order
  while (!pending_.empty() && pending_.begin()->second.due <= until) {
    auto node = pending_.extract(pending_.begin());
    const Pending& p = node.mapped();
    if (p.record.delivered()) {
      Delivery d;
      d.packet_id = p.record.packet_id;
      d.src = p.record.src;
      d.dst = p.record.dst;
      d.payload = p.payload;
      d.tx_time = p.record.tx_time;
      d.rx_time = *p.record.rx_time;
      d.hops = 1;
      deliveries.push_back(std::move(d));
    }
    records.push_back(p.record);
  }
}

void RangeModel::finish(SimTime, std::vector<PacketRecord>& records) {
  for (auto& [key, p] : pending_) {
    PacketRecord r = p.record;
    if (r.delivered()) r.loss = LossReason::InFlight;  // out-of-range ones keep their reason
    r.rx_time.reset();
    r.hops = -1;
    records.push_back(r);
  }
  pending_.clear();
}

std::optional<TrafficCounters> RangeModel::counters(MavId id) const {
  const Node* n = find(id);
  if (!n) return std::nullopt;
  return n->counters;
}

}  // namespace skyweave::net

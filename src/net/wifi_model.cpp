// NetworkModel interface of the built-in 802.11b model: nodes, submits, the event loop and packet records.
#include <algorithm>
#include <cmath>

#include "skyweave/core/assert.hpp"
#include "wifi_model_impl.hpp"

namespace skyweave::net {

std::unique_ptr<NetworkModel> make_wifi_model(const WifiConfig& config, const RngStreams& streams) {
  return std::make_unique<detail::WifiModel>(config, streams);
}

namespace detail {

WifiModel::WifiModel(const WifiConfig& config, const RngStreams& streams)
    : config_(config),
      streams_(streams),
      noise_w_(noise_floor_w(config.noise_bandwidth_hz, config.noise_figure_db)),
      drop_below_dbm_(config.rx_sensitivity_dbm + ratio_to_db(22.0 / 20.0)),
      cca_ed_w_(dbm_to_w(config.cca_ed_threshold_dbm)),
      cca_sensitivity_w_(dbm_to_w(config.cca_sensitivity_dbm)) {}

void WifiModel::add_node(MavId id, const NodeState& initial) {
  if (auto it = index_.find(id); it != index_.end()) {
    nodes_[it->second].state = initial;
    return;
  }
  Node node;
  node.id = id;
  node.state = initial;
  node.cw = config_.cw_min;
  node.backoff_rng = streams_.derive("net/wifi/backoff", id);
  node.rx_rng = streams_.derive("net/wifi/rx", id);
  index_[id] = static_cast<NodeIndex>(nodes_.size());
  nodes_.push_back(std::move(node));
}

void WifiModel::update_node(MavId id, const NodeState& state) {
  // positions take effect for transmissions that start from now on
  if (auto it = index_.find(id); it != index_.end()) nodes_[it->second].state = state;
}

void WifiModel::submit(const Packet& packet) {
  Track track;
  track.packet = packet;
  auto src = index_.find(packet.src);
  auto add_target = [&](MavId dst) {
    auto rx = index_.find(dst);
    double distance_m = NAN;
    if (src != index_.end() && rx != index_.end())
      distance_m = (nodes_[rx->second].state.position_ned_m - nodes_[src->second].state.position_ned_m).norm();
    track.targets.push_back(Target{dst, distance_m});
  };
  if (packet.dst == kBroadcastId) {
    for (const auto& [id, idx] : index_)
      if (id != packet.src) add_target(id);
  } else {
    add_target(packet.dst);
  }
  track.open = track.targets.size();
  const uint64_t id = packet.id;
  SKYWEAVE_ASSERT(!tracks_.count(id), "packet ids must be unique");
  tracks_.emplace(id, std::move(track));

  // unknown sender or receiver, or a packet to oneself: never on the air, lost at once
  const bool unicast_ok = packet.dst == kBroadcastId || (index_.count(packet.dst) && packet.dst != packet.src);
  if (src == index_.end() || !unicast_ok || tracks_.at(id).targets.empty()) {
    lose_packet(id);
    return;
  }
  push(std::max(packet.tx_time, now_), EventKind::Enqueue, src->second, id);
}

void WifiModel::advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) {
  while (!events_.empty() && events_.top().time <= until) {
    const Event e = events_.top();
    events_.pop();
    now_ = e.time;
    dispatch(e);
  }
  if (until > now_) now_ = until;
  // events already run in time order; ties by (packet id, receiver) for a stable documented order
  std::stable_sort(out_deliveries_.begin(), out_deliveries_.end(), [](const Delivery& x, const Delivery& y) {
    if (x.rx_time != y.rx_time) return x.rx_time < y.rx_time;
    if (x.packet_id != y.packet_id) return x.packet_id < y.packet_id;
    return x.dst < y.dst;
  });
  std::stable_sort(out_records_.begin(), out_records_.end(), [](const PacketRecord& x, const PacketRecord& y) {
    return x.packet_id != y.packet_id ? x.packet_id < y.packet_id : x.dst < y.dst;
  });
  deliveries.insert(deliveries.end(), out_deliveries_.begin(), out_deliveries_.end());
  records.insert(records.end(), out_records_.begin(), out_records_.end());
  out_deliveries_.clear();
  out_records_.clear();
}

void WifiModel::finish(SimTime, std::vector<PacketRecord>& records) {
  // whatever is still queued, on the air or unacknowledged never arrived
  std::vector<uint64_t> open;
  for (const auto& [id, track] : tracks_) open.push_back(id);
  for (uint64_t id : open) lose_packet(id);
  std::stable_sort(out_records_.begin(), out_records_.end(), [](const PacketRecord& x, const PacketRecord& y) {
    return x.packet_id != y.packet_id ? x.packet_id < y.packet_id : x.dst < y.dst;
  });
  records.insert(records.end(), out_records_.begin(), out_records_.end());
  out_records_.clear();
  out_deliveries_.clear();
}

std::optional<TrafficCounters> WifiModel::counters(MavId id) const {
  auto it = index_.find(id);
  if (it == index_.end()) return std::nullopt;
  return nodes_[it->second].counters;
}

void WifiModel::push(SimTime at, EventKind kind, NodeIndex node, uint64_t a, uint64_t b) {
  events_.push(Event{at, next_seq_++, kind, node, a, b});
}

void WifiModel::dispatch(const Event& e) {
  switch (e.kind) {
    case EventKind::Enqueue: mac_enqueue(e.node, e.a); break;
    case EventKind::Access: on_access(e.node, e.a); break;
    case EventKind::TxEnd: on_tx_end(e.node, e.a); break;
    case EventKind::SignalStart: on_signal_start(e.node, e.a, static_cast<size_t>(e.b)); break;
    case EventKind::SignalEnd: on_signal_end(e.node, e.a); break;
    case EventKind::DetectEnd: on_detect_end(e.node, e.a); break;
    case EventKind::HeaderEnd: on_header_end(e.node, e.a); break;
    case EventKind::AckTimeout: on_ack_timeout(e.node, e.a); break;
    case EventKind::SendAck: on_send_ack(e.node, e.a, static_cast<NodeIndex>(e.b)); break;
    case EventKind::NavEnd: medium_changed(e.node); break;
  }
}

WifiModel::Target* WifiModel::find_target(Track& track, MavId dst) {
  auto it = std::lower_bound(track.targets.begin(), track.targets.end(), dst, [](const Target& t, MavId d) { return t.dst < d; });
  return (it != track.targets.end() && it->dst == dst) ? &*it : nullptr;
}

void WifiModel::finalize_target(uint64_t packet_id, MavId dst, std::optional<SimTime> rx_time) {
  auto it = tracks_.find(packet_id);
  if (it == tracks_.end()) return;
  Track& track = it->second;
  Target* t = find_target(track, dst);
  if (!t || t->done) return;
  t->done = true;
  PacketRecord r;
  r.packet_id = packet_id;
  r.src = track.packet.src;
  r.dst = dst;
  r.size_bytes = track.packet.size_bytes();
  r.tx_time = track.packet.tx_time;
  r.rx_time = rx_time;
  r.distance_m = t->distance_m;
  r.rss_dbm = t->rss_dbm;
  r.snr_db = t->snr_db;
  r.hops = rx_time ? 1 : -1;
  out_records_.push_back(r);
  if (--track.open == 0) tracks_.erase(it);
}

void WifiModel::lose_packet(uint64_t packet_id) {
  auto it = tracks_.find(packet_id);
  if (it == tracks_.end()) return;
  std::vector<MavId> open;
  for (const Target& t : it->second.targets)
    if (!t.done) open.push_back(t.dst);
  for (MavId dst : open) finalize_target(packet_id, dst, std::nullopt);
}

void WifiModel::deliver(NodeIndex rx, const Frame& frame, const Reception& r) {
  auto it = tracks_.find(frame.packet_id);
  if (it == tracks_.end()) return;
  Target* t = find_target(it->second, nodes_[rx].id);
  if (!t || t->done) return;  // a retransmission already delivered (lost ACK)
  t->rss_dbm = r.rss_dbm;
  t->snr_db = ratio_to_db(r.min_sinr);
  Delivery d;
  d.packet_id = frame.packet_id;
  d.src = it->second.packet.src;
  d.dst = nodes_[rx].id;
  d.payload = it->second.packet.payload;
  d.tx_time = it->second.packet.tx_time;
  d.rx_time = now_;
  d.rss_dbm = t->rss_dbm;
  d.snr_db = t->snr_db;
  d.hops = 1;
  out_deliveries_.push_back(std::move(d));
  finalize_target(frame.packet_id, nodes_[rx].id, now_);
}

}  // namespace detail
}  // namespace skyweave::net

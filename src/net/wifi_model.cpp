// NetworkModel interface of the built-in 802.11b model: nodes, submits, the event loop and packet records.
#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "skyweave/core/assert.hpp"
#include "wifi_model_impl.hpp"

namespace skyweave::net {

std::unique_ptr<NetworkModel> make_wifi_model(const WifiConfig& config, const RngStreams& streams) {
  return std::make_unique<detail::WifiModel>(config, streams);
}

namespace detail {
namespace {

// Sorts by a key that is unique within the batch (each (packet, receiver) is final once), so an unstable
// sort of (key, index) pairs gives exactly the stable order, without moving the large rows around more than
// once. `keys` and `out` are scratch buffers kept between calls.
template <class Row, class Key, class KeyOf>
void sort_rows(std::vector<Row>& rows, std::vector<std::pair<Key, size_t>>& keys, std::vector<Row>& out, KeyOf key_of) {
  if (rows.size() < 2) return;
  keys.clear();
  bool sorted = true;
  for (size_t i = 0; i < rows.size(); ++i) {
    keys.emplace_back(key_of(rows[i]), i);
    sorted = sorted && (i == 0 || !(keys[i].first < keys[i - 1].first));
  }
  if (sorted) return;
  std::sort(keys.begin(), keys.end());
  out.clear();
  for (const auto& [key, i] : keys) out.push_back(rows[i]);
  rows.swap(out);
}

}  // namespace

void WifiModel::sort_deliveries(std::vector<Delivery>& v) {
  sort_rows(v, delivery_keys_, delivery_scratch_, [](const Delivery& d) { return std::tuple(d.rx_time, d.packet_id, d.dst); });
}

void WifiModel::sort_records(std::vector<PacketRecord>& v) {
  sort_rows(v, record_keys_, record_scratch_, [](const PacketRecord& r) { return std::pair(r.packet_id, r.dst); });
}

WifiModel::WifiModel(const WifiConfig& config, const RngStreams& streams)
    : config_(config),
      streams_(streams),
      noise_w_(noise_floor_w(config.noise_bandwidth_hz, config.noise_figure_db)),
      drop_below_dbm_(config.rx_sensitivity_dbm + ratio_to_db(22.0 / 20.0)),
      cca_ed_w_(dbm_to_w(config.cca_ed_threshold_dbm)),
      cca_sensitivity_w_(dbm_to_w(config.cca_sensitivity_dbm)),
      undetectable_below_w_(dbm_to_w(config.preamble_min_rssi_dbm) * (1.0 - 1e-9)) {}

void WifiModel::add_node(MavId id, const NodeState& initial) {
  if (const NodeIndex i = index_of(id); i != kNoNode) {
    nodes_[i].state = initial;
    return;
  }
  Node node;
  node.id = id;
  node.state = initial;
  node.cw = config_.cw_min;
  node.backoff_rng = streams_.derive("net/wifi/backoff", id);
  node.rx_rng = streams_.derive("net/wifi/rx", id);
  index_[id] = static_cast<NodeIndex>(nodes_.size());
  if (slot_of_id_.size() <= id) slot_of_id_.resize(id + 1u, kNoNode);
  slot_of_id_[id] = static_cast<NodeIndex>(nodes_.size());
  nodes_.push_back(std::move(node));
  // rank of each node among all ids, for finding broadcast targets without a search
  NodeIndex rank = 0;
  for (const auto& [mav, idx] : index_) nodes_[idx].rank = rank++;
}

void WifiModel::update_node(MavId id, const NodeState& state) {
  // positions take effect for transmissions that start from now on
  if (const NodeIndex i = index_of(id); i != kNoNode) nodes_[i].state = state;
}

void WifiModel::update_nodes(std::span<const MavId> ids, std::span<const NodeState> states) {
  for (size_t i = 0; i < ids.size(); ++i)
    if (const NodeIndex n = index_of(ids[i]); n != kNoNode) nodes_[n].state = states[i];
}

void WifiModel::submit(const Packet& packet) {
  Track track;
  track.packet = packet;
  const NodeIndex src = index_of(packet.src);
  auto add_target = [&](MavId dst, NodeIndex rx) {
    double distance_m = NAN;
    if (src != kNoNode && rx != kNoNode) distance_m = (nodes_[rx].state.position_ned_m - nodes_[src].state.position_ned_m).norm();
    track.targets.push_back(Target{dst, distance_m});
  };
  if (packet.dst == kBroadcastId) {
    track.targets.reserve(index_.size());
    for (const auto& [id, idx] : index_)
      if (id != packet.src) add_target(id, idx);
  } else {
    add_target(packet.dst, index_of(packet.dst));
  }
  track.open = track.targets.size();
  const uint64_t id = packet.id;
  auto [it, inserted] = tracks_.emplace(id, std::move(track));
  SKYWEAVE_ASSERT(inserted, "packet ids must be unique");

  // unknown sender or receiver, or a packet to oneself: never on the air, lost at once
  const bool unicast_ok = packet.dst == kBroadcastId || (index_of(packet.dst) != kNoNode && packet.dst != packet.src);
  if (src == kNoNode || !unicast_ok || it->second.targets.empty()) {
    lose_packet(id, LossReason::NoSuchNode, packet.src);
    return;
  }
  push(std::max(packet.tx_time, now_), EventKind::Enqueue, src, id);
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
  sort_deliveries(out_deliveries_);
  sort_records(out_records_);
  deliveries.insert(deliveries.end(), out_deliveries_.begin(), out_deliveries_.end());
  records.insert(records.end(), out_records_.begin(), out_records_.end());
  out_deliveries_.clear();
  out_records_.clear();
}

void WifiModel::finish(SimTime, std::vector<PacketRecord>& records) {
  // whatever is still queued, on the air or unacknowledged never arrived
  std::vector<uint64_t> open;
  for (const auto& [id, track] : tracks_) open.push_back(id);
  for (uint64_t id : open) lose_packet(id, LossReason::InFlight, 0);
  sort_records(out_records_);
  records.insert(records.end(), out_records_.begin(), out_records_.end());
  out_records_.clear();
  out_deliveries_.clear();
}

std::optional<TrafficCounters> WifiModel::counters(MavId id) const {
  const NodeIndex i = index_of(id);
  if (i == kNoNode) return std::nullopt;
  return nodes_[i].counters;
}

WifiModel::NodeIndex WifiModel::index_of(MavId id) const { return id < slot_of_id_.size() ? slot_of_id_[id] : kNoNode; }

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
  emit_record(track, *t, rx_time);
  if (track.open == 0) tracks_.erase(it);
}

void WifiModel::emit_record(Track& track, Target& t, std::optional<SimTime> rx_time, LossReason loss, MavId lost_at) {
  t.done = true;
  PacketRecord r;
  r.packet_id = track.packet.id;
  r.src = track.packet.src;
  r.dst = t.dst;
  r.size_bytes = track.packet.size_bytes();
  r.tx_time = track.packet.tx_time;
  r.rx_time = rx_time;
  r.distance_m = t.distance_m;
  r.rss_dbm = t.rss_dbm;
  r.snr_db = t.snr_db;
  r.hops = rx_time ? 1 : -1;
  if (!rx_time) {
    r.loss = loss == LossReason::None ? LossReason::Unknown : loss;
    r.lost_at = lost_at;
  }
  out_records_.push_back(r);
  --track.open;
}

void WifiModel::lose_packet(uint64_t packet_id, LossReason reason, MavId lost_at) {
  auto it = tracks_.find(packet_id);
  if (it == tracks_.end()) return;
  for (Target& t : it->second.targets)
    if (!t.done) emit_record(it->second, t, std::nullopt, reason, lost_at != 0 ? lost_at : t.dst);
  tracks_.erase(it);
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

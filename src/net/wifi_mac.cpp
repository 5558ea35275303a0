// DCF of the built-in 802.11b model (after ns-3.37 ChannelAccessManager / Txop / FrameExchangeManager, AdhocWifiMac):
// - medium busy = transmitting, synchronised to a frame, NAV, total energy >= CCA-ED, or one signal >= CCA sensitivity;
// - access when the medium has been idle for DIFS (EIFS after a failed reception) plus the remaining backoff slots;
//   slots count only while idle and freeze when it turns busy; a frame arriving at an empty, idle MAC whose backoff
//   is zero goes after DIFS without backoff; after every exchange a new backoff is drawn (post-backoff);
// - broadcast: no ACK, no retry. Unicast: ACK after SIFS (at the data rate, as ns-3.37 does for 802.11b); ACK timeout = SIFS + slot + PHY header
//   after the data (extended while a frame whose header decoded is still arriving); CW doubles per failure up to
//   cw_max; dropped after retry_limit transmissions;
// - queue: FIFO of queue_limit packets (newest dropped when full), packets older than queue_max_delay are dropped
//   when they reach the head; a frame being retried is not expired.
#include <algorithm>

#include "skyweave/core/assert.hpp"
#include "wifi_model_impl.hpp"

namespace skyweave::net::detail {

void WifiModel::medium_changed(NodeIndex n) {
  Node& node = nodes_[n];
  const bool busy = is_busy(node);
  if (busy == node.busy) return;
  if (busy) {
    update_backoff(node);  // count the idle slots before the medium turned busy
    node.busy = true;
    node.access_gen++;     // a pending access is void
  } else {
    node.busy = false;
    node.idle_since = now_;
    schedule_access(n);
  }
}

SimTime WifiModel::access_grant(const Node& node) const { return std::max(node.idle_since + kDifs, node.eifs_grant); }

void WifiModel::update_backoff(Node& node) {
  if (node.busy || node.slots == 0) return;
  const SimTime start = std::max(node.backoff_start, access_grant(node));
  if (start > now_) return;
  const uint32_t elapsed = static_cast<uint32_t>(std::min<int64_t>((now_ - start) / kSlot, node.slots));
  node.slots -= elapsed;
  node.backoff_start = start + kSlot * elapsed;
}

void WifiModel::generate_backoff(Node& node) {
  node.slots = static_cast<uint32_t>(node.backoff_rng.below(node.cw + 1ULL));
  node.backoff_start = now_;
}

void WifiModel::schedule_access(NodeIndex n) {
  Node& node = nodes_[n];
  if (node.mac != MacState::Contending || node.busy) return;
  node.access_gen++;
  const SimTime start = std::max(node.backoff_start, access_grant(node));
  const SimTime at = std::max(now_, start + kSlot * node.slots);
  push(at, EventKind::Access, n, node.access_gen);
}

void WifiModel::mac_enqueue(NodeIndex n, uint64_t packet_id) {
  Node& node = nodes_[n];
  auto it = tracks_.find(packet_id);
  if (it == tracks_.end()) return;
  purge_expired(n);
  if (node.queue.size() + (node.current ? 1 : 0) >= config_.queue_limit_packets) {
    lose_packet(packet_id, LossReason::QueueOverflow, node.id);  // WifiMacQueue drop-newest
    return;
  }
  const bool had_frames = node.current.has_value() || !node.queue.empty();
  node.queue.push_back(Queued{packet_id, it->second.packet.dst, it->second.packet.size_bytes(), now_});
  if (!had_frames) {
    // DCF immediate access (ns-3 NeedBackoffUponAccess): idle medium and no backoff left -> go after DIFS
    update_backoff(node);
    if (node.slots == 0) {
      if (!node.busy)
        node.backoff_start = now_ + kDifs;
      else
        generate_backoff(node);
    }
  }
  if (node.mac == MacState::Idle) {
    node.mac = MacState::Contending;
    schedule_access(n);
  }
}

void WifiModel::purge_expired(NodeIndex n) {
  Node& node = nodes_[n];
  while (!node.queue.empty() && now_ > node.queue.front().enqueued + config_.queue_max_delay) {
    const uint64_t id = node.queue.front().packet_id;
    node.queue.pop_front();
    lose_packet(id, LossReason::QueueTimeout, node.id);
  }
}

void WifiModel::on_access(NodeIndex n, uint64_t gen) {
  Node& node = nodes_[n];
  if (gen != node.access_gen || node.mac != MacState::Contending || node.busy) return;
  node.slots = 0;
  if (!node.current) {
    purge_expired(n);
    if (node.queue.empty()) {
      node.mac = MacState::Idle;
      return;
    }
    node.current = node.queue.front();
    node.queue.pop_front();
  }
  const Queued& q = *node.current;
  Frame f;
  f.kind = FrameKind::Data;
  f.tx_node = n;
  f.dst = q.dst;
  f.packet_id = q.packet_id;
  f.rate = config_.rate;
  const size_t mpdu_bytes = mpdu_bytes_for_udp_payload(q.size_bytes + config_.header_bytes);
  f.duration = dsss_frame_duration(mpdu_bytes, config_.rate);
  f.nav = q.dst == kBroadcastId ? Duration() : kSifs + ack_duration(config_.rate, config_.ack_rate);
  node.mac = MacState::Transmitting;
  node.counters.data_tx_packets += 1;
  node.counters.data_tx_bytes += mpdu_bytes;  // whole MPDUs, as the ns-3 backend counts them
  start_tx(n, std::move(f));
}

void WifiModel::on_data_tx_end(NodeIndex n, const Frame& frame) {
  Node& node = nodes_[n];
  if (frame.dst == kBroadcastId) {
    exchange_finished(n);
    return;
  }
  node.mac = MacState::AwaitingAck;
  node.ack_deferred = false;
  node.ack_gen++;
  push(now_ + kSifs + kSlot + kDsssPhyHeader, EventKind::AckTimeout, n, node.ack_gen);
}

void WifiModel::on_ack_timeout(NodeIndex n, uint64_t gen) {
  Node& node = nodes_[n];
  if (gen != node.ack_gen || node.mac != MacState::AwaitingAck) return;
  if (node.rx && !node.rx->detecting && node.rx->header_ok) {
    node.ack_deferred = true;  // something is arriving; it may be the ACK
    return;
  }
  ack_failed(n);
}

void WifiModel::on_send_ack(NodeIndex n, uint64_t packet_id, NodeIndex to) {
  Node& node = nodes_[n];
  if (node.transmitting) return;
  Frame f;
  f.kind = FrameKind::Ack;
  f.tx_node = n;
  f.dst = nodes_[to].id;
  f.packet_id = packet_id;
  f.rate = ack_rate_for(config_.rate, config_.ack_rate);
  f.duration = dsss_frame_duration(kAckBytes, f.rate);
  start_tx(n, std::move(f));  // SIFS responses ignore CCA, as in 802.11
}

void WifiModel::on_frame_received(NodeIndex n, const Frame& frame, bool success, const Reception& r) {
  Node& node = nodes_[n];
  const bool our_ack = success && frame.kind == FrameKind::Ack && frame.dst == node.id && node.mac == MacState::AwaitingAck &&
                       node.current && node.current->packet_id == frame.packet_id;
  if (our_ack) {
    node.ack_gen++;
    node.ack_deferred = false;
    exchange_finished(n);
    return;
  }
  if (node.ack_deferred && node.mac == MacState::AwaitingAck) {
    node.ack_deferred = false;
    ack_failed(n);
  }
  if (!success || frame.kind != FrameKind::Data) return;
  if (frame.dst == kBroadcastId) {
    deliver(n, frame, r);
  } else if (frame.dst == node.id) {
    deliver(n, frame, r);  // duplicates (lost ACK) are acknowledged again but not delivered twice
    push(now_ + kSifs, EventKind::SendAck, n, frame.packet_id, frame.tx_node);
  }
}

void WifiModel::exchange_finished(NodeIndex n) {
  Node& node = nodes_[n];
  node.current.reset();
  node.cw = config_.cw_min;
  generate_backoff(node);
  node.mac = node.queue.empty() ? MacState::Idle : MacState::Contending;
  schedule_access(n);
}

void WifiModel::ack_failed(NodeIndex n) {
  Node& node = nodes_[n];
  SKYWEAVE_ASSERT(node.current.has_value(), "ACK failure without a frame in flight");
  node.current->failures++;
  if (node.current->failures >= config_.retry_limit) {
    lose_packet(node.current->packet_id, LossReason::RetryLimit, node.id);
    exchange_finished(n);
    return;
  }
  node.cw = std::min(2 * node.cw + 1, config_.cw_max);
  generate_backoff(node);
  node.mac = MacState::Contending;
  schedule_access(n);
}

}  // namespace skyweave::net::detail

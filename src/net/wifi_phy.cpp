// Channel and PHY of the built-in 802.11b model (after ns-3.37 YansWifiChannel / PhyEntity / InterferenceHelper):
// - a frame reaches every node whose RSS is >= RxSensitivity + 0.41 dB; weaker signals are ignored entirely;
// - an idle receiver runs a 4 us preamble-detection window on the first arriving signal (switching to a stronger
//   one arriving within it), then applies the threshold gate (RSS >= -82 dBm and SNR >= 4 dB, if enabled);
// - SINR is tracked chunk by chunk (every start/end of another signal opens a new chunk); the 48-bit PLCP header
//   [144, 192) us is checked at 1 Mb/s when it ends, the MPDU at the data rate when the frame ends;
// - a transmitting node receives nothing and starting a transmission aborts any reception.
#include <algorithm>
#include <cmath>

#include "skyweave/core/assert.hpp"
#include "skyweave/net/dsss_error_model.hpp"
#include "wifi_model_impl.hpp"

namespace skyweave::net::detail {
namespace {

// bits carried by `d` at `bps`, truncated as ns-3 does (integer arithmetic, no rounding surprises)
uint64_t bits_in(Duration d, uint64_t bps) {
  if (d.count_ns() <= 0) return 0;
  return static_cast<uint64_t>(d.count_ns()) * bps / 1000000000ULL;
}

Duration overlap(SimTime a0, SimTime a1, SimTime b0, SimTime b1) {
  const SimTime lo = std::max(a0, b0);
  const SimTime hi = std::min(a1, b1);
  return hi > lo ? hi - lo : Duration();
}

}  // namespace

double WifiModel::rss_at_dbm(double distance_m) const {
  if (config_.fixed_rss_dbm) return *config_.fixed_rss_dbm + config_.rx_gain_db;
  return config_.tx_power_dbm + config_.tx_gain_db + config_.rx_gain_db - path_loss_db(config_.propagation, distance_m);
}

WifiModel::Target* WifiModel::target_at(Track& track, const Node& tx, const Node& rx) {
  // broadcast targets are every other node in id order: try the rank first, search if nodes came later
  const bool broadcast = track.packet.dst == kBroadcastId;
  if (broadcast) {
    const size_t i = rx.rank - (rx.rank > tx.rank ? 1 : 0);
    if (i < track.targets.size() && track.targets[i].dst == rx.id) return &track.targets[i];
  }
  return find_target(track, rx.id);
}

void WifiModel::start_tx(NodeIndex n, Frame frame) {
  Node& tx = nodes_[n];
  SKYWEAVE_ASSERT(!tx.transmitting, "a node transmits one frame at a time");
  abort_rx(n);
  tx.transmitting = true;
  const uint64_t uid = next_frame_uid_++;
  Track* track = nullptr;
  if (frame.kind == FrameKind::Data) {
    auto it = tracks_.find(frame.packet_id);
    if (it != tracks_.end()) track = &it->second;
  }
  for (NodeIndex m = 0; m < nodes_.size(); ++m) {
    if (m == n) continue;
    const double d = (nodes_[m].state.position_ned_m - tx.state.position_ned_m).norm();
    const double rss = rss_at_dbm(d);
    if (track)
      if (Target* t = target_at(*track, tx, nodes_[m]); t && !t->done) t->rss_dbm = rss;
    if (rss < drop_below_dbm_) continue;  // too weak to process: not even interference (YansWifiChannel)
    const SimTime arrive = now_ + propagation_delay(d);
    push(arrive, EventKind::SignalStart, m, uid, frame.plans.size());
    // the end goes into the queue when the signal starts (a smaller heap); its sequence number is taken now,
    // so events run in exactly the order they would have with an immediate push
    frame.plans.push_back(SignalPlan{m, dbm_to_w(rss), rss, arrive + frame.duration, next_seq_++});
    frame.open_signals++;
  }
  push(now_ + frame.duration, EventKind::TxEnd, n, uid);
  frames_.emplace(uid, std::move(frame));
  medium_changed(n);
}

void WifiModel::on_tx_end(NodeIndex n, uint64_t uid) {
  Node& tx = nodes_[n];
  tx.transmitting = false;
  Frame& frame = frames_.at(uid);
  frame.tx_done = true;
  medium_changed(n);
  if (frame.kind == FrameKind::Data) on_data_tx_end(n, frame);
  release_signal(uid);
}

void WifiModel::on_signal_start(NodeIndex n, uint64_t uid, size_t plan) {
  Node& node = nodes_[n];
  const Frame& frame = frames_.at(uid);
  const SignalPlan& p = frame.plans.at(plan);
  events_.push(Event{p.end, p.end_seq, EventKind::SignalEnd, n, uid, 0});
  close_chunk(node);
  node.signals.push_back(Signal{uid, p.power_w});
  refresh_energy(node);
  // a signal clearly below the gate's minimum RSSI would fail detection whatever else arrives, and a stronger
  // preamble replaces it within the window anyway: skip its detection (saves an event per far receiver)
  const bool detectable = !config_.preamble_detection || p.power_w >= undetectable_below_w_;
  if (!node.transmitting && detectable) {
    // an idle PHY starts detecting; during detection a stronger preamble takes over (ns-3 "packet switch")
    if (!node.rx || (node.rx->detecting && p.power_w > node.rx->power_w)) begin_detection(n, uid, frame, p.power_w, p.rss_dbm);
  }
  medium_changed(n);
}

void WifiModel::on_signal_end(NodeIndex n, uint64_t uid) {
  Node& node = nodes_[n];
  close_chunk(node);
  auto it = std::find_if(node.signals.begin(), node.signals.end(), [uid](const Signal& s) { return s.frame_uid == uid; });
  SKYWEAVE_ASSERT(it != node.signals.end(), "signal end without start");
  node.signals.erase(it);
  refresh_energy(node);

  const Frame& frame = frames_.at(uid);
  if (node.rx && node.rx->frame_uid == uid) {
    Reception r = *node.rx;
    node.rx.reset();
    if (!r.detecting && r.header_ok) {
      // the MPDU: success with the product of its chunk success probabilities
      const bool ok = node.rx_rng.uniform() < std::exp(r.log_payload);
      if (ok) {
        node.eifs_grant = SimTime();
        // a decoded unicast for someone else sets the NAV over its ACK
        if (frame.kind == FrameKind::Data && frame.dst != kBroadcastId && frame.dst != node.id && frame.nav > Duration()) {
          const SimTime nav_end = now_ + frame.nav;
          if (nav_end > node.nav_end) {
            node.nav_end = nav_end;
            push(nav_end, EventKind::NavEnd, n);
          }
        }
      } else {
        node.eifs_grant = now_ + eifs_minus_difs() + kDifs;
      }
      medium_changed(n);
      on_frame_received(n, frame, ok, r);
    } else {
      medium_changed(n);
    }
    if (frame.kind == FrameKind::Data && frame.dst == kBroadcastId && !r.detecting) {
      // remember why a broadcast was lost at this receiver
      if (auto t = tracks_.find(frame.packet_id); t != tracks_.end())
        if (Target* tg = find_target(t->second, node.id); tg && !tg->done && std::isfinite(r.min_sinr)) tg->snr_db = ratio_to_db(r.min_sinr);
    }
  } else {
    medium_changed(n);
  }
  frames_.at(uid).open_signals--;
  release_signal(uid);
}

void WifiModel::begin_detection(NodeIndex n, uint64_t uid, const Frame& frame, double power_w, double rss_dbm) {
  Node& node = nodes_[n];
  Reception r;
  r.frame_uid = uid;
  r.gen = ++node.rx_gen;
  r.power_w = power_w;
  r.rss_dbm = rss_dbm;
  r.start = now_;
  r.end = now_ + frame.duration;
  r.rate = frame.rate;
  node.rx = r;
  push(now_ + kPreambleDetection, EventKind::DetectEnd, n, r.gen);
}

void WifiModel::on_detect_end(NodeIndex n, uint64_t gen) {
  Node& node = nodes_[n];
  if (!node.rx || node.rx->gen != gen || !node.rx->detecting) return;
  Reception& r = *node.rx;
  const double snr = r.power_w / (noise_w_ + std::max(0.0, node.energy_w - r.power_w));
  const bool detected = !config_.preamble_detection ||
                        (w_to_dbm(r.power_w) >= config_.preamble_min_rssi_dbm && ratio_to_db(snr) >= config_.preamble_snr_threshold_db);
  if (!detected) {
    node.rx.reset();
    return;
  }
  r.detecting = false;
  r.last_change = now_;
  refresh_energy(node);  // sets the interference seen by this reception
  push(r.start + kDsssPhyHeader, EventKind::HeaderEnd, n, gen);
  medium_changed(n);
}

void WifiModel::on_header_end(NodeIndex n, uint64_t gen) {
  Node& node = nodes_[n];
  if (!node.rx || node.rx->gen != gen || node.rx->detecting) return;
  close_chunk(node);
  if (node.rx_rng.uniform() < std::exp(node.rx->log_header)) {
    node.rx->header_ok = true;
    return;
  }
  // PLCP header lost: the PHY gives up on this frame (it stays energy for CCA and interference)
  node.rx.reset();
  medium_changed(n);
}

void WifiModel::abort_rx(NodeIndex n) {
  Node& node = nodes_[n];
  if (!node.rx) return;
  node.rx.reset();
  if (node.ack_deferred) {
    // the reception an ACK timeout was waiting for is gone: let the timeout decide now
    node.ack_deferred = false;
    push(now_, EventKind::AckTimeout, n, node.ack_gen);
  }
}

void WifiModel::close_chunk(Node& node) {
  if (!node.rx || node.rx->detecting) return;
  Reception& r = *node.rx;
  if (now_ <= r.last_change) return;
  const double sinr = r.power_w / (noise_w_ + r.interference_w);
  const Duration header = overlap(r.last_change, now_, r.start + kDsssPreamble, r.start + kDsssPhyHeader);
  if (header > Duration()) r.log_header += dsss_chunk_log_success(sinr, bits_in(header, rate_bps(DsssRate::k1Mbps)), DsssRate::k1Mbps);
  const Duration payload = overlap(r.last_change, now_, r.start + kDsssPhyHeader, r.end);
  if (payload > Duration()) {
    r.log_payload += dsss_chunk_log_success(sinr, bits_in(payload, rate_bps(r.rate)), r.rate);
    r.min_sinr = std::min(r.min_sinr, sinr);
  }
  r.last_change = now_;
}

void WifiModel::refresh_energy(Node& node) {
  // re-sum in arrival order (no running +/- drift); receptions see everything but their own frame
  double total = 0.0, strongest = 0.0, others = 0.0;
  for (const Signal& s : node.signals) {
    total += s.power_w;
    strongest = std::max(strongest, s.power_w);
    if (!node.rx || s.frame_uid != node.rx->frame_uid) others += s.power_w;
  }
  node.energy_w = total;
  node.max_signal_w = strongest;
  if (node.rx && !node.rx->detecting) node.rx->interference_w = others;
}

void WifiModel::release_signal(uint64_t uid) {
  auto it = frames_.find(uid);
  if (it == frames_.end()) return;
  Frame& frame = it->second;
  if (!frame.tx_done || frame.open_signals > 0) return;
  // every receiver has had its chance: unresolved broadcast targets are lost
  if (frame.kind == FrameKind::Data && frame.dst == kBroadcastId) lose_packet(frame.packet_id, LossReason::NotReceived, 0);
  frames_.erase(it);
}

bool WifiModel::is_busy(const Node& node) const {
  return node.transmitting || (node.rx && !node.rx->detecting) || node.nav_end > now_ || node.energy_w >= cca_ed_w_ ||
         node.max_signal_w >= cca_sensitivity_w_;
}

}  // namespace skyweave::net::detail

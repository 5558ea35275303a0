#include "packet_ledger.hpp"

#include <algorithm>

namespace skyweave::net_ns3 {

using net::LossReason;
using net::PacketRecord;

void PacketLedger::open(const net::Packet& packet, std::map<MavId, double> receivers) {
  Pending pending{packet, {}};
  for (const auto& [dst, distance_m] : receivers) pending.dsts[dst].distance_m = distance_m;
  const bool broadcast = packet.dst == kBroadcastId;
  if (!broadcast && pending.dsts.empty()) {
    pending.dsts[packet.dst] = {NAN, LossReason::NoSuchNode, packet.src};
  } else if (!broadcast && packet.dst == packet.src) {
    pending.dsts[packet.dst].loss = LossReason::NoSuchNode;  // to itself: never on the air; final at timeout
    pending.dsts[packet.dst].lost_at = packet.src;
  }
  if (pending.dsts.empty()) return;
  if (pending_.emplace(packet.id, std::move(pending)).second) by_tx_time_.emplace(packet.tx_time.count_ns(), packet.id);
}

void PacketLedger::erase(std::map<uint64_t, Pending>::iterator it) {
  by_tx_time_.erase({it->second.packet.tx_time.count_ns(), it->first});
  pending_.erase(it);
}

void PacketLedger::arrive(uint64_t id, MavId src, size_t payload_bytes, MavId dst, SimTime at, const ArrivalInfo& info) {
  auto it = pending_.find(id);
  if (it == pending_.end()) return;  // already final (timed out), a duplicate or not ours
  Pending& p = it->second;
  if (p.packet.src != src || p.packet.size_bytes() != payload_bytes) return;
  auto d = p.dsts.find(dst);
  if (d == p.dsts.end()) return;  // not an intended receiver, or already delivered there

  net::Delivery del;
  del.packet_id = p.packet.id;
  del.src = p.packet.src;
  del.dst = dst;
  del.payload = p.packet.payload;
  del.tx_time = p.packet.tx_time;
  del.rx_time = at;
  del.rss_dbm = info.rss_dbm;
  del.snr_db = info.snr_db;
  del.hops = info.hops;
  deliveries_.push_back(del);

  PacketRecord rec = record_of(p, dst, d->second.distance_m);
  rec.rx_time = at;
  rec.rss_dbm = info.rss_dbm;
  rec.snr_db = info.snr_db;
  rec.hops = info.hops;
  records_.push_back(rec);

  p.dsts.erase(d);
  if (p.dsts.empty()) erase(it);
}

void PacketLedger::note_loss(uint64_t id, MavId src, LossReason why, MavId at) {
  auto it = pending_.find(id);
  if (it == pending_.end() || it->second.packet.src != src) return;
  for (auto& [dst, t] : it->second.dsts) {
    t.loss = why;
    t.lost_at = at != 0 ? at : src;
  }
}

void PacketLedger::expire(SimTime now, Duration timeout) {
  std::vector<uint64_t> due;
  const int64_t latest_ns = (now - timeout).count_ns();  // sent at or before this: due
  for (auto t = by_tx_time_.begin(); t != by_tx_time_.end() && t->first <= latest_ns; ++t) due.push_back(t->second);
  std::sort(due.begin(), due.end());  // records in packet id order
  for (uint64_t id : due) {
    auto it = pending_.find(id);
    // a broadcast sent long ago that no drop explains was simply not decoded; a unicast may be anywhere
    emit_lost(it->second, it->second.packet.dst == kBroadcastId ? LossReason::NotReceived : LossReason::Unknown);
    erase(it);
  }
}

void PacketLedger::finish() {
  for (const auto& [id, p] : pending_) emit_lost(p, LossReason::InFlight);
  pending_.clear();
  by_tx_time_.clear();
}

void PacketLedger::take(std::vector<net::Delivery>& deliveries, std::vector<PacketRecord>& records) {
  deliveries.insert(deliveries.end(), deliveries_.begin(), deliveries_.end());
  records.insert(records.end(), records_.begin(), records_.end());
  deliveries_.clear();
  records_.clear();
}

PacketRecord PacketLedger::record_of(const Pending& p, MavId dst, double distance_m) {
  PacketRecord r;
  r.packet_id = p.packet.id;
  r.src = p.packet.src;
  r.dst = dst;
  r.size_bytes = p.packet.size_bytes();
  r.tx_time = p.packet.tx_time;
  r.distance_m = distance_m;
  return r;
}

void PacketLedger::emit_lost(const Pending& p, LossReason unseen) {
  for (const auto& [dst, t] : p.dsts) {
    PacketRecord r = record_of(p, dst, t.distance_m);
    r.loss = t.loss;
    r.lost_at = t.lost_at;
    if (r.loss == LossReason::None) {
      r.loss = unseen;
      if (unseen == LossReason::NotReceived) r.lost_at = dst;
    }
    records_.push_back(r);
  }
}

}  // namespace skyweave::net_ns3

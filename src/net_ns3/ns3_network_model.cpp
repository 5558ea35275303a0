// Ns3NetworkModel: skyweave's NetworkModel on top of ns-3.37, driven in lock-step.
// - advance_to(t): Simulator::Stop(t - Now) + Run(); the default (non-real-time) simulator only.
// - submit(): the send is scheduled with the node's context and zero delay (plus the optional tx_jitter_s),
//   so it runs inside the next Run() at the current time and can never be delivered in the advance_to()
//   that ends at its own tx time. Sends of several MAVs in the same tick therefore start together and
//   collide, as 802.11 DCF transmits at once on a medium idle for DIFS.
// - Receptions are collected from the UDP sockets' RecvCallbacks during Run(). RSS/SNR come from the
//   receiving PHY's MonitorSnifferRx trace (the frame decoded at the same instant is the one delivered:
//   the PHY fires the trace just before handing the frame up synchronously); hops from the IP TTL
//   (SetIpRecvTtl); traffic counters from PhyTxBegin, classified by UDP port.
// - Loss reasons come from ns-3's drop traces (IPv4, ARP, queue disc, WifiMac) and from SendTo failing at the source,
//   matched to the packet by the wire header inside the dropped bytes; the last drop seen wins.
// ns-3 time (int64 ns, starting at 0) is used 1:1 as skyweave SimTime.
#include "skyweave/net_ns3/ns3_network_model.hpp"

#include <ns3/arp-cache.h>
#include <ns3/arp-l3-protocol.h>
#include <ns3/config.h>
#include <ns3/inet-socket-address.h>
#include <ns3/ipv4-address-generator.h>
#include <ns3/ipv4-interface.h>
#include <ns3/ipv4-l3-protocol.h>
#include <ns3/mac48-address.h>
#include <ns3/mobility-model.h>
#include <ns3/nstime.h>
#include <ns3/queue-disc.h>
#include <ns3/traffic-control-layer.h>
#include <ns3/rng-seed-manager.h>
#include <ns3/simulator.h>
#include <ns3/socket.h>
#include <ns3/udp-socket-factory.h>
#include <ns3/wifi-mac.h>
#include <ns3/wifi-mpdu.h>
#include <ns3/wifi-net-device.h>
#include <ns3/wifi-phy.h>

#include <algorithm>
#include <map>
#include <vector>

#include "frame_classifier.hpp"
#include "ns3_attributes.hpp"
#include "ns3_config.hpp"
#include "ns3_topology.hpp"
#include "skyweave/core/assert.hpp"
#include "wire_header.hpp"

namespace skyweave::net_ns3 {
namespace {

using net::Delivery;
using net::LossReason;
using net::NetworkModel;
using net::NodeState;
using net::Packet;
using net::PacketRecord;
using net::TrafficCounters;

// ns-3's Simulator, NodeList, attribute defaults and seed are process-global: one model at a time.
bool g_ns3_model_alive = false;

struct ProcessGuard {
  ProcessGuard() {
    SKYWEAVE_ASSERT(!g_ns3_model_alive, "only one ns-3 network model may exist per process at a time");
    g_ns3_model_alive = true;
    reset_ns3_globals();
  }
  ~ProcessGuard() {
    reset_ns3_globals();
    g_ns3_model_alive = false;
  }
  ProcessGuard(const ProcessGuard&) = delete;
  ProcessGuard& operator=(const ProcessGuard&) = delete;

  static void reset_ns3_globals() {
    ns3::Simulator::Destroy();
    ns3::Config::Reset();
    ns3::Ipv4AddressGenerator::Reset();  // else a second model in the process aborts on "address collision"
    ns3::Mac48Address::ResetAllocationIndex();
  }
};

// MRG32k3a seeds must be in [1, m2) with m2 = 4294944443.
uint32_t ns3_seed(const RngStreams& streams) {
  constexpr uint64_t kM2 = 4294944443ULL;
  return static_cast<uint32_t>(1 + streams.derive_seed("net/ns3") % (kM2 - 1));
}

// skyweave NED (north, east, down) -> ns-3 x = east, y = north, z = up.
ns3::Vector to_ns3(const Vec3& ned_m) { return ns3::Vector(ned_m.y(), ned_m.x(), -ned_m.z()); }

SimTime now() { return SimTime::from_ns(ns3::Simulator::Now().GetNanoSeconds()); }

class Ns3NetworkModel final : public NetworkModel {
 public:
  Ns3NetworkModel(const Settings& settings, const RngStreams& streams)
      : cfg_(parse_ns3_config(settings)), streams_(streams) {
    apply_ns3_attributes(cfg_, settings);  // before anything ns-3 is created
    ns3::RngSeedManager::SetSeed(ns3_seed(streams));
    ns3::RngSeedManager::SetRun(1);
    SKYWEAVE_ASSERT(ns3::Simulator::Now().IsZero(), "ns-3 clock must start at t = 0");
  }

  ~Ns3NetworkModel() override {
    // dispose of ns-3 (and its trace sinks that point at this object) before our members go
    ns3::Simulator::Destroy();
  }

  std::string name() const override { return "ns3"; }

  void add_node(MavId id, const NodeState& initial) override {
    SKYWEAVE_ASSERT(!built_, "add_node after the first tick");
    SKYWEAVE_ASSERT(id != kBroadcastId && index_of_.count(id) == 0, "bad or duplicate MAV id");
    index_of_[id] = ids_.size();
    ids_.push_back(id);
    pos_ned_.push_back(initial.position_ned_m);
  }

  void update_node(MavId id, const NodeState& state) override {
    ensure_built();
    const size_t i = index(id);
    pos_ned_[i] = state.position_ned_m;
    topo_.nodes.Get(static_cast<uint32_t>(i))->GetObject<ns3::MobilityModel>()->SetPosition(to_ns3(pos_ned_[i]));
  }

  void submit(const Packet& packet) override {
    ensure_built();
    const size_t src = index(packet.src);
    Pending pending{packet, {}};
    const bool broadcast = packet.dst == kBroadcastId;
    for (size_t i = 0; i < ids_.size(); ++i)
      if (broadcast ? i != src : ids_[i] == packet.dst) pending.dsts[ids_[i]].distance_m = (pos_ned_[i] - pos_ned_[src]).norm();
    if (!broadcast && pending.dsts.empty()) {  // no such MAV: recorded lost
      pending.dsts[packet.dst] = {NAN, LossReason::NoSuchNode, packet.src};
    } else if (!broadcast && packet.dst == packet.src) {
      pending.dsts[packet.dst].loss = LossReason::NoSuchNode;  // to itself: never on the air; kept until timeout
      pending.dsts[packet.dst].lost_at = packet.src;
    }
    if (!pending.dsts.empty()) pending_.emplace(packet.id, std::move(pending));

    // UDP payload = skyweave wire header + application bytes
    std::vector<uint8_t> bytes(kWireHeaderBytes + packet.size_bytes());
    encode_wire_header({packet.src, packet.id, packet.tx_time}, bytes.data());
    if (packet.size_bytes() > 0)
      std::copy(packet.payload->begin(), packet.payload->end(), bytes.begin() + kWireHeaderBytes);
    ns3::Ptr<ns3::Packet> p = ns3::Create<ns3::Packet>(bytes.data(), static_cast<uint32_t>(bytes.size()));
    const ns3::Ipv4Address to = broadcast ? ns3::Ipv4Address::GetBroadcast() : address_of(packet.dst);

    // negative delays are not trapped by Debian's ns-3 (asserts off): clamp to now
    int64_t delay_ns = std::max<int64_t>(0, (packet.tx_time - now()).count_ns());
    if (cfg_.tx_jitter_s > 0)
      delay_ns += static_cast<int64_t>(streams_.derive("net/ns3/jitter", packet.id).uniform() * cfg_.tx_jitter_s * 1e9);
    ns3::Ptr<ns3::Socket> socket = sockets_[src];
    const uint64_t id = packet.id;
    const MavId from = packet.src;
    ns3::Simulator::ScheduleWithContext(topo_.nodes.Get(static_cast<uint32_t>(src))->GetId(), ns3::NanoSeconds(delay_ns),
                                        [this, socket, p, to, id, from]() {
                                          // UdpSocketImpl asks the routing protocol itself and fails silently
                                          if (socket->SendTo(p, 0, ns3::InetSocketAddress(to, kDataPort)) < 0)
                                            note_loss(id, from, socket->GetErrno() == ns3::Socket::ERROR_NOROUTETOHOST
                                                                    ? LossReason::NoRoute
                                                                    : LossReason::Unknown);
                                        });
  }

  void advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) override {
    ensure_built();
    const SimTime t0 = now();
    SKYWEAVE_ASSERT(until >= t0, "advance_to into the past");
    ns3::Simulator::Stop(ns3::NanoSeconds((until - t0).count_ns()));
    ns3::Simulator::Run();
    SKYWEAVE_ASSERT(now() == until, "ns-3 did not stop at the step boundary");

    deliveries.insert(deliveries.end(), new_deliveries_.begin(), new_deliveries_.end());
    records.insert(records.end(), new_records_.begin(), new_records_.end());
    new_deliveries_.clear();
    new_records_.clear();
    expire(until, records);
  }

  void finish(SimTime /*end*/, std::vector<PacketRecord>& records) override {
    for (const auto& [id, p] : pending_) emit_lost(p, LossReason::InFlight, records);
    pending_.clear();
  }

  std::optional<TrafficCounters> counters(MavId id) const override {
    auto it = index_of_.find(id);
    if (it == index_of_.end() || !built_ || counters_.empty()) return std::nullopt;
    return counters_[it->second];
  }

 private:
  struct Target {
    double distance_m = NAN;  // 3-D distance at send time
    LossReason loss = LossReason::None;  // the last drop seen on its way, if any
    MavId lost_at = 0;
  };
  struct Pending {
    Packet packet;
    std::map<MavId, Target> dsts;  // intended receivers still waiting
  };
  struct LastRx {
    int64_t at_ns = -1;
    double signal_dbm = NAN;
    double noise_dbm = NAN;
  };

  size_t index(MavId id) const {
    auto it = index_of_.find(id);
    SKYWEAVE_ASSERT(it != index_of_.end(), "unknown MAV id");
    return it->second;
  }

  void ensure_built() {
    if (built_) return;
    built_ = true;
    if (ids_.empty()) return;
    topo_ = build_topology(cfg_, ids_);
    counters_.assign(ids_.size(), {});
    last_rx_.assign(ids_.size(), {});
    for (uint32_t i = 0; i < topo_.nodes.GetN(); ++i) {
      topo_.nodes.Get(i)->GetObject<ns3::MobilityModel>()->SetPosition(to_ns3(pos_ned_[i]));
      sockets_.push_back(open_socket(i));
      connect_phy_traces(i);
      connect_drop_traces(i);
    }
  }

  ns3::Ptr<ns3::Socket> open_socket(uint32_t i) {
    auto s = ns3::Socket::CreateSocket(topo_.nodes.Get(i), ns3::UdpSocketFactory::GetTypeId());
    s->Bind(ns3::InetSocketAddress(ns3::Ipv4Address::GetAny(), kDataPort));
    s->SetAllowBroadcast(true);
    s->SetIpRecvTtl(true);
    s->SetRecvCallback(
        ns3::Callback<void, ns3::Ptr<ns3::Socket>>([this, i](ns3::Ptr<ns3::Socket> sock) { on_socket_rx(i, sock); }));
    return s;
  }

  void connect_phy_traces(uint32_t i) {
    ns3::Ptr<ns3::WifiPhy> phy = ns3::DynamicCast<ns3::WifiNetDevice>(topo_.devices.Get(i))->GetPhy();
    phy->TraceConnectWithoutContext(
        "MonitorSnifferRx",
        ns3::Callback<void, ns3::Ptr<const ns3::Packet>, uint16_t, ns3::WifiTxVector, ns3::MpduInfo,
                      ns3::SignalNoiseDbm, uint16_t>([this, i](ns3::Ptr<const ns3::Packet>, uint16_t, ns3::WifiTxVector,
                                                               ns3::MpduInfo, ns3::SignalNoiseDbm sn, uint16_t) {
          last_rx_[i] = {ns3::Simulator::Now().GetNanoSeconds(), sn.signal, sn.noise};
        }));
    phy->TraceConnectWithoutContext("PhyTxBegin",
                                    ns3::Callback<void, ns3::Ptr<const ns3::Packet>, double>(
                                        [this, i](ns3::Ptr<const ns3::Packet> mpdu, double) { count_tx(i, mpdu); }));
  }

  // Every place ns-3 drops a packet silently for the application, traced back to the skyweave packet.
  void connect_drop_traces(uint32_t i) {
    const MavId at = ids_[i];
    ns3::Ptr<ns3::Node> node = topo_.nodes.Get(i);
    auto ip_drop = [this, at](const ns3::Ipv4Header& ip, ns3::Ptr<const ns3::Packet> p,
                              ns3::Ipv4L3Protocol::DropReason why, ns3::Ptr<ns3::Ipv4>, uint32_t) {
      if (ip.GetProtocol() != 17 || ip.GetFragmentOffset() != 0) return;
      note_drop(data_header_of(p, Layer::IpOrUdp), at, ip_loss(why));
    };
    ns3::Ptr<ns3::Ipv4L3Protocol> ipv4 = node->GetObject<ns3::Ipv4L3Protocol>();
    ipv4->TraceConnectWithoutContext(
        "Drop", ns3::Callback<void, const ns3::Ipv4Header&, ns3::Ptr<const ns3::Packet>, ns3::Ipv4L3Protocol::DropReason,
                              ns3::Ptr<ns3::Ipv4>, uint32_t>(ip_drop));
    auto arp_drop = [this, at](ns3::Ptr<const ns3::Packet> p) {
      note_drop(data_header_of(p, Layer::IpOrUdp), at, LossReason::ArpFailed);
    };
    // ArpL3Protocol drops when the entry is dead or its pending queue full; ArpCache when a request times out
    node->GetObject<ns3::ArpL3Protocol>()->TraceConnectWithoutContext(
        "Drop", ns3::Callback<void, ns3::Ptr<const ns3::Packet>>(arp_drop));
    for (uint32_t k = 0; k < ipv4->GetNInterfaces(); ++k)
      if (ns3::Ptr<ns3::ArpCache> cache = ipv4->GetInterface(k)->GetArpCache())
        cache->TraceConnectWithoutContext("Drop", ns3::Callback<void, ns3::Ptr<const ns3::Packet>>(arp_drop));
    // Ipv4AddressHelper puts ns-3's default queue disc (FqCoDel) above the MAC queue: it holds what the full
    // MAC queue refuses, drops when full (before enqueue) and when packets waited too long (CoDel, after dequeue)
    if (auto tc = node->GetObject<ns3::TrafficControlLayer>())
      if (auto qdisc = tc->GetRootQueueDiscOnDevice(topo_.devices.Get(i))) {
        auto qdisc_drop = [this, at](LossReason why) {
          return ns3::Callback<void, ns3::Ptr<const ns3::QueueDiscItem>, const char*>(
              [this, at, why](ns3::Ptr<const ns3::QueueDiscItem> item, const char*) {
                note_drop(data_header_of(item->GetPacket(), Layer::IpOrUdp), at, why);
              });
        };
        qdisc->TraceConnectWithoutContext("DropBeforeEnqueue", qdisc_drop(LossReason::QueueOverflow));
        qdisc->TraceConnectWithoutContext("DropAfterDequeue", qdisc_drop(LossReason::QueueTimeout));
      }
    ns3::Ptr<ns3::WifiMac> mac = ns3::DynamicCast<ns3::WifiNetDevice>(topo_.devices.Get(i))->GetMac();
    mac->TraceConnectWithoutContext(
        "DroppedMpdu", ns3::Callback<void, ns3::WifiMacDropReason, ns3::Ptr<const ns3::WifiMpdu>>(
                           [this, at](ns3::WifiMacDropReason why, ns3::Ptr<const ns3::WifiMpdu> mpdu) {
                             note_drop(data_header_of(mpdu->GetPacket(), Layer::Msdu), at, mac_loss(why));
                           }));
  }

  static LossReason ip_loss(ns3::Ipv4L3Protocol::DropReason why) {
    switch (why) {
      case ns3::Ipv4L3Protocol::DROP_TTL_EXPIRED: return LossReason::TtlExpired;
      // AODV reports its buffer's drops (full, expired, discovery failed) as route errors
      case ns3::Ipv4L3Protocol::DROP_NO_ROUTE:
      case ns3::Ipv4L3Protocol::DROP_ROUTE_ERROR: return LossReason::NoRoute;
      default: return LossReason::Unknown;
    }
  }

  static LossReason mac_loss(ns3::WifiMacDropReason why) {
    switch (why) {
      case ns3::WIFI_MAC_DROP_FAILED_ENQUEUE: return LossReason::QueueOverflow;
      case ns3::WIFI_MAC_DROP_EXPIRED_LIFETIME: return LossReason::QueueTimeout;
      case ns3::WIFI_MAC_DROP_REACHED_RETRY_LIMIT: return LossReason::RetryLimit;
      default: return LossReason::Unknown;
    }
  }

  void note_drop(const std::optional<WireHeader>& h, MavId at, LossReason why) {
    if (h) note_loss(h->packet_id, h->src, why, at);
  }

  // A drop of a unicast packet is its fate at its one receiver; broadcasts are dropped per receiver by the
  // PHY (recorded as not received), so a drop before the air counts for every receiver still waiting.
  void note_loss(uint64_t packet_id, MavId src, LossReason why, MavId at = 0) {
    auto it = pending_.find(packet_id);
    if (it == pending_.end() || it->second.packet.src != src) return;
    for (auto& [dst, t] : it->second.dsts) {
      t.loss = why;
      t.lost_at = at != 0 ? at : src;
    }
  }

  void count_tx(uint32_t i, ns3::Ptr<const ns3::Packet> mpdu) {
    TrafficCounters& c = counters_[i];
    switch (classify_mpdu(mpdu)) {
      case FrameKind::Data:
        c.data_tx_bytes += mpdu->GetSize();
        ++c.data_tx_packets;
        break;
      case FrameKind::Routing:
        c.routing_tx_bytes += mpdu->GetSize();
        ++c.routing_tx_packets;
        break;
      case FrameKind::Other: break;
    }
  }

  void on_socket_rx(uint32_t i, ns3::Ptr<ns3::Socket> socket) {
    ns3::Address from;
    while (ns3::Ptr<ns3::Packet> p = socket->RecvFrom(from)) {
      int hops = -1;
      ns3::SocketIpTtlTag ttl;
      if (p->RemovePacketTag(ttl)) hops = static_cast<int>(topo_.default_ttl) - static_cast<int>(ttl.GetTtl()) + 1;
      if (p->GetSize() < kWireHeaderBytes) continue;
      uint8_t head[kWireHeaderBytes];
      p->CopyData(head, kWireHeaderBytes);
      if (auto h = decode_wire_header(head, kWireHeaderBytes)) on_arrival(i, *h, p->GetSize() - kWireHeaderBytes, hops);
    }
  }

  // One packet arrived at node i's socket: deliver it once per intended receiver, and finalise its record.
  void on_arrival(uint32_t i, const WireHeader& h, size_t payload_bytes, int hops) {
    auto it = pending_.find(h.packet_id);
    if (it == pending_.end()) return;  // already final (timed out), a duplicate or not ours
    Pending& p = it->second;
    if (p.packet.src != h.src || p.packet.size_bytes() != payload_bytes) return;
    auto d = p.dsts.find(ids_[i]);
    if (d == p.dsts.end()) return;  // not an intended receiver, or already delivered there

    Delivery del;
    del.packet_id = p.packet.id;
    del.src = p.packet.src;
    del.dst = ids_[i];
    del.payload = p.packet.payload;
    del.tx_time = p.packet.tx_time;
    del.rx_time = now();
    if (last_rx_[i].at_ns == del.rx_time.count_ns()) {
      del.rss_dbm = last_rx_[i].signal_dbm;
      del.snr_db = last_rx_[i].signal_dbm - last_rx_[i].noise_dbm;
    }
    del.hops = hops;
    new_deliveries_.push_back(del);

    PacketRecord rec = record_of(p, ids_[i], d->second.distance_m);
    rec.rx_time = del.rx_time;
    rec.rss_dbm = del.rss_dbm;
    rec.snr_db = del.snr_db;
    rec.hops = del.hops;
    new_records_.push_back(rec);

    p.dsts.erase(d);
    if (p.dsts.empty()) pending_.erase(it);
  }

  static PacketRecord record_of(const Pending& p, MavId dst, double distance_m) {
    PacketRecord r;
    r.packet_id = p.packet.id;
    r.src = p.packet.src;
    r.dst = dst;
    r.size_bytes = p.packet.size_bytes();
    r.tx_time = p.packet.tx_time;
    r.distance_m = distance_m;
    return r;
  }

  // `unseen`: the reason for receivers no drop trace accounted for
  static void emit_lost(const Pending& p, LossReason unseen, std::vector<PacketRecord>& records) {
    for (const auto& [dst, t] : p.dsts) {
      PacketRecord r = record_of(p, dst, t.distance_m);
      r.loss = t.loss;
      r.lost_at = t.lost_at;
      if (r.loss == LossReason::None) {
        r.loss = unseen;
        if (unseen == LossReason::NotReceived) r.lost_at = dst;
      }
      records.push_back(r);
    }
  }

  // packets older than the loss timeout become final as lost, in packet id then dst order
  void expire(SimTime until, std::vector<PacketRecord>& records) {
    const Duration timeout = Duration::from_seconds(cfg_.loss_timeout_s);
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->second.packet.tx_time + timeout <= until) {
        // a broadcast sent long ago that no drop explains was simply not decoded; a unicast may be anywhere
        emit_lost(it->second, it->second.packet.dst == kBroadcastId ? LossReason::NotReceived : LossReason::Unknown,
                  records);
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
  }

  ProcessGuard guard_;  // first member: resets ns-3's globals after everything below is gone
  Ns3Config cfg_;
  RngStreams streams_;
  bool built_ = false;
  std::vector<MavId> ids_;  // node index -> MAV id (add order)
  std::map<MavId, size_t> index_of_;
  std::vector<Vec3> pos_ned_;
  Ns3Topology topo_;
  std::vector<ns3::Ptr<ns3::Socket>> sockets_;
  std::vector<TrafficCounters> counters_;
  std::vector<LastRx> last_rx_;
  std::map<uint64_t, Pending> pending_;  // by packet id
  std::vector<Delivery> new_deliveries_;
  std::vector<PacketRecord> new_records_;
};

}  // namespace

std::unique_ptr<NetworkModel> make_ns3_network_model(const Settings& settings, const RngStreams& streams) {
  return std::make_unique<Ns3NetworkModel>(settings, streams);
}

}  // namespace skyweave::net_ns3

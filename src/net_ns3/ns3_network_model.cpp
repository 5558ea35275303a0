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
// ns-3 time (int64 ns, starting at 0) is used 1:1 as skyweave SimTime.
#include "skyweave/net_ns3/ns3_network_model.hpp"

#include <ns3/config.h>
#include <ns3/inet-socket-address.h>
#include <ns3/ipv4-address-generator.h>
#include <ns3/mac48-address.h>
#include <ns3/mobility-model.h>
#include <ns3/nstime.h>
#include <ns3/rng-seed-manager.h>
#include <ns3/simulator.h>
#include <ns3/socket.h>
#include <ns3/udp-socket-factory.h>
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
      if (broadcast ? i != src : ids_[i] == packet.dst) pending.dsts[ids_[i]] = (pos_ned_[i] - pos_ned_[src]).norm();
    if (!broadcast && pending.dsts.empty()) pending.dsts[packet.dst] = NAN;  // no such MAV: recorded lost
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
    ns3::Simulator::ScheduleWithContext(
        topo_.nodes.Get(static_cast<uint32_t>(src))->GetId(), ns3::NanoSeconds(delay_ns),
        [socket, p, to]() { socket->SendTo(p, 0, ns3::InetSocketAddress(to, kDataPort)); });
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
    for (const auto& [id, p] : pending_) emit_lost(p, records);
    pending_.clear();
  }

  std::optional<TrafficCounters> counters(MavId id) const override {
    auto it = index_of_.find(id);
    if (it == index_of_.end() || !built_ || counters_.empty()) return std::nullopt;
    return counters_[it->second];
  }

 private:
  struct Pending {
    Packet packet;
    std::map<MavId, double> dsts;  // intended receivers still waiting -> 3-D distance at send time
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

    PacketRecord rec = record_of(p, ids_[i], d->second);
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

  static void emit_lost(const Pending& p, std::vector<PacketRecord>& records) {
    for (const auto& [dst, distance_m] : p.dsts) records.push_back(record_of(p, dst, distance_m));
  }

  // packets older than the loss timeout become final as lost, in packet id then dst order
  void expire(SimTime until, std::vector<PacketRecord>& records) {
    const Duration timeout = Duration::from_seconds(cfg_.loss_timeout_s);
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->second.packet.tx_time + timeout <= until) {
        emit_lost(it->second, records);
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

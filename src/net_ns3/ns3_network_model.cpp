// Ns3WifiModel: skyweave's NetworkModel on ns-3.37's 802.11b / IPv4 / UDP stack, driven in lock-step
// (radio: wifi, the default; radio: 802.15.4 is lrwpan_network_model.cpp).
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
#include <ns3/inet-socket-address.h>
#include <ns3/ipv4-interface.h>
#include <ns3/ipv4-l3-protocol.h>
#include <ns3/mobility-model.h>
#include <ns3/nstime.h>
#include <ns3/queue-disc.h>
#include <ns3/traffic-control-layer.h>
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
#include "ns3_config.hpp"
#include "lrwpan_network_model.hpp"
#include "ns3_model_base.hpp"
#include "ns3_topology.hpp"
#include "packet_ledger.hpp"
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

class Ns3WifiModel final : public Ns3ModelBase {
 public:
  using Ns3ModelBase::Ns3ModelBase;

  ~Ns3WifiModel() override {
    // dispose of ns-3 (and its trace sinks that point at this object) before our members go
    ns3::Simulator::Destroy();
  }

  void submit(const Packet& packet) override {
    ensure_built();
    const size_t src = book_.index(packet.src);
    const bool broadcast = packet.dst == kBroadcastId;
    ledger_.open(packet, book_.receivers(packet));

    ns3::Ptr<ns3::Packet> p = wire_packet(packet);  // the UDP payload
    const ns3::Ipv4Address to = broadcast ? ns3::Ipv4Address::GetBroadcast() : address_of(packet.dst);

    ns3::Ptr<ns3::Socket> socket = sockets_[src];
    const uint64_t id = packet.id;
    const MavId from = packet.src;
    ns3::Simulator::ScheduleWithContext(topo_.nodes.Get(static_cast<uint32_t>(src))->GetId(), ns3::NanoSeconds(send_delay_ns(packet)),
                                        [this, socket, p, to, id, from]() {
                                          // UdpSocketImpl asks the routing protocol itself and fails silently
                                          if (socket->SendTo(p, 0, ns3::InetSocketAddress(to, kDataPort)) < 0)
                                            ledger_.note_loss(id, from,
                                                              socket->GetErrno() == ns3::Socket::ERROR_NOROUTETOHOST
                                                                  ? LossReason::NoRoute
                                                                  : LossReason::Unknown);
                                        });
  }

 private:
  struct LastRx {
    int64_t at_ns = -1;
    double signal_dbm = NAN;
    double noise_dbm = NAN;
  };

  void build() override {
    topo_ = build_topology(cfg_, book_.ids());
    last_rx_.assign(book_.size(), {});
    for (uint32_t i = 0; i < topo_.nodes.GetN(); ++i) {
      mobility_.push_back(topo_.nodes.Get(i)->GetObject<ns3::MobilityModel>());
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
    const MavId at = book_.id(i);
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
    if (h) ledger_.note_loss(h->packet_id, h->src, why, at);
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

  // One packet arrived at node i's socket; RSS/SNR of the frame the PHY decoded at this very instant.
  void on_arrival(uint32_t i, const WireHeader& h, size_t payload_bytes, int hops) {
    const SimTime at = Ns3Session::now();
    ArrivalInfo info;
    if (last_rx_[i].at_ns == at.count_ns()) {
      info.rss_dbm = last_rx_[i].signal_dbm;
      info.snr_db = last_rx_[i].signal_dbm - last_rx_[i].noise_dbm;
    }
    info.hops = hops;
    ledger_.arrive(h.packet_id, h.src, payload_bytes, book_.id(i), at, info);
  }

  Ns3Topology topo_;
  std::vector<ns3::Ptr<ns3::Socket>> sockets_;
  std::vector<LastRx> last_rx_;
};

}  // namespace

std::unique_ptr<NetworkModel> make_ns3_network_model(const Settings& settings, const RngStreams& streams,
                                                     const std::string& run_dir) {
  Ns3Config cfg = parse_ns3_config(settings);
  if (cfg.pcap && run_dir.empty()) settings.fail("pcap", "pcap: true needs a run folder to write the pcap files to");
  cfg.pcap_dir = run_dir;
  if (cfg.radio == Ns3Radio::LrWpan) return make_lrwpan_network_model(std::move(cfg), settings, streams);
  return std::make_unique<Ns3WifiModel>(std::move(cfg), settings, streams);
}

}  // namespace skyweave::net_ns3

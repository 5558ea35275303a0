#include "ns3_topology.hpp"

#include <ns3/aodv-helper.h>
#include <ns3/constant-position-mobility-model.h>
#include <ns3/dsdv-helper.h>
#include <ns3/dsdv-routing-protocol.h>
#include <ns3/internet-stack-helper.h>
#include <ns3/ipv4-address-helper.h>
#include <ns3/ipv4-l3-protocol.h>
#include <ns3/ipv4-list-routing-helper.h>
#include <ns3/ipv4-list-routing.h>
#include <ns3/ipv4-static-routing-helper.h>
#include <ns3/mobility-helper.h>
#include <ns3/neighbor-cache-helper.h>
#include <ns3/olsr-helper.h>
#include <ns3/propagation-delay-model.h>
#include <ns3/propagation-loss-model.h>
#include <ns3/string.h>
#include <ns3/uinteger.h>
#include <ns3/wifi-helper.h>
#include <ns3/yans-wifi-channel.h>
#include <ns3/yans-wifi-helper.h>

#include <string>

#include "skyweave/core/assert.hpp"

namespace skyweave::net_ns3 {
namespace {

// Build the channel ourselves (instead of YansWifiChannelHelper::Default(), which is the same LogDistance +
// ConstantSpeed pair) so the loss model is chosen by settings; attribute defaults (typed keys or
// `attributes.`) apply to it. Both models are always set: a YansWifiChannel built without YansWifiChannelHelper has
// neither, so it would have no loss and no delay.
ns3::Ptr<ns3::YansWifiChannel> make_channel(const Ns3Config& cfg) {
  ns3::Ptr<ns3::PropagationLossModel> loss;
  switch (cfg.propagation) {
    case Ns3Propagation::LogDistance: loss = ns3::CreateObject<ns3::LogDistancePropagationLossModel>(); break;
    case Ns3Propagation::Friis: loss = ns3::CreateObject<ns3::FriisPropagationLossModel>(); break;
    case Ns3Propagation::Fixed: loss = ns3::CreateObject<ns3::FixedRssLossModel>(); break;
  }
  auto channel = ns3::CreateObject<ns3::YansWifiChannel>();
  channel->SetPropagationLossModel(loss);
  channel->SetPropagationDelayModel(ns3::CreateObject<ns3::ConstantSpeedPropagationDelayModel>());
  return channel;
}

// PHY power, gains, thresholds come from attribute defaults (ns3_config.cpp) so they are set in one place.
ns3::YansWifiPhyHelper make_phy(const Ns3Config& cfg, ns3::Ptr<ns3::YansWifiChannel> channel) {
  ns3::YansWifiPhyHelper phy;  // default-constructed (YansWifiPhyHelper::Default() is gone since 3.33)
  phy.SetChannel(channel);
  if (!cfg.preamble_detection) phy.DisablePreambleDetectionModel();  // else ThresholdPreambleDetectionModel's -82 dBm gate
  phy.SetPcapDataLinkType(ns3::WifiPhyHelper::DLT_IEEE802_11_RADIO);
  return phy;
}

void install_internet(const Ns3Config& cfg, ns3::NodeContainer& nodes) {
  ns3::InternetStackHelper stack;
  ns3::Ipv4StaticRoutingHelper static_routing;
  ns3::Ipv4ListRoutingHelper list;
  list.Add(static_routing, 0);
  ns3::OlsrHelper olsr;
  ns3::AodvHelper aodv;
  ns3::DsdvHelper dsdv;
  switch (cfg.routing) {
    case Ns3Routing::None: break;
    case Ns3Routing::Olsr: list.Add(olsr, 10); break;
    case Ns3Routing::Aodv: list.Add(aodv, 10); break;
    case Ns3Routing::Dsdv: list.Add(dsdv, 10); break;
  }
  stack.SetRoutingHelper(list);
  stack.Install(nodes);
}

// Fixed stream blocks per subsystem (kPerNode streams per node each), so changing the routing protocol or
// enabling pcap never shifts the wifi draws; SKYWEAVE_ASSERT checks a block never overflows into the next.
void assign_streams(const Ns3Config& cfg, ns3::WifiHelper& wifi, ns3::NodeContainer& nodes,
                    ns3::NetDeviceContainer& devices, ns3::Ptr<ns3::YansWifiChannel> channel) {
  const int64_t n = static_cast<int64_t>(nodes.GetN());
  constexpr int64_t kPerNode = 16;
  const int64_t block = kPerNode * n;
  int64_t base = 0;
  auto check = [&](int64_t used) { SKYWEAVE_ASSERT(used <= block, "ns-3 stream block overflow"); };
  check(channel->AssignStreams(base));
  base += block;
  check(wifi.AssignStreams(devices, base));
  base += block;
  check(ns3::MobilityHelper().AssignStreams(nodes, base));
  base += block;
  check(ns3::InternetStackHelper().AssignStreams(nodes, base));
  base += block;
  switch (cfg.routing) {
    case Ns3Routing::None: break;
    case Ns3Routing::Olsr: check(ns3::OlsrHelper().AssignStreams(nodes, base)); break;
    case Ns3Routing::Aodv: check(ns3::AodvHelper().AssignStreams(nodes, base)); break;
    case Ns3Routing::Dsdv: {
      // DsdvHelper has no AssignStreams in 3.37: find the protocol in each node's list routing
      for (uint32_t i = 0; i < nodes.GetN(); ++i) {
        auto list = ns3::DynamicCast<ns3::Ipv4ListRouting>(nodes.Get(i)->GetObject<ns3::Ipv4>()->GetRoutingProtocol());
        for (uint32_t k = 0; list && k < list->GetNRoutingProtocols(); ++k) {
          int16_t priority = 0;
          if (auto d = ns3::DynamicCast<ns3::dsdv::RoutingProtocol>(list->GetRoutingProtocol(k, priority)))
            check(d->AssignStreams(base + kPerNode * i));
        }
      }
      break;
    }
  }
}

}  // namespace

ns3::Ipv4Address address_of(MavId id) { return ns3::Ipv4Address((10u << 24) | (1u << 16) | id); }

Ns3Topology build_topology(const Ns3Config& cfg, const std::vector<MavId>& ids) {
  Ns3Topology t;
  if (ids.empty()) return t;
  t.nodes.Create(static_cast<uint32_t>(ids.size()));

  auto channel = make_channel(cfg);
  ns3::YansWifiPhyHelper phy = make_phy(cfg, channel);
  ns3::WifiHelper wifi;
  wifi.SetStandard(ns3::WIFI_STANDARD_80211b);
  // DSSS names for data, control and broadcast frames (ConstantRateWifiManager's OfdmRate6Mbps default aborts on 802.11b)
  wifi.SetRemoteStationManager("ns3::ConstantRateWifiManager", "DataMode", ns3::StringValue(cfg.wifi_mode),
                               "ControlMode", ns3::StringValue(cfg.wifi_mode), "NonUnicastMode",
                               ns3::StringValue(cfg.wifi_mode));
  ns3::WifiMacHelper mac;
  mac.SetType("ns3::AdhocWifiMac");
  t.devices = wifi.Install(phy, mac, t.nodes);

  // positions are pushed each tick; WaypointMobilityModel is avoided (it aborts on non-increasing waypoint times)
  ns3::MobilityHelper mobility;
  mobility.SetMobilityModel("ns3::ConstantPositionMobilityModel");
  mobility.Install(t.nodes);

  install_internet(cfg, t.nodes);
  for (uint32_t i = 0; i < t.nodes.GetN(); ++i) {
    // SetBase per device so node i gets 10.1.x.y of its MAV id rather than the next free address
    ns3::Ipv4AddressHelper addresses;
    addresses.SetBase(ns3::Ipv4Address("10.1.0.0"), ns3::Ipv4Mask("255.255.0.0"), ns3::Ipv4Address(ids[i]));
    addresses.Assign(ns3::NetDeviceContainer(t.devices.Get(i)));
  }
  // permanent ARP entries: no ARP frames, and no neighbour marked dead after unanswered requests (which in
  // ns-3 drops everything to it for 100 s); the built-in model has no ARP either
  if (cfg.static_arp) ns3::NeighborCacheHelper().PopulateNeighborCache(t.devices);
  assign_streams(cfg, wifi, t.nodes, t.devices, channel);

  ns3::UintegerValue ttl;
  t.nodes.Get(0)->GetObject<ns3::Ipv4L3Protocol>()->GetAttribute("DefaultTtl", ttl);
  t.default_ttl = static_cast<uint8_t>(ttl.Get());

  if (cfg.pcap) phy.EnablePcap(cfg.pcap_dir + "/ns3", t.devices);
  return t;
}

}  // namespace skyweave::net_ns3

#pragma once
// Builds the ns-3 scene for Ns3NetworkModel: one node per MAV (index = add order), 802.11b ad-hoc devices on
// one YansWifiChannel, ConstantPosition mobility, IPv4 10.1.0.0/16 with the chosen routing, optional pcap.
// Private to net_ns3 (includes ns-3). Every random draw gets an explicit stream (AssignStreams; ns-3 manual, "Random
// Variables": automatic stream numbers depend on construction order).
#include <ns3/ipv4-address.h>
#include <ns3/net-device-container.h>
#include <ns3/node-container.h>

#include <cstdint>
#include <vector>

#include "ns3_config.hpp"
#include "skyweave/core/ids.hpp"

namespace skyweave::net_ns3 {

struct Ns3Topology {
  ns3::NodeContainer nodes;
  ns3::NetDeviceContainer devices;
  uint8_t default_ttl = 64;  // Ipv4L3Protocol::DefaultTtl, for hops = default_ttl - ttl + 1
};

/// Builds the whole scene for MAVs `ids` (node i = ids[i]).
Ns3Topology build_topology(const Ns3Config& cfg, const std::vector<MavId>& ids);

/// 10.1.x.y with x.y = the 16-bit MAV id.
ns3::Ipv4Address address_of(MavId id);

}  // namespace skyweave::net_ns3

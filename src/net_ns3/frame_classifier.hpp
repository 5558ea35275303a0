#pragma once
// Reads ns-3 packets seen by traces. classify_mpdu sorts a transmitted 802.11 MPDU (WifiPhy's PhyTxBegin) for
// the traffic counters: UDP port 45760 = skyweave data; OLSR 698, AODV 654, DSDV 269 = routing overhead;
// anything else (ACKs, ARP, non-first IP fragments) = other. data_header_of finds the skyweave wire header of a
// data packet seen at any layer (drop traces hand over MSDUs, IP packets or bare UDP datagrams).
// Private to net_ns3 (includes ns-3).
#include <ns3/packet.h>
#include <ns3/ptr.h>

#include <optional>

#include "wire_header.hpp"

namespace skyweave::net_ns3 {

enum class FrameKind { Data, Routing, Other };

FrameKind classify_mpdu(ns3::Ptr<const ns3::Packet> mpdu);

/// Where a traced packet starts.
enum class Layer {
  Msdu,       // LLC/SNAP first (WifiMac DroppedMpdu: WifiMpdu::GetPacket)
  IpOrUdp,    // an IPv4 header or directly the UDP header (IP and ARP drop traces)
};

/// The wire header of a skyweave data datagram (UDP port 45760), empty for anything else or a fragment.
std::optional<WireHeader> data_header_of(ns3::Ptr<const ns3::Packet> packet, Layer layer);

}  // namespace skyweave::net_ns3

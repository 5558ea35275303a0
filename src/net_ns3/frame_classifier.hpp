#pragma once
// Classifies a transmitted 802.11 MPDU (as seen by WifiPhy's PhyTxBegin trace) for the traffic counters:
// UDP port 45760 = skyweave data; OLSR 698, AODV 654, DSDV 269 = routing overhead; anything else (ACKs,
// ARP, non-first IP fragments) = other. Private to net_ns3 (includes ns-3).
#include <ns3/packet.h>
#include <ns3/ptr.h>

namespace skyweave::net_ns3 {

enum class FrameKind { Data, Routing, Other };

FrameKind classify_mpdu(ns3::Ptr<const ns3::Packet> mpdu);

}  // namespace skyweave::net_ns3

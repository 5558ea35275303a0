#include "frame_classifier.hpp"

#include <ns3/ipv4-header.h>
#include <ns3/llc-snap-header.h>
#include <ns3/udp-header.h>
#include <ns3/wifi-mac-header.h>

#include "wire_header.hpp"

namespace skyweave::net_ns3 {
namespace {

constexpr uint16_t kIpv4EtherType = 0x0800;
constexpr uint8_t kUdpProtocol = 17;
constexpr uint16_t kOlsrPort = 698;
constexpr uint16_t kAodvPort = 654;
constexpr uint16_t kDsdvPort = 269;
// smallest data MPDU we parse: 3-address MAC header 24 + LLC/SNAP 8 + IPv4 20 + UDP 8
constexpr uint32_t kMinDataMpduBytes = 24 + 8 + 20 + 8;

bool is_routing_port(uint16_t p) { return p == kOlsrPort || p == kAodvPort || p == kDsdvPort; }

}  // namespace

FrameKind classify_mpdu(ns3::Ptr<const ns3::Packet> mpdu) {
  // ns-3 asserts are compiled out in Debian's build, so check sizes before each RemoveHeader
  if (!mpdu || mpdu->GetSize() < kMinDataMpduBytes) return FrameKind::Other;
  ns3::Ptr<ns3::Packet> p = mpdu->Copy();
  ns3::WifiMacHeader mac;
  p->RemoveHeader(mac);
  if (!mac.IsData() || p->GetSize() < 8 + 20 + 8) return FrameKind::Other;
  ns3::LlcSnapHeader llc;
  p->RemoveHeader(llc);
  if (llc.GetType() != kIpv4EtherType) return FrameKind::Other;
  ns3::Ipv4Header ip;
  p->RemoveHeader(ip);
  if (ip.GetProtocol() != kUdpProtocol || ip.GetFragmentOffset() != 0 || p->GetSize() < 8) return FrameKind::Other;
  ns3::UdpHeader udp;
  p->PeekHeader(udp);
  if (udp.GetDestinationPort() == kDataPort || udp.GetSourcePort() == kDataPort) return FrameKind::Data;
  if (is_routing_port(udp.GetDestinationPort()) || is_routing_port(udp.GetSourcePort())) return FrameKind::Routing;
  return FrameKind::Other;
}

}  // namespace skyweave::net_ns3

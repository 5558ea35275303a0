#include "frame_classifier.hpp"

#include <ns3/ipv4-header.h>
#include <ns3/llc-snap-header.h>
#include <ns3/udp-header.h>
#include <ns3/wifi-mac-header.h>

namespace skyweave::net_ns3 {
namespace {

constexpr uint16_t kIpv4EtherType = 0x0800;
constexpr uint8_t kUdpProtocol = 17;
constexpr uint16_t kOlsrPort = 698;
constexpr uint16_t kAodvPort = 654;
constexpr uint16_t kDsdvPort = 269;
constexpr uint32_t kMacHeaderBytes = 24;  // 3-address data header (ad hoc)
constexpr uint32_t kLlcBytes = 8;
constexpr uint32_t kIpv4Bytes = 20;
constexpr uint32_t kUdpBytes = 8;

bool is_routing_port(uint16_t p) { return p == kOlsrPort || p == kAodvPort || p == kDsdvPort; }

// Each step removes one header and leaves the packet at the next layer; false when it is not what we carry.
// ns-3 asserts are compiled out in Debian's build, so sizes are checked before every RemoveHeader.
bool strip_mac(ns3::Packet& p) {
  if (p.GetSize() < kMacHeaderBytes) return false;
  ns3::WifiMacHeader mac;
  p.RemoveHeader(mac);
  return mac.IsData();
}

bool strip_llc(ns3::Packet& p) {
  if (p.GetSize() < kLlcBytes) return false;
  ns3::LlcSnapHeader llc;
  p.RemoveHeader(llc);
  return llc.GetType() == kIpv4EtherType;
}

bool strip_ipv4(ns3::Packet& p) {
  if (p.GetSize() < kIpv4Bytes) return false;
  ns3::Ipv4Header ip;
  p.RemoveHeader(ip);
  return ip.GetProtocol() == kUdpProtocol && ip.GetFragmentOffset() == 0;
}

bool starts_with_ipv4(const ns3::Packet& p) {
  uint8_t first = 0;
  if (p.CopyData(&first, 1) != 1) return false;
  return first == 0x45;  // version 4, 20-byte header (ns-3 never sends IP options); UDP port 45760 starts 0xB2
}

std::optional<ns3::UdpHeader> peek_udp(const ns3::Packet& p) {
  if (p.GetSize() < kUdpBytes) return std::nullopt;
  ns3::UdpHeader udp;
  p.PeekHeader(udp);
  return udp;
}

}  // namespace

FrameKind classify_mpdu(ns3::Ptr<const ns3::Packet> mpdu) {
  if (!mpdu) return FrameKind::Other;
  ns3::Ptr<ns3::Packet> p = mpdu->Copy();
  if (!strip_mac(*p) || !strip_llc(*p) || !strip_ipv4(*p)) return FrameKind::Other;
  auto udp = peek_udp(*p);
  if (!udp) return FrameKind::Other;
  if (udp->GetDestinationPort() == kDataPort || udp->GetSourcePort() == kDataPort) return FrameKind::Data;
  if (is_routing_port(udp->GetDestinationPort()) || is_routing_port(udp->GetSourcePort())) return FrameKind::Routing;
  return FrameKind::Other;
}

std::optional<WireHeader> data_header_of(ns3::Ptr<const ns3::Packet> packet, Layer layer) {
  if (!packet) return std::nullopt;
  ns3::Ptr<ns3::Packet> p = packet->Copy();
  switch (layer) {
    case Layer::Msdu:
      if (!strip_llc(*p) || !strip_ipv4(*p)) return std::nullopt;
      break;
    case Layer::IpOrUdp:
      if (starts_with_ipv4(*p) && !strip_ipv4(*p)) return std::nullopt;
      break;
  }
  auto udp = peek_udp(*p);
  if (!udp || udp->GetDestinationPort() != kDataPort) return std::nullopt;
  if (p->GetSize() < kUdpBytes + kWireHeaderBytes) return std::nullopt;
  uint8_t bytes[kUdpBytes + kWireHeaderBytes];
  p->CopyData(bytes, sizeof bytes);
  return decode_wire_header(bytes + kUdpBytes, kWireHeaderBytes);
}

}  // namespace skyweave::net_ns3

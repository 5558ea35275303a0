#include "wire_header.hpp"

namespace skyweave::net_ns3 {
namespace {

constexpr uint8_t kVersion = 1;

void put_le(uint8_t* out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out[i] = static_cast<uint8_t>(v >> (8 * i));
}

uint64_t get_le(const uint8_t* in, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(in[i]) << (8 * i);
  return v;
}

}  // namespace

void encode_wire_header(const WireHeader& h, uint8_t* out) {
  out[0] = 'S';
  out[1] = 'W';
  out[2] = kVersion;
  out[3] = 0;
  put_le(out + 4, h.src, 2);
  put_le(out + 6, h.packet_id, 8);
  put_le(out + 14, static_cast<uint64_t>(h.tx_time.count_ns()), 8);
}

std::optional<WireHeader> decode_wire_header(const uint8_t* data, size_t size) {
  if (data == nullptr || size < kWireHeaderBytes) return std::nullopt;
  if (data[0] != 'S' || data[1] != 'W' || data[2] != kVersion) return std::nullopt;
  WireHeader h;
  h.src = static_cast<MavId>(get_le(data + 4, 2));
  h.packet_id = get_le(data + 6, 8);
  h.tx_time = SimTime::from_ns(static_cast<int64_t>(get_le(data + 14, 8)));
  return h;
}

}  // namespace skyweave::net_ns3

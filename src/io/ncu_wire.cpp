#include "skyweave/io/ncu_wire.hpp"

#include <array>

#include "skyweave/core/assert.hpp"

namespace skyweave::io {
namespace {

constexpr std::array<uint8_t, 4> kMagic{0x53, 0x57, 0x4E, 0x31};  // "SWN1"

// Little-endian on every host: bytes are placed one by one, never memcpy'd from host integers.
void put_le(std::vector<uint8_t>& out, size_t at, uint64_t v, size_t bytes) {
  for (size_t i = 0; i < bytes; ++i) out[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

uint64_t get_le(std::span<const uint8_t> in, size_t at, size_t bytes) {
  uint64_t v = 0;
  for (size_t i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(in[at + i]) << (8 * i);
  return v;
}

/// A sender's or receiver's id must name one MAV (1..65534); the destination may also be kBroadcastId.
bool valid_id(uint64_t id) { return id != 0 && id != kBroadcastId; }

}  // namespace

std::vector<uint8_t> encode_ncu(const NcuHeader& h, std::span<const uint8_t> payload) {
  SKYWEAVE_ASSERT(payload.size() <= kNcuMaxPayloadBytes, "NCU payload larger than the wire format allows");
  SKYWEAVE_ASSERT(h.kind == NcuHeader::Kind::Data || payload.empty(), "NCU hello with a payload");
  std::vector<uint8_t> out(kNcuHeaderBytes + payload.size(), 0);
  std::copy(kMagic.begin(), kMagic.end(), out.begin());
  out[4] = kNcuVersion;
  out[5] = static_cast<uint8_t>(h.kind);
  put_le(out, 6, h.src, 2);
  put_le(out, 8, h.dst, 2);
  // bytes 10..11 reserved, zero
  put_le(out, 12, payload.size(), 4);
  put_le(out, 16, h.packet_id, 8);
  put_le(out, 24, static_cast<uint64_t>(h.send_time_ns), 8);
  std::copy(payload.begin(), payload.end(), out.begin() + kNcuHeaderBytes);
  return out;
}

std::variant<NcuDatagram, std::string> decode_ncu(std::span<const uint8_t> d) {
  if (d.size() < kNcuHeaderBytes)
    return "short datagram: " + std::to_string(d.size()) + " bytes, the header alone is " +
           std::to_string(kNcuHeaderBytes);
  if (!std::equal(kMagic.begin(), kMagic.end(), d.begin())) return std::string("bad magic");
  if (d[4] != kNcuVersion) return "version " + std::to_string(d[4]) + " not supported";
  if (d[5] > static_cast<uint8_t>(NcuHeader::Kind::Hello)) return "kind " + std::to_string(d[5]) + " unknown";
  const uint64_t reserved = get_le(d, 10, 2);
  if (reserved != 0) return "reserved bytes 10..11 are " + std::to_string(reserved) + ", not 0";
  const uint64_t length = get_le(d, 12, 4);
  if (length > kNcuMaxPayloadBytes)
    return "length " + std::to_string(length) + " exceeds " + std::to_string(kNcuMaxPayloadBytes);
  const size_t carried = d.size() - kNcuHeaderBytes;
  if (length != carried)
    return "length " + std::to_string(length) + " does not match " + std::to_string(carried) + " payload bytes";
  NcuDatagram out;
  out.header.kind = static_cast<NcuHeader::Kind>(d[5]);
  const uint64_t src = get_le(d, 6, 2);
  const uint64_t dst = get_le(d, 8, 2);
  if (!valid_id(src)) return "source " + std::to_string(src) + " is not a MAV id (1..65534)";
  if (dst == 0) return std::string("destination 0 is not a MAV id (1..65534, or 65535 for broadcast)");
  if (out.header.kind == NcuHeader::Kind::Hello && length != 0)
    return "hello with " + std::to_string(length) + " payload bytes (must be empty)";
  out.header.src = static_cast<MavId>(src);
  out.header.dst = static_cast<MavId>(dst);
  out.header.packet_id = get_le(d, 16, 8);
  out.header.send_time_ns = static_cast<int64_t>(get_le(d, 24, 8));
  out.payload.assign(d.begin() + kNcuHeaderBytes, d.end());
  return out;
}

}  // namespace skyweave::io

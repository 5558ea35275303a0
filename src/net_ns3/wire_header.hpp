#pragma once
// skyweave's header in front of every application payload inside the UDP datagram (port 45760), so the
// receiver can rebuild Delivery/PacketRecord. Little-endian, 22 bytes:
//   0  'S' 'W'   magic            2  u8 version (1)   3  u8 reserved (0)
//   4  u16 src MAV id             6  u64 skyweave packet id      14  i64 tx time (ns since t = 0)
// It is on the air (frames are 22 bytes longer than the payload) but sizes reported stay the payload's.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "skyweave/core/ids.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::net_ns3 {

inline constexpr size_t kWireHeaderBytes = 22;
inline constexpr uint16_t kDataPort = 45760;

struct WireHeader {
  MavId src = 0;
  uint64_t packet_id = 0;
  SimTime tx_time;
};

void encode_wire_header(const WireHeader& h, uint8_t* out);
/// Empty when the bytes are too short or not a skyweave header (bytes from the network never crash).
std::optional<WireHeader> decode_wire_header(const uint8_t* data, size_t size);

}  // namespace skyweave::net_ns3

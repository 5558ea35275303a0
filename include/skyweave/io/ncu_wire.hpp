#pragma once
// The NCU's datagram framing on real UDP: one UDP datagram carries one packet between MAVs (skyweave agent on a
// companion computer, the emulator's bridged MAVs and external agents). A fixed 32-byte little-endian header says
// who sent it to whom, which packet it is (the id both ends log in packets.csv) and when it was sent, then the
// payload follows. The full layout and the discovery rules: docs/ncu-protocol.md.
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "skyweave/core/ids.hpp"

namespace skyweave::io {

struct NcuHeader {
  enum class Kind : uint8_t { Data = 0, Hello = 1 };
  Kind kind = Kind::Data;
  MavId src = 0;
  MavId dst = 0;
  uint64_t packet_id = 0;
  int64_t send_time_ns = 0;
};

inline constexpr size_t kNcuHeaderBytes = 32;
inline constexpr size_t kNcuMaxPayloadBytes = 65000;
inline constexpr uint8_t kNcuVersion = 1;

/// The datagram for `h` and `payload`. Payloads over kNcuMaxPayloadBytes, or a hello with a payload, are caller
/// bugs (asserted): the NCU checks sizes before it gets here.
std::vector<uint8_t> encode_ncu(const NcuHeader& h, std::span<const uint8_t> payload);

struct NcuDatagram {
  NcuHeader header;
  std::vector<uint8_t> payload;
};

/// Decodes one datagram; on malformed input returns the reason ("bad magic", "version 7 not supported",
/// "length 12 does not match 40 payload bytes", ...) and never throws.
std::variant<NcuDatagram, std::string> decode_ncu(std::span<const uint8_t> datagram);

}  // namespace skyweave::io

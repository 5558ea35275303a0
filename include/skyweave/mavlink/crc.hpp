#pragma once
// CRC-16/MCRF4XX ("X.25" in MAVLink sources): poly 0x1021 reflected, init 0xFFFF, no final xor.
// Check value: crc16("123456789") == 0x6F91. constexpr so CRC_EXTRA can be computed at compile time.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace skyweave::mavlink {

inline constexpr uint16_t kCrcInit = 0xFFFF;

/// Folds one byte into the running checksum `crc`.
constexpr uint16_t crc_accumulate(uint8_t b, uint16_t crc) {
  uint8_t t = static_cast<uint8_t>(b ^ static_cast<uint8_t>(crc & 0xFF));
  t = static_cast<uint8_t>(t ^ static_cast<uint8_t>(t << 4));
  return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(t) << 8) ^ (static_cast<uint16_t>(t) << 3) ^
                               (static_cast<uint16_t>(t) >> 4));
}

constexpr uint16_t crc_accumulate(std::span<const uint8_t> bytes, uint16_t crc) {
  for (uint8_t b : bytes) crc = crc_accumulate(b, crc);
  return crc;
}

constexpr uint16_t crc_accumulate(std::string_view text, uint16_t crc) {
  for (char c : text) crc = crc_accumulate(static_cast<uint8_t>(c), crc);
  return crc;
}

/// CRC of a whole buffer starting from kCrcInit.
constexpr uint16_t crc16(std::span<const uint8_t> bytes) { return crc_accumulate(bytes, kCrcInit); }
constexpr uint16_t crc16(std::string_view text) { return crc_accumulate(text, kCrcInit); }

static_assert(crc16(std::string_view("123456789")) == 0x6F91);

}  // namespace skyweave::mavlink

#pragma once
// CRC-16/MCRF4XX ("X.25" in MAVLink sources): poly 0x1021 reflected, init 0xFFFF, no final xor.
// Check value: crc16("123456789") == 0x6F91. constexpr so CRC_EXTRA can be computed at compile time.
// Buffers go through slicing-by-8 tables (Kounavis & Berry, "A Systematic Approach to Building High Performance
// Software-based CRC Generators", ISCC 2005): every frame is checksummed once when built and once when parsed, and
// the bytewise fold of the MAVLink C library's crc_accumulate() costs ~18 instructions a byte, the tables ~3.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace skyweave::mavlink {

inline constexpr uint16_t kCrcInit = 0xFFFF;

/// Folds one byte into the running checksum `crc` (MAVLink C library checksum.h crc_accumulate).
constexpr uint16_t crc_accumulate(uint8_t b, uint16_t crc) {
  uint8_t t = static_cast<uint8_t>(b ^ static_cast<uint8_t>(crc & 0xFF));
  t = static_cast<uint8_t>(t ^ static_cast<uint8_t>(t << 4));
  return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(t) << 8) ^ (static_cast<uint16_t>(t) << 3) ^
                               (static_cast<uint16_t>(t) >> 4));
}

namespace detail {
/// kCrcTables[k][v]: the register after byte v and then k zero bytes, from a zero register. The checksum is linear
/// and only 16 bits wide, so eight bytes b0..b7 fold as T7[lo ^ b0] ^ T6[hi ^ b1] ^ T5[b2] ^ ... ^ T0[b7].
using CrcTables = std::array<std::array<uint16_t, 256>, 8>;
constexpr CrcTables make_crc_tables() {
  CrcTables t{};
  for (unsigned v = 0; v < 256; ++v) t[0][v] = crc_accumulate(static_cast<uint8_t>(v), 0);
  for (size_t k = 1; k < t.size(); ++k) {
    for (unsigned v = 0; v < 256; ++v) t[k][v] = static_cast<uint16_t>((t[k - 1][v] >> 8) ^ t[0][t[k - 1][v] & 0xFF]);
  }
  return t;
}
inline constexpr CrcTables kCrcTables = make_crc_tables();
}  // namespace detail

constexpr uint16_t crc_accumulate(std::span<const uint8_t> bytes, uint16_t crc) {
  const auto& t = detail::kCrcTables;
  const uint8_t* p = bytes.data();
  size_t n = bytes.size();
  for (; n >= 8; n -= 8, p += 8) {
    crc = static_cast<uint16_t>(t[7][(crc ^ p[0]) & 0xFF] ^ t[6][(crc >> 8) ^ p[1]] ^ t[5][p[2]] ^ t[4][p[3]] ^
                                t[3][p[4]] ^ t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]]);
  }
  for (; n > 0; --n, ++p) crc = static_cast<uint16_t>((crc >> 8) ^ t[0][(crc ^ *p) & 0xFF]);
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
static_assert(crc16(std::span<const uint8_t>(std::array<uint8_t, 9>{'1', '2', '3', '4', '5', '6', '7', '8', '9'})) ==
              0x6F91);

}  // namespace skyweave::mavlink

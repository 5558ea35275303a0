#include "skyweave/mavlink/crc.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace skyweave::mavlink {
namespace {

TEST(Crc, CheckValueOf123456789) {
  EXPECT_EQ(crc16(std::string_view("123456789")), 0x6F91);
  const std::array<uint8_t, 9> digits = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(digits), 0x6F91);
}

TEST(Crc, EmptyInputIsInitialValue) { EXPECT_EQ(crc16(std::span<const uint8_t>{}), kCrcInit); }

TEST(Crc, AccumulatingInPiecesEqualsWhole) {
  const std::array<uint8_t, 9> digits = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  uint16_t crc = kCrcInit;
  crc = crc_accumulate(std::span<const uint8_t>(digits.data(), 4), crc);
  for (size_t i = 4; i < digits.size(); ++i) crc = crc_accumulate(digits[i], crc);
  EXPECT_EQ(crc, 0x6F91);
}

TEST(Crc, SingleBitChangesChecksum) {
  std::array<uint8_t, 9> digits = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  digits[3] ^= 0x01;
  EXPECT_NE(crc16(digits), 0x6F91);
}

TEST(Crc, TablesAgreeWithTheBytewiseFoldForEveryLengthAndStart) {
  // the sliced path takes 8 bytes at a time with a tail: every length 0..40 and several start registers
  std::array<uint8_t, 40> bytes{};
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 37 + 11);
  for (uint16_t start : {kCrcInit, uint16_t{0}, uint16_t{0x1234}, uint16_t{0xA5C3}}) {
    for (size_t len = 0; len <= bytes.size(); ++len) {
      uint16_t bytewise = start;
      for (size_t i = 0; i < len; ++i) bytewise = crc_accumulate(bytes[i], bytewise);
      EXPECT_EQ(crc_accumulate(std::span<const uint8_t>(bytes.data(), len), start), bytewise) << len;
    }
  }
}

}  // namespace
}  // namespace skyweave::mavlink

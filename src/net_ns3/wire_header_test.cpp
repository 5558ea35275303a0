#include "wire_header.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace skyweave::net_ns3 {
namespace {

TEST(WireHeader, RoundTripsLittleEndian) {
  const WireHeader h{0x1234, 0x0102030405060708ULL, SimTime::from_ns(0x1122334455667788LL)};
  uint8_t buf[kWireHeaderBytes];
  encode_wire_header(h, buf);
  EXPECT_EQ(buf[0], 'S');
  EXPECT_EQ(buf[1], 'W');
  EXPECT_EQ(buf[2], 1);
  EXPECT_EQ(buf[4], 0x34);   // src, little-endian
  EXPECT_EQ(buf[6], 0x08);   // packet id, little-endian
  EXPECT_EQ(buf[21], 0x11);  // last byte of tx time
  const auto back = decode_wire_header(buf, sizeof buf);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->src, h.src);
  EXPECT_EQ(back->packet_id, h.packet_id);
  EXPECT_EQ(back->tx_time, h.tx_time);
}

TEST(WireHeader, RejectsShortOrForeignBytes) {
  uint8_t buf[kWireHeaderBytes];
  encode_wire_header({7, 9, SimTime::from_seconds(1.5)}, buf);
  EXPECT_FALSE(decode_wire_header(buf, kWireHeaderBytes - 1).has_value());
  EXPECT_FALSE(decode_wire_header(nullptr, 100).has_value());
  buf[1] = 'X';
  EXPECT_FALSE(decode_wire_header(buf, kWireHeaderBytes).has_value());
  buf[1] = 'W';
  buf[2] = 2;  // unknown version
  EXPECT_FALSE(decode_wire_header(buf, kWireHeaderBytes).has_value());
}

}  // namespace
}  // namespace skyweave::net_ns3

#include "skyweave/net/wifi_airtime.hpp"

#include <gtest/gtest.h>

namespace skyweave::net {
namespace {

TEST(WifiAirtime, Mpdu1078AtEachRate) {
  constexpr size_t mpdu = mpdu_bytes_for_udp_payload(1014);
  static_assert(mpdu == 1078);
  // 192 us PHY header + 8624 bits at the rate
  EXPECT_EQ(dsss_frame_duration(mpdu, DsssRate::k1Mbps), Duration::us(192 + 8624));
  EXPECT_EQ(dsss_frame_duration(mpdu, DsssRate::k2Mbps), Duration::us(192 + 4312));
  EXPECT_EQ(dsss_frame_duration(mpdu, DsssRate::k5_5Mbps), Duration::us(192 + 1568));
  EXPECT_EQ(dsss_frame_duration(mpdu, DsssRate::k11Mbps), Duration::us(192 + 784));
}

TEST(WifiAirtime, RoundsUpToWholeMicroseconds) {
  // 93-byte frame (744 bits): 744/5.5 = 135.27 -> 136 us, 744/11 = 67.6 -> 68 us
  EXPECT_EQ(dsss_payload_duration(93, DsssRate::k5_5Mbps), Duration::us(136));
  EXPECT_EQ(dsss_payload_duration(93, DsssRate::k11Mbps), Duration::us(68));
  EXPECT_EQ(dsss_payload_duration(0, DsssRate::k11Mbps), Duration::us(0));
}

TEST(WifiAirtime, AckAndInterframeSpaces) {
  // ns-3.37 (observed): ACK at the data rate
  for (DsssRate r : {DsssRate::k1Mbps, DsssRate::k2Mbps, DsssRate::k5_5Mbps, DsssRate::k11Mbps}) EXPECT_EQ(ack_rate_for(r), r);
  EXPECT_EQ(ack_duration(DsssRate::k1Mbps), Duration::us(304));  // ns-3's EIFS ACK time
  EXPECT_EQ(ack_duration(DsssRate::k2Mbps), Duration::us(248));
  EXPECT_EQ(ack_duration(DsssRate::k5_5Mbps), Duration::us(192 + 21));  // 112 bits / 5.5 = 20.4 -> 21 us
  EXPECT_EQ(ack_duration(DsssRate::k11Mbps), Duration::us(192 + 11));
  // basic rate set {1, 2}
  constexpr auto kBasic = AckRate::Basic1And2;
  EXPECT_EQ(ack_rate_for(DsssRate::k1Mbps, kBasic), DsssRate::k1Mbps);
  EXPECT_EQ(ack_rate_for(DsssRate::k2Mbps, kBasic), DsssRate::k2Mbps);
  EXPECT_EQ(ack_rate_for(DsssRate::k5_5Mbps, kBasic), DsssRate::k2Mbps);
  EXPECT_EQ(ack_rate_for(DsssRate::k11Mbps, kBasic), DsssRate::k2Mbps);
  EXPECT_EQ(ack_duration(DsssRate::k11Mbps, kBasic), Duration::us(248));
  EXPECT_EQ(kDifs, kSifs + kSlot * 2);
  EXPECT_EQ(eifs_minus_difs(), Duration::us(314));
}

TEST(DsssRate, ParsesNumbersAndNs3Names) {
  EXPECT_EQ(parse_dsss_rate("11"), DsssRate::k11Mbps);
  EXPECT_EQ(parse_dsss_rate("5.5"), DsssRate::k5_5Mbps);
  EXPECT_EQ(parse_dsss_rate("2Mbps"), DsssRate::k2Mbps);
  EXPECT_EQ(parse_dsss_rate("1 Mb/s"), DsssRate::k1Mbps);
  EXPECT_EQ(parse_dsss_rate("DsssRate11Mbps"), DsssRate::k11Mbps);
  EXPECT_EQ(parse_dsss_rate("DsssRate5_5Mbps"), DsssRate::k5_5Mbps);
  EXPECT_EQ(parse_dsss_rate("DsssRate1Mbps"), DsssRate::k1Mbps);
  EXPECT_FALSE(parse_dsss_rate("54"));
  EXPECT_FALSE(parse_dsss_rate("OfdmRate6Mbps"));
  EXPECT_FALSE(parse_dsss_rate(""));
  for (DsssRate r : {DsssRate::k1Mbps, DsssRate::k2Mbps, DsssRate::k5_5Mbps, DsssRate::k11Mbps})
    EXPECT_EQ(parse_dsss_rate(to_string(r)), r);
}

}  // namespace
}  // namespace skyweave::net

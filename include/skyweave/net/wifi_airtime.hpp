#pragma once
// 802.11b (long preamble) frame timing: 144 us preamble + 48 us PLCP header at 1 Mb/s, then the MPDU at the data
// rate rounded up to whole microseconds (as ns-3's DsssPhy), and the DCF interframe spaces.
#include <cstddef>

#include "skyweave/core/time.hpp"
#include "skyweave/net/dsss_rate.hpp"

namespace skyweave::net {

inline constexpr Duration kDsssPreamble = Duration::us(144);
inline constexpr Duration kDsssPlcpHeader = Duration::us(48);
inline constexpr Duration kDsssPhyHeader = Duration::us(192);  // preamble + PLCP header
inline constexpr Duration kPreambleDetection = Duration::us(4);
inline constexpr Duration kSifs = Duration::us(10);
inline constexpr Duration kSlot = Duration::us(20);
inline constexpr Duration kDifs = Duration::us(50);  // SIFS + 2 slots
inline constexpr size_t kPlcpHeaderBits = 48;
inline constexpr size_t kUdpIpLlcBytes = 8 + 20 + 8;  // UDP + IPv4 + LLC/SNAP
inline constexpr size_t kMacHeaderFcsBytes = 24 + 4;
inline constexpr size_t kAckBytes = 14;

/// MPDU size of a UDP datagram carrying `payload_bytes` (e.g. 1014 -> 1078).
constexpr size_t mpdu_bytes_for_udp_payload(size_t payload_bytes) { return payload_bytes + kUdpIpLlcBytes + kMacHeaderFcsBytes; }

/// MPDU transmission time at `rate`, ceil to whole microseconds.
Duration dsss_payload_duration(size_t mpdu_bytes, DsssRate rate);
/// Whole frame: PHY header + MPDU.
Duration dsss_frame_duration(size_t mpdu_bytes, DsssRate rate);
/// How the ACK rate follows the data rate.
/// SameAsData: what ns-3.37 does for 802.11b (AdhocWifiMac + ConstantRateWifiManager, checked by running it): all four
///   DSSS/HR-DSSS modes are mandatory, so "highest mandatory rate <= data rate" is the data rate itself.
/// Basic1And2: the 802.11b basic rate set {1, 2} Mb/s: 1 Mb/s for 1 Mb/s data, else 2 Mb/s.
enum class AckRate { SameAsData, Basic1And2 };

/// Rate of the ACK answering a data frame at `data_rate`.
DsssRate ack_rate_for(DsssRate data_rate, AckRate policy = AckRate::SameAsData);
/// Duration of that ACK frame (e.g. 304 us at 1 Mb/s, 248 us at 2 Mb/s, 203 us at 11 Mb/s).
Duration ack_duration(DsssRate data_rate, AckRate policy = AckRate::SameAsData);
/// EIFS minus DIFS: SIFS + an ACK at the lowest rate (used after a reception error).
Duration eifs_minus_difs();

}  // namespace skyweave::net

#include "skyweave/net/wifi_airtime.hpp"

namespace skyweave::net {

Duration dsss_payload_duration(size_t mpdu_bytes, DsssRate rate) {
  // ceil(8 * bytes / rate) in microseconds, in integers: bits * 1e6 / bps rounded up
  const uint64_t bits = 8ULL * mpdu_bytes;
  const uint64_t bps = rate_bps(rate);
  const uint64_t us = (bits * 1000000ULL + bps - 1) / bps;
  return Duration::us(static_cast<int64_t>(us));
}

Duration dsss_frame_duration(size_t mpdu_bytes, DsssRate rate) { return kDsssPhyHeader + dsss_payload_duration(mpdu_bytes, rate); }

DsssRate ack_rate_for(DsssRate data_rate, AckRate policy) {
  if (policy == AckRate::SameAsData) return data_rate;
  return data_rate == DsssRate::k1Mbps ? DsssRate::k1Mbps : DsssRate::k2Mbps;
}

Duration ack_duration(DsssRate data_rate, AckRate policy) { return dsss_frame_duration(kAckBytes, ack_rate_for(data_rate, policy)); }

Duration eifs_minus_difs() { return kSifs + dsss_frame_duration(kAckBytes, DsssRate::k1Mbps); }

}  // namespace skyweave::net

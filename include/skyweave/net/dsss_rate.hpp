#pragma once
// The four 802.11b DSSS/HR-DSSS data rates and their names (ns-3 mode names "DsssRate11Mbps" etc.).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace skyweave::net {

enum class DsssRate { k1Mbps, k2Mbps, k5_5Mbps, k11Mbps };

/// Bit rate in bits per second (1e6, 2e6, 5.5e6, 11e6), exact integers.
uint64_t rate_bps(DsssRate rate);
/// ns-3 mode name, e.g. "DsssRate5_5Mbps".
std::string to_string(DsssRate rate);
/// Accepts "1", "2", "5.5", "11" (optionally with "Mbps"/"Mb/s"), and ns-3 names "DsssRate11Mbps", "DsssRate5_5Mbps".
std::optional<DsssRate> parse_dsss_rate(std::string_view text);

}  // namespace skyweave::net

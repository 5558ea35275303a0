#include "skyweave/net/dsss_rate.hpp"

namespace skyweave::net {

uint64_t rate_bps(DsssRate rate) {
  switch (rate) {
    case DsssRate::k1Mbps: return 1000000;
    case DsssRate::k2Mbps: return 2000000;
    case DsssRate::k5_5Mbps: return 5500000;
    case DsssRate::k11Mbps: return 11000000;
  }
  return 1000000;
}

std::string to_string(DsssRate rate) {
  switch (rate) {
    case DsssRate::k1Mbps: return "DsssRate1Mbps";
    case DsssRate::k2Mbps: return "DsssRate2Mbps";
    case DsssRate::k5_5Mbps: return "DsssRate5_5Mbps";
    case DsssRate::k11Mbps: return "DsssRate11Mbps";
  }
  return "?";
}

std::optional<DsssRate> parse_dsss_rate(std::string_view text) {
  // strip an ns-3 prefix and a unit suffix, then match the number
  if (text.substr(0, 8) == "DsssRate") text.remove_prefix(8);
  for (std::string_view suffix : {"Mbps", "Mb/s", "mbps", "M"}) {
    if (text.size() > suffix.size() && text.substr(text.size() - suffix.size()) == suffix) {
      text.remove_suffix(suffix.size());
      break;
    }
  }
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text == "1" || text == "1.0") return DsssRate::k1Mbps;
  if (text == "2" || text == "2.0") return DsssRate::k2Mbps;
  if (text == "5.5" || text == "5_5") return DsssRate::k5_5Mbps;
  if (text == "11" || text == "11.0") return DsssRate::k11Mbps;
  return std::nullopt;
}

}  // namespace skyweave::net

#include "ns3_config.hpp"

#include <cmath>
#include <cstdio>

namespace skyweave::net_ns3 {
namespace {

// 802.11b DSSS/HR-DSSS mode names (never OFDM: the OFDM default aborts on 802.11b, network.md §3.2).
std::string dsss_mode(const Settings& s) {
  struct Mode {
    double mbps;
    const char* name;
  };
  static constexpr Mode kModes[] = {
      {1.0, "DsssRate1Mbps"}, {2.0, "DsssRate2Mbps"}, {5.5, "DsssRate5_5Mbps"}, {11.0, "DsssRate11Mbps"}};
  const std::string text = s.get_string("rate", "1");
  for (const auto& m : kModes)
    if (text == m.name) return m.name;
  const double mbps = s.get_double("rate", 1.0);
  for (const auto& m : kModes)
    if (std::abs(m.mbps - mbps) < 1e-9) return m.name;
  s.fail("rate", "802.11b rate must be one of 1, 2, 5.5, 11 (Mb/s) or DsssRate1Mbps ... DsssRate11Mbps");
}

std::string format_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Typed keys that are plain ns-3 attribute defaults (DoubleValue unless noted in the table below).
enum class Unit { Double, Packets, Milliseconds, Count };
struct TypedAttribute {
  const char* key;
  const char* ns3_name;
  Unit unit;
  double lo, hi;
  const char* propagation;  // only read with this propagation ("" = always)
};
constexpr TypedAttribute kTypedAttributes[] = {
    {"tx_power_dbm", "ns3::WifiPhy::TxPowerStart", Unit::Double, -50, 50, ""},
    {"tx_power_dbm", "ns3::WifiPhy::TxPowerEnd", Unit::Double, -50, 50, ""},
    {"tx_gain_db", "ns3::WifiPhy::TxGain", Unit::Double, -100, 100, ""},
    {"rx_gain_db", "ns3::WifiPhy::RxGain", Unit::Double, -100, 100, ""},
    {"noise_figure_db", "ns3::WifiPhy::RxNoiseFigure", Unit::Double, 0, 50, ""},
    {"rx_sensitivity_dbm", "ns3::WifiPhy::RxSensitivity", Unit::Double, -200, 0, ""},
    {"cca_ed_threshold_dbm", "ns3::WifiPhy::CcaEdThreshold", Unit::Double, -200, 0, ""},
    {"cca_sensitivity_dbm", "ns3::WifiPhy::CcaSensitivity", Unit::Double, -200, 0, ""},
    {"preamble_min_rssi_dbm", "ns3::ThresholdPreambleDetectionModel::MinimumRssi", Unit::Double, -200, 0, ""},
    {"preamble_snr_threshold_db", "ns3::ThresholdPreambleDetectionModel::Threshold", Unit::Double, -50, 50, ""},
    {"exponent", "ns3::LogDistancePropagationLossModel::Exponent", Unit::Double, 0, 10, "log-distance"},
    {"reference_distance_m", "ns3::LogDistancePropagationLossModel::ReferenceDistance", Unit::Double, 1e-3, 1e4,
     "log-distance"},
    {"reference_loss_db", "ns3::LogDistancePropagationLossModel::ReferenceLoss", Unit::Double, -100, 300,
     "log-distance"},
    {"frequency_hz", "ns3::FriisPropagationLossModel::Frequency", Unit::Double, 1e6, 1e12, "friis"},
    {"system_loss", "ns3::FriisPropagationLossModel::SystemLoss", Unit::Double, 1, 1e6, "friis"},
    {"min_loss_db", "ns3::FriisPropagationLossModel::MinLoss", Unit::Double, 0, 300, "friis"},
    {"fixed_rss_dbm", "ns3::FixedRssLossModel::Rss", Unit::Double, -200, 50, ""},
    {"queue_limit_packets", "ns3::WifiMacQueue::MaxSize", Unit::Packets, 1, 1e6, ""},
    {"queue_max_delay_ms", "ns3::WifiMacQueue::MaxDelay", Unit::Milliseconds, 0.001, 1e7, ""},
    {"retry_limit", "ns3::WifiRemoteStationManager::MaxSsrc", Unit::Count, 1, 1000, ""},
};

std::string typed_value(const Settings& s, const TypedAttribute& t) {
  if (t.unit == Unit::Double || t.unit == Unit::Milliseconds) {
    const double v = s.get_double_in(t.key, 0.0, t.lo, t.hi);
    return t.unit == Unit::Double ? format_double(v) : format_double(v) + "ms";
  }
  const long long n = s.get_int(t.key, 0);
  if (n < t.lo || n > t.hi) s.fail(t.key, "value " + std::to_string(n) + " is out of range");
  return t.unit == Unit::Packets ? std::to_string(n) + "p" : std::to_string(n);
}

void reject_unsupported(const Settings& s) {
  if (s.has("noise_bandwidth_mhz") && s.get_double("noise_bandwidth_mhz", 20.0) != 20.0)
    s.fail("noise_bandwidth_mhz", "ns-3.37 always computes DSSS noise over 20 MHz");
  if (s.has("header_bytes") && s.get_int("header_bytes", 22) != 22)
    s.fail("header_bytes", "the ns-3 backend always sends skyweave's 22-byte wire header");
  for (const char* k : {"cw_min", "cw_max"})
    if (s.has(k)) s.fail(k, "ns-3.37 takes the contention window from the 802.11b standard (31..1023)");
}

}  // namespace

Ns3Config parse_ns3_config(const Settings& s) {
  Ns3Config c;
  (void)s.get_string("model", "");  // the registry's key; harmless when absent
  c.wifi_mode = dsss_mode(s);
  c.preamble_detection = s.get_bool("preamble_detection", true);

  const std::string prop = s.get_choice("propagation", "log-distance", {"log-distance", "friis", "fixed"});
  c.propagation = prop == "friis" ? Ns3Propagation::Friis : Ns3Propagation::LogDistance;
  if (prop == "fixed" && !s.has("fixed_rss_dbm")) s.fail("propagation", "'fixed' needs fixed_rss_dbm");
  if (s.has("fixed_rss_dbm")) c.propagation = Ns3Propagation::Fixed;

  const std::string routing = s.get_choice("routing", "none", {"none", "olsr", "aodv", "dsdv"});
  if (routing == "olsr") c.routing = Ns3Routing::Olsr;
  if (routing == "aodv") c.routing = Ns3Routing::Aodv;
  if (routing == "dsdv") c.routing = Ns3Routing::Dsdv;

  const std::string arp = s.get_choice("arp", "auto", {"auto", "static", "dynamic"});
  c.static_arp = arp == "static" || (arp == "auto" && c.routing == Ns3Routing::None);
  c.pcap = s.get_bool("pcap", false);
  c.pcap_dir = s.get_string("pcap_dir", "");  // always read: the engine passes the run folder
  if (c.pcap && c.pcap_dir.empty()) s.fail("pcap", "pcap: true needs pcap_dir");
  c.loss_timeout_s = s.get_double_in("loss_timeout_s", 30.0, 0.001, 1e6);
  c.tx_jitter_s = s.get_double_in("tx_jitter_s", 0.0, 0.0, 1.0);
  reject_unsupported(s);

  for (const auto& t : kTypedAttributes) {
    // propagation keys of another model stay unread, so reject_unused() reports them
    if (!s.has(t.key) || (t.propagation[0] != '\0' && prop != t.propagation)) continue;
    c.defaults.push_back({t.ns3_name, typed_value(s, t), t.key, true});
  }
  const size_t typed_count = c.defaults.size();
  for (const auto& [name, value] : s.subtree("attributes")) {
    const std::string key = "attributes." + name;
    if (name.rfind("ns3::", 0) != 0 || name.find("::", 5) == std::string::npos)
      s.fail(key, "expected an ns-3 attribute name like ns3::WifiPhy::RxGain");
    for (size_t i = 0; i < typed_count; ++i)
      if (c.defaults[i].name == name) s.fail(key, "also set by '" + c.defaults[i].key + "': set only one");
    c.defaults.push_back({name, value.text, key, false});
  }
  s.reject_unused();
  return c;
}

}  // namespace skyweave::net_ns3

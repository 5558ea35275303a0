#include "ns3_config.hpp"

#include <cmath>
#include <cstdio>

namespace skyweave::net_ns3 {
namespace {

// 802.11b DSSS/HR-DSSS mode names (never OFDM: ConstantRateWifiManager's OfdmRate6Mbps default aborts on 802.11b).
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
  bool wifi_only;           // an 802.11 PHY/MAC attribute: rejected with radio: 802.15.4
};
constexpr TypedAttribute kTypedAttributes[] = {
    {"tx_power_dbm", "ns3::WifiPhy::TxPowerStart", Unit::Double, -50, 50, "", true},
    {"tx_power_dbm", "ns3::WifiPhy::TxPowerEnd", Unit::Double, -50, 50, "", true},
    {"tx_gain_db", "ns3::WifiPhy::TxGain", Unit::Double, -100, 100, "", true},
    {"rx_gain_db", "ns3::WifiPhy::RxGain", Unit::Double, -100, 100, "", true},
    {"noise_figure_db", "ns3::WifiPhy::RxNoiseFigure", Unit::Double, 0, 50, "", true},
    {"rx_sensitivity_dbm", "ns3::WifiPhy::RxSensitivity", Unit::Double, -200, 0, "", true},
    {"cca_ed_threshold_dbm", "ns3::WifiPhy::CcaEdThreshold", Unit::Double, -200, 0, "", true},
    {"cca_sensitivity_dbm", "ns3::WifiPhy::CcaSensitivity", Unit::Double, -200, 0, "", true},
    {"preamble_min_rssi_dbm", "ns3::ThresholdPreambleDetectionModel::MinimumRssi", Unit::Double, -200, 0, "", true},
    {"preamble_snr_threshold_db", "ns3::ThresholdPreambleDetectionModel::Threshold", Unit::Double, -50, 50, "", true},
    {"exponent", "ns3::LogDistancePropagationLossModel::Exponent", Unit::Double, 0, 10, "log-distance", false},
    {"reference_distance_m", "ns3::LogDistancePropagationLossModel::ReferenceDistance", Unit::Double, 1e-3, 1e4,
     "log-distance", false},
    {"reference_loss_db", "ns3::LogDistancePropagationLossModel::ReferenceLoss", Unit::Double, -100, 300,
     "log-distance", false},
    {"frequency_hz", "ns3::FriisPropagationLossModel::Frequency", Unit::Double, 1e6, 1e12, "friis", false},
    {"system_loss", "ns3::FriisPropagationLossModel::SystemLoss", Unit::Double, 1, 1e6, "friis", false},
    {"min_loss_db", "ns3::FriisPropagationLossModel::MinLoss", Unit::Double, 0, 300, "friis", false},
    {"fixed_rss_dbm", "ns3::FixedRssLossModel::Rss", Unit::Double, -200, 50, "", false},
    {"queue_limit_packets", "ns3::WifiMacQueue::MaxSize", Unit::Packets, 1, 1e6, "", true},
    {"queue_max_delay_ms", "ns3::WifiMacQueue::MaxDelay", Unit::Milliseconds, 0.001, 1e7, "", true},
    {"retry_limit", "ns3::WifiRemoteStationManager::MaxSsrc", Unit::Count, 1, 1000, "", true},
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

// 802.15.4 (lr-wpan): O-QPSK 250 kb/s at 2.4 GHz on channel 11..26, no IP, so no routing and no ARP.
static void parse_lrwpan(const Settings& s, Ns3Config& c) {
  for (const char* k : {"rate", "preamble_detection", "arp"})
    if (s.has(k)) s.fail(k, "only for radio: wifi (802.15.4 runs at 250 kb/s with its own PHY)");
  if (s.get_choice("routing", "none", {"none", "olsr", "aodv", "dsdv"}) != "none")
    s.fail("routing", "radio: 802.15.4 carries skyweave packets in MAC frames without IP: routing must be none");
  c.lrwpan_channel = static_cast<int>(s.get_int("channel", 11));
  if (c.lrwpan_channel < 11 || c.lrwpan_channel > 26) s.fail("channel", "802.15.4 channels at 2.4 GHz are 11..26");
  c.lrwpan_tx_power_dbm = s.get_double_in("tx_power_dbm", 0.0, -50, 30);
}

double lrwpan_centre_frequency_hz(int channel) { return (2405.0 + 5.0 * (channel - 11)) * 1e6; }

namespace {

void parse_radio(const Settings& s, Ns3Config& c) {
  const std::string radio = s.get_choice("radio", "wifi", {"wifi", "802.15.4"});
  c.radio = radio == "802.15.4" ? Ns3Radio::LrWpan : Ns3Radio::Wifi;
  if (c.radio == Ns3Radio::Wifi) {
    c.wifi_mode = dsss_mode(s);
    c.preamble_detection = s.get_bool("preamble_detection", true);
    if (s.has("channel")) s.fail("channel", "only for radio: 802.15.4");
  } else {
    parse_lrwpan(s, c);
  }
}

/// Returns the `propagation` key's value (its model's own keys are read later, in add_typed_defaults).
std::string parse_propagation(const Settings& s, Ns3Config& c) {
  const std::string prop = s.get_choice("propagation", "log-distance", {"log-distance", "friis", "fixed"});
  c.propagation = prop == "friis" ? Ns3Propagation::Friis : Ns3Propagation::LogDistance;
  if (prop == "fixed" && !s.has("fixed_rss_dbm")) s.fail("propagation", "'fixed' needs fixed_rss_dbm");
  if (s.has("fixed_rss_dbm")) c.propagation = Ns3Propagation::Fixed;
  return prop;
}

void parse_routing_and_arp(const Settings& s, Ns3Config& c) {
  const bool wifi = c.radio == Ns3Radio::Wifi;
  const std::string routing = wifi ? s.get_choice("routing", "none", {"none", "olsr", "aodv", "dsdv"}) : "none";
  if (routing == "olsr") c.routing = Ns3Routing::Olsr;
  if (routing == "aodv") c.routing = Ns3Routing::Aodv;
  if (routing == "dsdv") c.routing = Ns3Routing::Dsdv;
  const std::string arp = wifi ? s.get_choice("arp", "auto", {"auto", "static", "dynamic"}) : "static";
  c.static_arp = arp == "static" || (arp == "auto" && c.routing == Ns3Routing::None);
}

void add_typed_defaults(const Settings& s, const std::string& prop, Ns3Config& c) {
  const bool wifi = c.radio == Ns3Radio::Wifi;
  for (const auto& t : kTypedAttributes) {
    // propagation keys of another model stay unread, so reject_unused() reports them
    if (!s.has(t.key) || (t.propagation[0] != '\0' && prop != t.propagation)) continue;
    if (!wifi && t.wifi_only) {
      if (std::string(t.key) == "tx_power_dbm") continue;  // the 802.15.4 PHY takes it as a PSD, read above
      s.fail(t.key, "only for radio: wifi (an 802.11 PHY/MAC setting)");
    }
    c.defaults.push_back({t.ns3_name, typed_value(s, t), t.key, true});
  }
  // Friis defaults to 5.15 GHz in ns-3: use the 802.15.4 channel's own frequency unless one is given
  if (!wifi && c.propagation == Ns3Propagation::Friis && !s.has("frequency_hz"))
    c.defaults.push_back({"ns3::FriisPropagationLossModel::Frequency",
                          format_double(lrwpan_centre_frequency_hz(c.lrwpan_channel)), "channel", true});
}

/// `attributes.<ns3::Type::Attribute>` keys, after the typed ones (which they may not repeat).
void add_attribute_defaults(const Settings& s, Ns3Config& c) {
  const size_t typed_count = c.defaults.size();
  for (const auto& [name, value] : s.subtree("attributes")) {
    const std::string key = "attributes." + name;
    if (name.rfind("ns3::", 0) != 0 || name.find("::", 5) == std::string::npos)
      s.fail(key, "expected an ns-3 attribute name like ns3::WifiPhy::RxGain");
    for (size_t i = 0; i < typed_count; ++i)
      if (c.defaults[i].name == name) s.fail(key, "also set by '" + c.defaults[i].key + "': set only one");
    c.defaults.push_back({name, value.text, key, false});
  }
}

}  // namespace

Ns3Config parse_ns3_config(const Settings& settings) {
  KeyUse use;  // this parse is the settings' one validation pass
  const Settings s = settings.tracked_by(use);
  Ns3Config c;
  (void)s.get_string("model", "");  // the registry's key; harmless when absent
  parse_radio(s, c);
  const std::string prop = parse_propagation(s, c);
  parse_routing_and_arp(s, c);
  c.pcap = s.get_bool("pcap", false);
  c.loss_timeout_s = s.get_double_in("loss_timeout_s", 30.0, 0.001, 1e6);
  c.tx_jitter_s = s.get_double_in("tx_jitter_s", 0.0, 0.0, 1.0);
  reject_unsupported(s);
  add_typed_defaults(s, prop, c);
  add_attribute_defaults(s, c);
  s.reject_unused();
  return c;
}

}  // namespace skyweave::net_ns3

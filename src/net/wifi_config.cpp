#include "skyweave/net/wifi_model.hpp"

namespace skyweave::net {
namespace {

void reject_if_set(const Settings& s, const std::string& key, const std::string& propagation) {
  if (s.has(key)) s.fail(key, "does not apply to propagation '" + propagation + "'");
}

}  // namespace

WifiConfig wifi_config_from_settings(const Settings& s) {
  WifiConfig c;
  PropagationConfig& p = c.propagation;
  const std::string prop = s.get_choice("propagation", "log-distance", {"log-distance", "friis"});
  if (prop == "log-distance") {
    p.kind = PropagationKind::LogDistance;
    p.exponent = s.get_double_in("exponent", p.exponent, 0.0, 10.0);
    p.reference_distance_m = s.get_double_in("reference_distance_m", p.reference_distance_m, 1e-3, 1e6);
    p.reference_loss_db = s.get_double_in("reference_loss_db", p.reference_loss_db, -100.0, 300.0);
    for (const char* k : {"frequency_hz", "system_loss", "min_loss_db"}) reject_if_set(s, k, prop);
  } else {
    p.kind = PropagationKind::Friis;
    p.frequency_hz = s.get_double_in("frequency_hz", p.frequency_hz, 1e6, 1e12);
    p.system_loss = s.get_double_in("system_loss", p.system_loss, 1e-6, 1e6);
    p.min_loss_db = s.get_double_in("min_loss_db", p.min_loss_db, -100.0, 300.0);
    for (const char* k : {"exponent", "reference_distance_m", "reference_loss_db"}) reject_if_set(s, k, prop);
  }
  if (s.has("fixed_rss_dbm")) c.fixed_rss_dbm = s.get_double_in("fixed_rss_dbm", 0.0, -300.0, 100.0);
  c.tx_power_dbm = s.get_double_in("tx_power_dbm", c.tx_power_dbm, -100.0, 100.0);
  c.tx_gain_db = s.get_double_in("tx_gain_db", c.tx_gain_db, -100.0, 100.0);
  c.rx_gain_db = s.get_double_in("rx_gain_db", c.rx_gain_db, -100.0, 100.0);
  c.noise_figure_db = s.get_double_in("noise_figure_db", c.noise_figure_db, 0.0, 50.0);
  c.noise_bandwidth_hz = s.get_double_in("noise_bandwidth_mhz", 20.0, 0.001, 1000.0) * 1e6;

  const std::string rate = s.get_string("rate", "1");
  const auto parsed = parse_dsss_rate(rate);
  if (!parsed) s.fail("rate", "'" + rate + "' is not an 802.11b DSSS rate (1, 2, 5.5, 11 or DsssRate1Mbps ... DsssRate11Mbps)");
  c.rate = *parsed;

  const long long header = s.get_int("header_bytes", static_cast<long long>(c.header_bytes));
  if (header < 0 || header > 65000) s.fail("header_bytes", "must be in [0, 65000]");
  c.header_bytes = static_cast<size_t>(header);

  c.preamble_detection = s.get_bool("preamble_detection", c.preamble_detection);
  c.preamble_min_rssi_dbm = s.get_double_in("preamble_min_rssi_dbm", c.preamble_min_rssi_dbm, -300.0, 100.0);
  c.preamble_snr_threshold_db = s.get_double_in("preamble_snr_threshold_db", c.preamble_snr_threshold_db, -100.0, 100.0);
  c.rx_sensitivity_dbm = s.get_double_in("rx_sensitivity_dbm", c.rx_sensitivity_dbm, -300.0, 100.0);
  c.cca_ed_threshold_dbm = s.get_double_in("cca_ed_threshold_dbm", c.cca_ed_threshold_dbm, -300.0, 100.0);
  c.cca_sensitivity_dbm = s.get_double_in("cca_sensitivity_dbm", c.cca_sensitivity_dbm, -300.0, 100.0);

  const long long queue_limit = s.get_int("queue_limit_packets", 500);
  if (queue_limit < 1 || queue_limit > 10000000) s.fail("queue_limit_packets", "must be in [1, 10000000]");
  c.queue_limit_packets = static_cast<size_t>(queue_limit);
  c.queue_max_delay = Duration::from_seconds(s.get_double_in("queue_max_delay_ms", 500.0, 0.0, 3.6e6) * 1e-3);
  c.ack_rate = s.get_choice("ack_rate", "data", {"data", "basic"}) == "basic" ? AckRate::Basic1And2 : AckRate::SameAsData;
  const long long retry = s.get_int("retry_limit", c.retry_limit);
  if (retry < 1 || retry > 255) s.fail("retry_limit", "must be in [1, 255]");
  c.retry_limit = static_cast<int>(retry);
  const long long cw_min = s.get_int("cw_min", c.cw_min);
  const long long cw_max = s.get_int("cw_max", c.cw_max);
  if (cw_min < 0 || cw_min > 65535) s.fail("cw_min", "must be in [0, 65535]");
  if (cw_max < cw_min || cw_max > 65535) s.fail("cw_max", "must be in [cw_min, 65535]");
  c.cw_min = static_cast<uint32_t>(cw_min);
  c.cw_max = static_cast<uint32_t>(cw_max);
  return c;
}

}  // namespace skyweave::net

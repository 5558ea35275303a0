#pragma once
// Built-in 802.11b ad-hoc network ("wifi"), calibrated to ns-3.37 YANS 802.11b without needing ns-3:
// log-distance/Friis (or fixed-RSS) propagation, DSSS chunk-wise SINR error model, preamble detection, CCA,
// DCF with backoff, ACK/retry for unicast, per-node MAC queue. A small discrete-event simulator inside the model
// runs in advance_to(); randomness only from "net/wifi/backoff"[node id] and "net/wifi/rx"[receiver id].
// Settings keys (under `network:`) are listed on WifiConfig's fields.
#include <memory>
#include <optional>

#include "skyweave/core/rng.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/net/dsss_rate.hpp"
#include "skyweave/net/network_model.hpp"
#include "skyweave/net/propagation.hpp"
#include "skyweave/net/wifi_airtime.hpp"

namespace skyweave::net {

struct WifiConfig {
  // propagation: log-distance|friis; exponent, reference_distance_m, reference_loss_db (log-distance);
  // frequency_hz, system_loss, min_loss_db (friis)
  PropagationConfig propagation;
  std::optional<double> fixed_rss_dbm;  // fixed_rss_dbm: every link receives this (+ rx gain), like FixedRssLossModel
  double tx_power_dbm = 16.0206;        // tx_power_dbm
  double tx_gain_db = 0.0;              // tx_gain_db
  double rx_gain_db = 0.0;              // rx_gain_db
  double noise_figure_db = 7.0;         // noise_figure_db
  double noise_bandwidth_hz = 20e6;     // noise_bandwidth_mhz: 20 = ns-3.37, 22 = Pei-Henderson convention
  DsssRate rate = DsssRate::k1Mbps;     // rate: 1, 2, 5.5, 11 or DsssRate11Mbps...; data and broadcast rate
  // header_bytes: bytes in front of the application payload in each UDP datagram. 22 = the ns-3 backend's wire
  // header (src/net_ns3/README.md), so a packet goes on the air as the same frame with either model; 0 = the
  // packet size is the UDP payload (as in the Pei-Henderson tables).
  size_t header_bytes = 22;
  bool preamble_detection = true;       // preamble_detection: ns-3 threshold model on/off
  double preamble_min_rssi_dbm = -82.0; // preamble_min_rssi_dbm
  double preamble_snr_threshold_db = 4.0;  // preamble_snr_threshold_db
  double rx_sensitivity_dbm = -101.0;   // rx_sensitivity_dbm: signals below this + 0.41 dB are not even interference
  double cca_ed_threshold_dbm = -62.0;  // cca_ed_threshold_dbm: total energy that makes the medium busy
  double cca_sensitivity_dbm = -82.0;   // cca_sensitivity_dbm: one 802.11 signal this strong makes it busy
  size_t queue_limit_packets = 500;     // queue_limit_packets
  Duration queue_max_delay = Duration::ms(500);  // queue_max_delay_ms
  AckRate ack_rate = AckRate::SameAsData;  // ack_rate: data (ns-3.37) | basic (1 Mb/s for 1 Mb/s data, else 2 Mb/s)
  int retry_limit = 7;                  // retry_limit: transmissions of a unicast frame before it is dropped (MaxSsrc)
  uint32_t cw_min = 31;                 // cw_min
  uint32_t cw_max = 1023;               // cw_max
};

/// Reads the keys above (does not call reject_unused); ConfigError on bad values.
WifiConfig wifi_config_from_settings(const Settings& settings);

/// The model; `streams` is copied.
std::unique_ptr<NetworkModel> make_wifi_model(const WifiConfig& config, const RngStreams& streams);

}  // namespace skyweave::net

#pragma once
// Typed configuration of the ns-3 backend, parsed once from the `network:` settings (no ns-3 here).
// Keys (all optional; the shared ones mean the same as for the built-in "wifi" model):
//   radio: wifi|802.15.4 (default wifi). 802.15.4 = ns-3's lr-wpan (2.4 GHz O-QPSK, 250 kb/s, unslotted
//     CSMA/CA, ACKed unicast with 3 retries) carrying skyweave packets directly in MAC frames: no IP, so
//     routing must be none and the wifi-only keys (rate, preamble_detection, arp, 802.11 PHY/MAC attributes)
//     are errors; extra keys channel: 11..26 (default 11) and tx_power_dbm (default 0). Payload + 22-byte
//     wire header must fit one frame (<= 105 bytes of application data).
//   rate: 1|2|5.5|11 (or DsssRate1Mbps...)  DSSS rate for data, control and broadcast frames (default 1)
//   preamble_detection: bool     ns-3's -82 dBm / 4 dB preamble gate (default true, as ns-3's helper)
//   propagation: log-distance|friis|fixed (default log-distance, as YansWifiChannelHelper::Default());
//     fixed_rss_dbm given => fixed (FixedRssLossModel)
//   routing: none|olsr|aodv|dsdv (default none: direct links only)
//   arp: auto|static|dynamic (default auto = static with routing none, dynamic with a routing protocol).
//     static: every ARP cache holds all MAVs' addresses (no ARP frames, like the built-in model). dynamic:
//     ns-3's ARP, whose unanswered resolutions mark the neighbour dead and drop every packet to it for
//     ArpCache::DeadTimeout = 100 s (node-to-node lost whole stops to it); but ns-3's AODV needs it (with
//     static entries end-to-end AODV delivered 15 of 252 packets instead of 246: it finds broken links
//     through the ARP cache)
//   pcap: bool  radiotap pcap files <run folder>/ns3-<node>-0.pcap (the folder is the engine's, not a key)
//   loss_timeout_s: packets not received this long after sending are recorded lost (default 30)
//   tx_jitter_s: each send is delayed by a uniform [0, tx_jitter_s) draw from stream "net/ns3/jitter"
//     (default 0: the send happens at the submit time, so MAVs submitting in the same tick collide)
//   Keys that are ns-3 attribute defaults (unset = ns-3's value), see kTypedAttributes in ns3_config.cpp:
//     tx_power_dbm tx_gain_db rx_gain_db noise_figure_db rx_sensitivity_dbm cca_ed_threshold_dbm
//     cca_sensitivity_dbm preamble_min_rssi_dbm preamble_snr_threshold_db exponent reference_distance_m
//     reference_loss_db frequency_hz system_loss min_loss_db fixed_rss_dbm queue_limit_packets
//     queue_max_delay_ms retry_limit; noise_bandwidth_mhz may only be 20 (ns-3.37's DSSS noise width),
//     header_bytes only 22 (the wire header, as the built-in model's default)
//   attributes.<ns3::Type::Attribute>: value   any other construction-time ns-3 attribute default
#include <string>
#include <vector>

#include "skyweave/core/settings.hpp"

namespace skyweave::net_ns3 {

enum class Ns3Radio { Wifi, LrWpan };
enum class Ns3Routing { None, Olsr, Aodv, Dsdv };
enum class Ns3Propagation { LogDistance, Friis, Fixed };

/// One Config::SetDefault call.
struct Ns3Attribute {
  std::string name;  // e.g. "ns3::WifiPhy::RxGain"
  std::string value;
  std::string key;         // settings key it came from, for error messages
  bool generated = false;  // value formatted by us from a typed key (already range-checked)
};

struct Ns3Config {
  Ns3Radio radio = Ns3Radio::Wifi;
  int lrwpan_channel = 11;            // radio: 802.15.4 only
  double lrwpan_tx_power_dbm = 0.0;   // radio: 802.15.4 only (LrWpanPhy's default)
  std::string wifi_mode = "DsssRate1Mbps";
  bool preamble_detection = true;
  Ns3Propagation propagation = Ns3Propagation::LogDistance;
  Ns3Routing routing = Ns3Routing::None;
  bool static_arp = true;  // arp: auto resolves to static without routing
  bool pcap = false;
  std::string pcap_dir;  // not a settings key: the run folder, from make_ns3_network_model's caller
  double loss_timeout_s = 30.0;
  double tx_jitter_s = 0.0;
  std::vector<Ns3Attribute> defaults;  // typed keys first, then `attributes.` in key order
};

/// Reads every key above through its own KeyUse, then rejects the keys it did not read. Throws ConfigError.
Ns3Config parse_ns3_config(const Settings& settings);

/// Centre frequency of 2.4 GHz 802.15.4 channel 11..26.
double lrwpan_centre_frequency_hz(int channel);

}  // namespace skyweave::net_ns3

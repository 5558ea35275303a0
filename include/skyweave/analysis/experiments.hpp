#pragma once
// Figures and tables of the paper's network experiments, computed from finished run folders.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "skyweave/analysis/run_data.hpp"

namespace skyweave::analysis {

/// One row of link.csv: one stop of the node-to-node sender.
struct LinkStop {
  std::string model;
  std::string rate;
  std::string variant;  // "unicast" (packet success with MAC retries) or "broadcast" (per-frame reception)
  int stop = 0;
  double distance_m = 0;
  double mean_rss_dbm = 0;  // NaN when no packet carried an RSS
  uint64_t sent = 0;
  uint64_t received = 0;
};

/// Groups the sender's probes by the stops it logged (stop_begin/stop_end). The sender is the MAV that
/// logged them; the receiver is the probes' destination.
std::vector<LinkStop> analyse_link(const RunData& run);
void write_link_csv(const std::string& path, const std::vector<LinkStop>& rows);

/// Mean RSS (dBm) at which success first falls to `share` (0..1) as the RSS falls, interpolated linearly between
/// the two stops around the crossing; NaN when the stops do not span it. `rows` are one curve (model, rate, variant).
double rss_at_success_dbm(std::vector<LinkStop> rows, double share);

/// The node-to-node part of docs/fidelity.md: per curve the 50 % / 90 % RSS thresholds against plain ns-3.37 and
/// the success at the stop nearest 45 m (plain ns-3.37's per-stop figures at 11 Mb/s), as Markdown.
std::string link_fidelity_markdown(const std::vector<LinkStop>& rows);

struct EndToEnd {
  std::string routing;
  double active_s = 0;               // first to last data packet sent
  uint64_t sent = 0, received = 0;
  double app_tx_bytes_per_s = 0;     // application bytes sent by the source (Table 5, transmitted)
  double app_rx_bytes_per_s = 0;     // application bytes received by the destination (Table 5, received)
  double mac_tx_data_bytes_per_s = 0;  // data bytes the source put on the air incl. retries (0 if unknown)
  std::vector<double> delays_s;      // sorted; lost packets are not in it
  struct Bin {
    double t_s;
    uint64_t sent, received;
  };
  std::vector<Bin> per_second;
  std::vector<TrafficRow> traffic;
  std::map<std::pair<std::string, MavId>, uint64_t> losses;  // (loss reason, MAV where dropped) -> packets
  /// Delay of delivered packets at quantile q in [0, 1] (nearest rank below); NaN when none arrived.
  double delay_quantile_s(double q) const;
};

EndToEnd analyse_end_to_end(const RunData& run, MavId src, MavId dst);
/// Writes throughput.csv, timeseries.csv, overhead.csv, delay_cdf.csv and losses.csv into `dir` (prefix names the case).
void write_end_to_end(const std::string& dir, const std::string& prefix, const EndToEnd& e);

}  // namespace skyweave::analysis

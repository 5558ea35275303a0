#pragma once
// The data of a run report (skyweave report): what the page plots, extracted from a run folder and thinned so that
// a 1000-MAV run stays small, without dropping extremes.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "skyweave/analysis/run_data.hpp"
#include "skyweave/analysis/telemetry_data.hpp"

namespace skyweave::analysis {

/// Indices to keep of a series shown at about max_points: all of them when the series is that short, else the first
/// and the last point and, in each of (max_points - 2) / 2 equal runs of indices, the smallest and the largest value
/// (min-max decimation: a peak or a dip is never thinned away). Increasing, no repeats. NaN values are never chosen
/// as extremes. max_points >= 4.
std::vector<size_t> keep_extremes(const std::vector<double>& v, size_t max_points);

/// The delay CDF over every packet sent: lost packets count as infinitely late, so the curve ends at the delivery
/// ratio, not at 1. Points at most about max_points, always including the first and the last delivered packet.
struct DelayCdf {
  std::vector<double> delay_s;   // increasing
  std::vector<double> fraction;  // share of all sent packets delivered within delay_s
  uint64_t sent = 0, delivered = 0;
};
DelayCdf delay_cdf(const std::vector<PacketRow>& packets, size_t max_points);

/// What each MAV sent and received: application packets from packets.csv, and what it put on the air from
/// traffic.csv when the network model counts it (has_air).
struct MavTraffic {
  MavId mav = 0;
  uint64_t app_sent = 0, app_received = 0, app_sent_bytes = 0, app_received_bytes = 0;
  bool has_air = false;
  uint64_t data_tx_bytes = 0, routing_tx_bytes = 0, data_tx_packets = 0, routing_tx_packets = 0;
};
/// One entry per MAV that appears in packets.csv or traffic.csv, by increasing id.
std::vector<MavTraffic> per_mav_traffic(const RunData& run);

/// Packets sent and delivered in equal-width bins of one packet quantity (distance, RSS, send time).
struct DeliveryBins {
  std::vector<double> center;
  std::vector<uint64_t> sent, delivered;
  uint64_t unbinned = 0;  // packets without the quantity (no RSS on a lost packet, say)
};
/// Bins of width_ starting at floor(min / width) * width; `value` returns NaN for a packet without the quantity.
DeliveryBins delivery_bins(const std::vector<PacketRow>& packets, const std::function<double(const PacketRow&)>& value,
                           double width);

/// The page's data as one JSON document (see web/report/src/main.js for how it is drawn).
std::string report_json(const RunData& run, const Telemetry& telemetry);

}  // namespace skyweave::analysis

#pragma once
// Reading a finished run folder back (events.csv, packets.csv, summary.json, traffic.csv) for analysis.
// Malformed files raise ConfigError naming file and line.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/core/ids.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::analysis {

struct EventRow {
  double time_s = 0;
  MavId mav = 0;
  std::string event;
  std::string detail;
};

struct PacketRow {
  uint64_t packet_id = 0;
  MavId src = 0, dst = 0;
  size_t size_bytes = 0;
  double tx_time_s = 0;
  std::optional<double> rx_time_s;
  double distance_m = 0;
  std::optional<double> rss_dbm;
  std::optional<int> hops;
  std::string loss;  // loss reason name, "" when delivered or not recorded
  MavId lost_at = 0;
};

/// One telemetry.csv row (the columns a replay needs).
struct TelemetrySample {
  double time_s = 0;
  MavId mav = 0;
  double lat_deg = 0, lon_deg = 0;
  double rel_alt_m = 0;
  double vn_m_s = 0, ve_m_s = 0, vd_m_s = 0;
  std::string mode;
  bool armed = false;
  double battery_v = 0;  // 0 where telemetry.csv has no battery_v column (runs before the energy model)
};

struct TrafficRow {
  MavId mav = 0;
  uint64_t data_tx_bytes = 0, routing_tx_bytes = 0, data_tx_packets = 0, routing_tx_packets = 0;
};

struct RunData {
  std::string dir;
  std::string scenario;
  std::map<std::string, std::string> network;  // network settings as given in the scenario
  double sim_time_s = 0;
  std::vector<EventRow> events;
  std::vector<PacketRow> packets;
  std::vector<TrafficRow> traffic;  // empty when the model has no counters
};

/// Loads a run folder. Throws ConfigError on missing or malformed files.
RunData load_run(const std::string& dir);

/// Reads a run folder's telemetry.csv, in file order (time, then MAV id). Throws ConfigError naming file and line.
std::vector<TelemetrySample> load_telemetry_rows(const std::string& dir);

/// Splits one CSV line (RFC 4180 quoting).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace skyweave::analysis

#pragma once
// Writes a run's outputs as the run goes: events.csv, telemetry.csv, packets.csv (flushed every
// simulated second, so a crash loses at most the last moments) and summary.json at the end.
// Numbers have fixed precision (printf's "%.Nf" text, csv_line.hpp), so identical runs give byte-identical files.
#include <array>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "csv_line.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/core/ids.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/engine/run_observer.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::engine {

struct TelemetryRow {
  MavId mav = 0;
  GeoPoint position;
  double rel_alt_m = 0;
  Vec3 velocity_ned_m_s = Vec3::Zero();
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  std::string mode;
  bool armed = false;
  // the sensors (docs/scenario-format.md "telemetry.csv"): battery current, energy drawn since boot, barometric
  // pressure, ground speed (horizontal, VFR_HUD.groundspeed) and battery voltage
  double current_a = 0, energy_j = 0, pressure_pa = 0, speed_m_s = 0, battery_v = 0;
};

class CsvFile {
 public:
  CsvFile(const std::string& path, const char* header);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  std::FILE* get() { return f_; }
  void flush() { std::fflush(f_); }

 private:
  std::FILE* f_ = nullptr;
};

class Recorder {
 public:
  /// `via_column`: packets.csv gets a last column `via` (sim | bridge), for runs with bridged MAVs only, so the
  /// files of every other run keep their columns.
  explicit Recorder(const std::string& out_dir, bool via_column = false);

  void event(SimTime t, MavId mav, const std::string& kind, const std::string& detail);
  void telemetry(SimTime t, const TelemetryRow& row);
  /// Rows formatted by format_telemetry, written as they are (the engine formats them on the worker pool).
  void telemetry_rows(std::string_view rows) { std::fwrite(rows.data(), 1, rows.size(), telemetry_.get()); }
  /// `bridged`: the packet travelled over a MAV's real UDP bridge, not the network model.
  void packet(const net::PacketRecord& r, bool bridged = false);
  /// Called once per tick; flushes files once per simulated second.
  void maybe_flush(SimTime t);
  void flush_all();
  /// A run observer's snapshot being filled: every event and packet recorded from now on is copied into it too
  /// (up to its limits). Null stops the copies.
  void copy_into(RunSnapshot* pending) { pending_ = pending; }

  struct MavSummary {
    std::map<std::string, std::vector<double>> event_times_s;  // kind -> times
    /// The mission's results (agent::Lu::result) in the order first reported.
    std::vector<std::pair<std::string, std::variant<double, std::string>>> results;
  };
  /// Records a mission result for summary.json (a key reported again replaces its value in place).
  void result(MavId mav, const std::string& key, std::variant<double, std::string> value);
  std::map<MavId, MavSummary>& mav_summaries() { return mavs_; }
  uint64_t packets_recorded() const { return packet_rows_; }
  uint64_t packets_delivered() const { return delivered_rows_; }
  /// Lost packet records by loss reason name (reasons that occurred only).
  std::map<std::string, uint64_t> losses() const;

 private:
  void copy_packet(const net::PacketRecord& r);

  CsvFile events_;
  CsvFile telemetry_;
  CsvFile packets_;
  CsvLine line_;  // the row being built (telemetry and packets)
  SimTime last_flush_;
  bool via_column_;
  RunSnapshot* pending_ = nullptr;
  std::map<MavId, MavSummary> mavs_;
  uint64_t packet_rows_ = 0;
  uint64_t delivered_rows_ = 0;
  std::array<uint64_t, net::kLossReasonCount> losses_{};  // by LossReason: counted per record, named at the end
};

/// One telemetry.csv row, '\n' included, into `l`: touches nothing else, so any thread may format rows.
void format_telemetry(CsvLine& l, SimTime t, const TelemetryRow& r);

/// Quotes a CSV field when it contains a comma, quote or newline.
std::string csv_field(const std::string& s);

}  // namespace skyweave::engine

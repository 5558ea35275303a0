#pragma once
// Reading a run folder's telemetry.csv back, per MAV, with positions on the local east/north plane.
#include <map>
#include <string>
#include <vector>

#include "skyweave/core/ids.hpp"

namespace skyweave::analysis {

/// One MAV's telemetry, one entry per row, in time order.
struct MavTrack {
  std::vector<double> t_s, east_m, north_m, rel_alt_m, speed_m_s;
  /// Numeric columns beyond the base set (current_a, energy_j, ...), by column name; NaN where a row left it empty.
  std::map<std::string, std::vector<double>> extra;
};

struct Telemetry {
  std::vector<std::string> extra_columns;  // in file order
  std::map<MavId, MavTrack> mavs;
};

/// Reads <dir>/telemetry.csv by its header's column names (time_s, mav, lat_deg, lon_deg, alt_m, rel_alt_m, vn_m_s,
/// ve_m_s, vd_m_s are required). East/north are metres from the first row's position; speed is the norm of the
/// NED velocity. Throws ConfigError naming file, line and column on a missing file, column or malformed value.
Telemetry load_telemetry(const std::string& dir);

}  // namespace skyweave::analysis

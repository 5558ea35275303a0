#pragma once
// Flight segments of the single-MAV "take off to 5 m, 5 m east, hold, LAND" mission, measured from a finished run
// folder (events.csv and telemetry.csv) with fixed definitions, and compared with ArduCopter SITL's figures for the
// same mission (docs/fidelity.md, scripts/fidelity). Malformed or incomplete runs raise ConfigError.
#include <string>
#include <vector>

#include "skyweave/core/ids.hpp"

namespace skyweave::analysis {

/// One telemetry.csv sample of one MAV, positions relative to its first sample (north/east metres).
struct TrackPoint {
  double time_s = 0;
  double north_m = 0, east_m = 0, rel_alt_m = 0;
  double climb_m_s = 0;  // up = -vd
};

/// The MAV's samples in time order.
std::vector<TrackPoint> load_track(const std::string& run_dir, MavId mav);

/// What the mission flew: take-off altitude and the horizontal step (east), for the step responses.
struct FlightTargets {
  double altitude_m = 5.0;
  double east_m = 5.0;
};

/// Every measured figure of one flight (seconds, metres, m/s).
struct FlightFigures {
  double arm_to_liftoff_s = 0, liftoff_to_4_5_s = 0, land_to_touchdown_s = 0, touchdown_to_disarm_s = 0;
  double climb_peak_m_s = 0;    // largest climb rate from lift-off to LAND
  double descent_rate_m_s = 0;  // LAND's mean descent rate from 4 m to 1 m
  double climb_rise_s = 0, climb_overshoot_m = 0;  // 10 % -> 90 % of the take-off altitude; peak above it
  double east_rise_s = 0, east_overshoot_m = 0;    // 10 % -> 90 % of the east step; peak beyond it
  double hold_error_m = 0;                         // largest 3-D distance from the hold point, 5 s into the hold
  double descent_rise_s = 0;                       // LAND: 90 % -> 10 % of the take-off altitude
};

FlightFigures measure_flight(const std::string& run_dir, MavId mav, const FlightTargets& targets);

/// One row of the comparison: a figure, how it is measured, ArduCopter SITL's value and the accepted band.
struct FidelityRow {
  std::string segment, definition;
  double skyweave = 0;
  double sitl = 0;          // NaN: SITL figure not recorded (reported, not checked)
  std::string unit;
  double rel_tolerance = 0;  // |skyweave / sitl - 1| <= rel_tolerance, when > 0
  double abs_tolerance = 0;  // |skyweave - sitl| <= abs_tolerance, when > 0 (small figures such as overshoots)
  bool upper_bound = false;  // sitl is a limit: skyweave <= sitl
  bool within() const;
  double ratio() const;  // skyweave / sitl (NaN without a SITL figure)
};

/// The table of docs/fidelity.md: every segment with ArduCopter 4.7.0-dev SITL's figure and its tolerance.
std::vector<FidelityRow> compare_with_sitl(const FlightFigures& f);
/// The rows as a Markdown table (segment, definition, skyweave, SITL, ratio, tolerance, within).
std::string fidelity_markdown(const std::vector<FidelityRow>& rows);

}  // namespace skyweave::analysis

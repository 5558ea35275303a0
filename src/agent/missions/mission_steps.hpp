#pragma once
// Building blocks the built-in missions share: the take-off altitude test and small geodesy (the GUIDED
// arm-and-take-off sequence is Vehicle::arm_and_takeoff in mission_context.hpp).
#include <string>

#include "skyweave/agent/agent.hpp"

namespace skyweave::agent::steps {

/// The take-off climb counts as done within this of the requested altitude (ArduCopter ends takeoff
/// slightly below it too).
inline constexpr double kAltitudeReachedTolerance_m = 0.25;
inline bool reached_altitude(const Telemetry& t, double altitude_m) {
  return t.relative_alt_m >= altitude_m - kAltitudeReachedTolerance_m;
}

/// The point `north_m`/`east_m` from `origin` (same altitude).
GeoPoint offset(const GeoPoint& origin, double north_m, double east_m);

/// Horizontal distance in metres between two points.
double horizontal_distance_m(const GeoPoint& a, const GeoPoint& b);

/// "12.34 m"
std::string metres(double v);

}  // namespace skyweave::agent::steps

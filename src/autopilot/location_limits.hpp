#pragma once
// What a target altitude must be for ArduPilot to fly to it. ArduPilot keeps a Location's altitude as int32
// centimetres (AP_Common/Location.h, `int32_t alt`); an altitude that does not fit (|alt| > 21 474 836.47 m, or not
// a number at all) is no place it can represent, so skyweave refuses it rather than climb for ever: NAV_TAKEOFF
// answers MAV_RESULT_FAILED, a position target or DO_REPOSITION with such an altitude is not taken. Local targets
// (metres from the EKF origin) are held to the same bound per axis, and their velocities must be finite.
#include <cmath>
#include <cstdint>
#include <limits>

namespace skyweave::autopilot {

inline bool representable_alt_m(double alt_m) {
  return std::isfinite(alt_m) && std::abs(alt_m * 100.0) <= static_cast<double>(std::numeric_limits<int32_t>::max());
}

}  // namespace skyweave::autopilot

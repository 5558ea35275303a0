#pragma once
// Length and total turning of the path a vehicle flew (summary.json, beside the simulated energy, with the paper's
// linear-model prediction for it: E = a length + b turning; core/linear_energy.hpp). The path is the true position
// thinned to points at least `step_m` apart while airborne, so hovering jitter adds neither length nor turns; the
// turning is the sum of the deflection angles between successive horizontal segments (0 straight on, 180 a U-turn),
// as the planner counts them at waypoints; climbs and descents add length but no turning.
#include <optional>

#include "skyweave/core/geo.hpp"

namespace skyweave::engine {

class PathMeter {
 public:
  explicit PathMeter(double step_m = 1.0) : step_m_(step_m), surely_short_sq_m2_(0.999 * step_m * step_m) {}
  /// One sample of the true position (NED metres); a landing ends the path (the next take-off starts a new one).
  void sample(const Vec3& position_ned_m, bool airborne);
  double length_m() const { return length_m_; }
  double turning_deg() const { return turning_deg_; }

 private:
  double step_m_;
  double surely_short_sq_m2_;  // squared lengths below this are shorter than step_m_ whatever the rounding
  std::optional<Vec3> anchor_;
  std::optional<Eigen::Vector2d> heading_;  // unit direction of the last horizontal segment
  double length_m_ = 0.0;
  double turning_deg_ = 0.0;
};

}  // namespace skyweave::engine

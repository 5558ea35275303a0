#include "path_meter.hpp"

#include <algorithm>
#include <cmath>

namespace skyweave::engine {

void PathMeter::sample(const Vec3& position_ned_m, bool airborne) {
  if (!airborne) {
    anchor_.reset();
    heading_.reset();
    return;
  }
  if (!anchor_) {
    anchor_ = position_ned_m;
    return;
  }
  const Vec3 step = position_ned_m - *anchor_;
  // hovering moves far less than a step: the squared length settles that without the square root (a bound 0.1 %
  // below step_m_^2, so that every sample it skips is one the exact test below would skip too)
  const double step_sq_m2 = step.squaredNorm();
  if (step_sq_m2 < surely_short_sq_m2_) return;
  const double step_len_m = std::sqrt(step_sq_m2);  // = step.norm()
  if (step_len_m < step_m_) return;
  length_m_ += step_len_m;
  anchor_ = position_ned_m;
  const Eigen::Vector2d horizontal = step.head<2>();
  // a mostly vertical step (take-off, landing) has no heading of its own
  if (horizontal.norm() < 0.5 * step_m_) return;
  const Eigen::Vector2d dir = horizontal.normalized();
  if (heading_) turning_deg_ += std::acos(std::clamp(heading_->dot(dir), -1.0, 1.0)) * (180.0 / M_PI);
  heading_ = dir;
}

}  // namespace skyweave::engine

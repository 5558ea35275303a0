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
  if (step.norm() < step_m_) return;
  length_m_ += step.norm();
  anchor_ = position_ned_m;
  const Eigen::Vector2d horizontal = step.head<2>();
  // a mostly vertical step (take-off, landing) has no heading of its own
  if (horizontal.norm() < 0.5 * step_m_) return;
  const Eigen::Vector2d dir = horizontal.normalized();
  if (heading_) turning_deg_ += std::acos(std::clamp(heading_->dot(dir), -1.0, 1.0)) * (180.0 / M_PI);
  heading_ = dir;
}

}  // namespace skyweave::engine

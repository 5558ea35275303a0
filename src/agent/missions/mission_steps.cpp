#include "mission_steps.hpp"

#include <cmath>
#include <cstdio>

namespace skyweave::agent::steps {

void guided_takeoff(AgentContext& ctx, double altitude_m, std::function<void()> accepted,
                    std::function<void(const std::string&)> failed) {
  auto fail_if = [failed](const char* what, CommandResult r) {
    if (r == CommandResult::Accepted) return false;
    failed(std::string(what) + " " + to_string(r));
    return true;
  };
  ctx.mcu().set_mode(CopterMode::Guided, [fail_if](CommandResult r) { fail_if("set GUIDED", r); });
  ctx.mcu().arm([&ctx, altitude_m, accepted, fail_if](CommandResult r) {
    if (fail_if("arm", r)) return;
    ctx.mcu().takeoff(altitude_m, [accepted, fail_if](CommandResult r2) {
      if (!fail_if("takeoff", r2)) accepted();
    });
  });
}

GeoPoint offset(const GeoPoint& origin, double north_m, double east_m) {
  return LocalFrame(origin).to_geo(Vec3(north_m, east_m, 0.0));
}

double horizontal_distance_m(const GeoPoint& a, const GeoPoint& b) {
  const Vec3 d = LocalFrame(a).to_ned(GeoPoint{b.lat_deg, b.lon_deg, a.alt_m});
  return std::hypot(d.x(), d.y());
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", v);
  return buf;
}

}  // namespace skyweave::agent::steps

#include "mission_steps.hpp"

#include <cmath>
#include <cstdio>

namespace skyweave::agent::steps {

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

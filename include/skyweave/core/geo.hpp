#pragma once
// Geodetic positions and the scenario's local frame. Local coordinates are NED (north, east, down) in
// metres relative to the scenario home; altitudes are metres above mean sea level (WGS84 ellipsoid
// height is used for the conversion, which is fine at swarm scale).
#include <Eigen/Core>
#include <memory>

namespace skyweave {

using Vec3 = Eigen::Vector3d;

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;  // AMSL
};

/// Converts between WGS84 and NED metres around an origin; wraps GeographicLib::LocalCartesian.
class LocalFrame {
 public:
  explicit LocalFrame(const GeoPoint& origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame&);
  LocalFrame& operator=(const LocalFrame&);

  const GeoPoint& origin() const { return origin_; }
  Vec3 to_ned(const GeoPoint& p) const;
  GeoPoint to_geo(const Vec3& ned_m) const;

 private:
  struct Impl;
  GeoPoint origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave

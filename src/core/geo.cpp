#include "skyweave/core/geo.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace skyweave {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

LocalFrame::LocalFrame(const GeoPoint& origin)
    : origin_(origin), impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.alt_m)})) {}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& o) : origin_(o.origin_), impl_(std::make_unique<Impl>(*o.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& o) {
  if (this != &o) {
    origin_ = o.origin_;
    impl_ = std::make_unique<Impl>(*o.impl_);
  }
  return *this;
}

Vec3 LocalFrame::to_ned(const GeoPoint& p) const {
  double e = 0, n = 0, u = 0;
  impl_->lc.Forward(p.lat_deg, p.lon_deg, p.alt_m, e, n, u);
  return {n, e, -u};
}

GeoPoint LocalFrame::to_geo(const Vec3& ned_m) const {
  GeoPoint g;
  impl_->lc.Reverse(ned_m.y(), ned_m.x(), -ned_m.z(), g.lat_deg, g.lon_deg, g.alt_m);
  return g;
}

}  // namespace skyweave

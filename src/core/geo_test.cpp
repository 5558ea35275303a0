#include "skyweave/core/geo.hpp"

#include <gtest/gtest.h>

namespace skyweave {

TEST(LocalFrame, RoundTripAndAxes) {
  LocalFrame f({43.000755, -78.776023, 180.0});
  const Vec3 ned(9.0, 5.0, -5.0);
  const GeoPoint g = f.to_geo(ned);
  EXPECT_GT(g.lat_deg, 43.000755);   // north
  EXPECT_GT(g.lon_deg, -78.776023);  // east
  EXPECT_NEAR(g.alt_m, 185.0, 1e-3);  // up
  const Vec3 back = f.to_ned(g);
  EXPECT_NEAR((back - ned).norm(), 0.0, 1e-6);
  // 1e-5 deg latitude is about 1.11 m
  const Vec3 d = f.to_ned({43.000765, -78.776023, 180.0});
  EXPECT_NEAR(d.x(), 1.111, 0.005);
  EXPECT_NEAR(d.y(), 0.0, 1e-6);
}

}  // namespace skyweave

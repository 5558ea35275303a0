#include <gtest/gtest.h>

#include <cmath>

#include "skyweave/core/settings.hpp"
#include "skyweave/planning/grid.hpp"
#include "skyweave/planning/mission_export.hpp"
#include "skyweave/planning/polygon_area.hpp"

namespace skyweave::planning {
namespace {

TEST(PlanningGrid, DeflectionIsTheAngleBetweenSteps) {
  EXPECT_EQ(deflection_deg(2, 2), 0.0);
  EXPECT_EQ(deflection_deg(0, 2), 90.0);
  EXPECT_EQ(deflection_deg(0, 4), 180.0);
  EXPECT_EQ(deflection_deg(7, 1), 90.0);
  EXPECT_EQ(deflection_deg(1, 6), 135.0);
  EXPECT_EQ(deflection_deg(kNoDir, 3), 0.0);
}

TEST(PlanningGrid, DiagonalStepsNeverTouchAnObstacle) {
  Grid g(3, 3, 10.0);
  g.block({0, 1});
  EXPECT_EQ(g.step(g.index({0, 0}), 3), -1);               // SE passes the corner of (0,1)
  EXPECT_EQ(g.step(g.index({1, 0}), 1), -1);               // NE from (1,0) to (0,1): obstacle
  EXPECT_EQ(g.step(g.index({1, 1}), 7), -1);               // NW to (0,0) passes the corner of (0,1)
  EXPECT_EQ(g.step(g.index({1, 1}), 5), g.index({2, 0}));
  EXPECT_EQ(g.step(g.index({0, 0}), 6), -1);               // off the grid
}

TEST(PlanningGrid, PolygonKeepsCellsWhoseCornersAreInsideAndNotInAnObstacle) {
  // a 40 m x 30 m rectangle (north x east) from its south-west corner, 10 m cells -> 4 x 3
  const double lat0 = 43.0, lon0 = -78.8;
  const double dlat = 1.0 / 111132.0, dlon = 1.0 / (111320.0 * std::cos(lat0 * 3.141592653589793 / 180.0));
  const std::vector<LatLonDeg> area{{lat0, lon0}, {lat0 + 40.05 * dlat, lon0}, {lat0 + 40.05 * dlat, lon0 + 30.05 * dlon},
                                    {lat0, lon0 + 30.05 * dlon}};
  const std::vector<std::vector<LatLonDeg>> obstacles{{{lat0 + 15 * dlat, lon0 + 15 * dlon},
                                                       {lat0 + 16 * dlat, lon0 + 15 * dlon},
                                                       {lat0 + 16 * dlat, lon0 + 16 * dlon}}};
  const Grid g = grid_from_polygon(area, {}, 10.0, "area.yaml");
  EXPECT_EQ(g.rows(), 4);
  EXPECT_EQ(g.cols(), 3);
  EXPECT_EQ(g.free_count(), 12);
  // the obstacle triangle lies inside the cells around (north 15 m, east 15 m) and holds no cell corner...
  EXPECT_EQ(grid_from_polygon(area, obstacles, 10.0, "area.yaml").free_count(), 12);
  // ...a bigger one covering the corner at (north 20 m, east 10 m) removes the four cells around it
  const std::vector<std::vector<LatLonDeg>> big{{{lat0 + 18 * dlat, lon0 + 8 * dlon}, {lat0 + 22 * dlat, lon0 + 8 * dlon},
                                                 {lat0 + 22 * dlat, lon0 + 12 * dlon}, {lat0 + 18 * dlat, lon0 + 12 * dlon}}};
  const Grid cut = grid_from_polygon(area, big, 10.0, "area.yaml");
  EXPECT_EQ(cut.free_count(), 8);
  EXPECT_FALSE(cut.is_free(cut.index({1, 0})));
  EXPECT_FALSE(cut.is_free(cut.index({2, 1})));
  EXPECT_TRUE(cut.is_free(cut.index({0, 0})));
  // the cell centre of (0, 0) is 5 m south and 5 m east of the north-west corner
  double lat = 0, lon = 0;
  cell_centre_deg(g, 0, lat, lon);
  EXPECT_NEAR((lat - lat0) / dlat, 35.0, 0.2);
  EXPECT_NEAR((lon - lon0) / dlon, 5.0, 0.2);
}

TEST(PlanningGrid, BadPolygonsAreConfigErrors) {
  EXPECT_THROW(grid_from_polygon({{43, -78}, {43.001, -78}}, {}, 10.0, "a.yaml"), ConfigError);
  EXPECT_THROW(grid_from_polygon({{43, -78}, {43.001, -78}, {43.001, -77.999}}, {}, 0.0, "a.yaml"), ConfigError);
  EXPECT_THROW(grid_from_polygon({{43, -78}, {43.00001, -78}, {43.00001, -77.99999}}, {}, 10.0, "a.yaml"), ConfigError);
}

}  // namespace
}  // namespace skyweave::planning

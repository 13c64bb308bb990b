#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "pdr_localization/grid_traversal.h"
#include "pdr_localization/motion_model.h"
#include "pdr_localization/wall_map.h"
#include "synthetic_maps.h"

namespace pdr_localization {
namespace {

OccupancyGrid emptyGrid(int w, int h, double res, double ox = 0.0, double oy = 0.0) {
  GridInfo info;
  info.width = w;
  info.height = h;
  info.resolution = res;
  info.origin_x = ox;
  info.origin_y = oy;
  return OccupancyGrid(info, OccupancyGrid::kFree);
}

TEST(WallMap, ThresholdsUnknownAndOutside) {
  OccupancyGrid g = emptyGrid(4, 1, 1.0);
  g.set(1, 0, 49);
  g.set(2, 0, 50);
  g.set(3, 0, OccupancyGrid::kUnknown);
  const WallMap strict(g, WallMapConfig());
  EXPECT_FALSE(strict.isWallCell(0, 0));
  EXPECT_FALSE(strict.isWallCell(1, 0));
  EXPECT_TRUE(strict.isWallCell(2, 0));
  EXPECT_TRUE(strict.isWallCell(3, 0));
  EXPECT_TRUE(strict.isWallCell(-1, 0));
  EXPECT_TRUE(strict.isWallCell(0, 1));
  WallMapConfig lax;
  lax.unknown_is_wall = false;
  lax.occupied_threshold = 100;
  const WallMap open(g, lax);
  EXPECT_FALSE(open.isWallCell(2, 0));
  EXPECT_FALSE(open.isWallCell(3, 0));
  EXPECT_EQ(open.freeCells().size(), 4u);
  EXPECT_EQ(strict.freeCells().size(), 2u);
}

TEST(WallMap, InflationIsADiskOfCellCentres) {
  OccupancyGrid g = emptyGrid(7, 7, 0.5);
  g.set(3, 3, OccupancyGrid::kOccupied);
  WallMapConfig c;
  c.inflation_radius = 0.5;  // one cell: the 4 neighbours, not the diagonals (0.707 m)
  const WallMap m(g, c);
  EXPECT_TRUE(m.isWallCell(3, 3));
  EXPECT_TRUE(m.isWallCell(2, 3));
  EXPECT_TRUE(m.isWallCell(4, 3));
  EXPECT_TRUE(m.isWallCell(3, 2));
  EXPECT_TRUE(m.isWallCell(3, 4));
  EXPECT_FALSE(m.isWallCell(2, 2));
  EXPECT_FALSE(m.isWallCell(3, 5));
  EXPECT_EQ(m.wallCellCount(), 5u);
  c.inflation_radius = 0.75;  // sqrt(2) cells > 1.5 cells? no: 0.707 m < 0.75 m adds diagonals
  EXPECT_EQ(WallMap(g, c).wallCellCount(), 9u);
  c.inflation_radius = -1.0;
  EXPECT_THROW(WallMap(g, c), std::invalid_argument);
}

TEST(WallMap, SegmentsInWorldCoordinates) {
  // res 0.5, origin (10, 20): wall cell (2, 1) covers x in [11, 11.5], y in [20.5, 21].
  OccupancyGrid g = emptyGrid(6, 4, 0.5, 10.0, 20.0);
  g.set(2, 1, OccupancyGrid::kOccupied);
  const WallMap m(g, WallMapConfig());
  EXPECT_TRUE(m.segmentCrossesWall({10.2, 20.7}, {12.5, 20.7}));   // straight through
  EXPECT_FALSE(m.segmentCrossesWall({10.2, 20.2}, {12.5, 20.2}));  // below it
  EXPECT_TRUE(m.segmentCrossesWall({10.6, 20.1}, {11.0, 20.5}));   // touches its corner only
  EXPECT_FALSE(m.segmentCrossesWall({10.6, 20.1}, {10.9, 20.4}));
  EXPECT_TRUE(m.segmentCrossesWall({10.5, 20.0}, {10.9, 20.4}));  // starts on the map's edge
  EXPECT_TRUE(m.segmentCrossesWall({10.2, 20.2}, {10.2, 25.0}));  // leaves the map
  EXPECT_TRUE(m.segmentCrossesWall({10.2, 20.2}, {NAN, 20.2}));
  EXPECT_FALSE(m.isFree({11.2, 20.7}));
  EXPECT_TRUE(m.isFree({11.7, 20.7}));
}

TEST(WallMap, DiagonalGapBetweenCornerTouchingWallsIsClosed) {
  // Two wall cells touching at a corner; a step through that corner is blocked.
  OccupancyGrid g = emptyGrid(4, 4, 1.0);
  g.set(1, 2, OccupancyGrid::kOccupied);
  g.set(2, 1, OccupancyGrid::kOccupied);
  const WallMap m(g, WallMapConfig());
  EXPECT_TRUE(m.segmentCrossesWall({1.5, 1.5}, {2.5, 2.5}));
  EXPECT_FALSE(m.segmentCrossesWall({0.5, 0.5}, {1.5, 1.5}));
}

// Clearance by hand on a 7 x 5 grid with one wall cell at (2, 2): Chebyshev distance to it or to
// the outside (one cell beyond the border).
TEST(WallMap, ClearanceIsTheChebyshevDistanceToWallsAndOutside) {
  OccupancyGrid g = emptyGrid(7, 5, 1.0);
  g.set(2, 2, OccupancyGrid::kOccupied);
  const WallMap m(g, WallMapConfig());
  EXPECT_EQ(m.clearance(2, 2), 0);
  EXPECT_EQ(m.clearance(3, 3), 1);
  EXPECT_EQ(m.clearance(0, 0), 1);  // next to the outside
  EXPECT_EQ(m.clearance(4, 2), 2);  // wall 2 cells west, outside 3 cells east
  EXPECT_EQ(m.clearance(5, 2), 2);  // outside 2 cells east
  EXPECT_EQ(m.clearance(3, 2), 1);
  EXPECT_EQ(m.clearance(-1, 0), 0);
}

// The clearance shortcut answers exactly as the full traversal: random segments of up to 3 cells
// (and a few long ones) on a random map, rotated origin included.
TEST(WallMap, ClearanceShortcutAgreesWithTraversal) {
  std::mt19937_64 rng(11);
  GridInfo info;
  info.width = 60;
  info.height = 40;
  info.resolution = 0.25;
  info.origin_x = -3.0;
  info.origin_y = 2.0;
  info.origin_yaw = 0.3;
  OccupancyGrid g(info, OccupancyGrid::kFree);
  std::uniform_int_distribution<int> ui(0, 59), uj(0, 39);
  for (int k = 0; k < 40; ++k) g.set(ui(rng), uj(rng), OccupancyGrid::kOccupied);
  const WallMap m(g, WallMapConfig());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0, crossing = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector2d a =
        g.gridToWorld(Eigen::Vector2d(62.0 * u(rng) - 1.0, 42.0 * u(rng) - 1.0));
    const double len = (k % 100 == 0 ? 10.0 : 0.75) * u(rng), dir = 2.0 * M_PI * u(rng);
    const Eigen::Vector2d b = a + len * Eigen::Vector2d(std::cos(dir), std::sin(dir));
    const bool traversal = !traverseSegment(g.worldToGrid(a), g.worldToGrid(b),
                                            [&](int i, int j) { return !m.isWallCell(i, j); });
    ASSERT_EQ(m.segmentCrossesWall(a, b), traversal) << "segment " << k;
    ++checked;
    crossing += traversal;
  }
  EXPECT_GT(crossing, 100);
  EXPECT_GT(checked - crossing, 100);
  const Eigen::Vector2d nan(NAN, 0.0);
  EXPECT_TRUE(m.segmentCrossesWall(nan, Eigen::Vector2d(0.0, 3.0)));
}

// Soft unknown cells: the factor of a step falls with the greatest depth it reaches into unknown
// space (distance from the cell's centre to the nearest free cell's centre less half a cell);
// occupied cells and the outside stay walls (crossing_weight). Hand-checked layout, 0.5 m cells:
// i = 5 a one-cell unknown line, i = 10..16 a seven-cell unknown block, i = 18 an occupied wall.
TEST(WallMap, SoftUnknownCellsCostByDepth) {
  OccupancyGrid g = emptyGrid(20, 10, 0.5);
  for (int j = 0; j < 10; ++j) {
    g.set(5, j, OccupancyGrid::kUnknown);
    for (int i = 10; i <= 16; ++i) g.set(i, j, OccupancyGrid::kUnknown);
    g.set(18, j, OccupancyGrid::kOccupied);
  }
  WallMapConfig c;
  c.unknown_depth_sigma = 0.5;
  const WallMap m(g, c);
  EXPECT_TRUE(m.isWallCell(5, 3));  // not free space (sampling, the start's side)
  EXPECT_EQ(m.freeCells().size(), 200u - 10u * 9u);
  EXPECT_DOUBLE_EQ(m.softDepth(0, 0), 0.0);
  EXPECT_NEAR(m.softDepth(5, 3), 0.25, 1e-6);   // half a cell
  EXPECT_NEAR(m.softDepth(10, 3), 0.25, 1e-6);  // the block's edge
  EXPECT_NEAR(m.softDepth(11, 3), 0.75, 1e-6);
  EXPECT_NEAR(m.softDepth(13, 3), 1.75, 1e-6);  // its middle: 4 cells from cells 9 and 17
  EXPECT_DOUBLE_EQ(m.softDepth(18, 3), -1.0);   // hard
  EXPECT_DOUBLE_EQ(m.softDepth(-1, 3), -1.0);
  auto at = [](double x) { return Eigen::Vector2d(x, 2.25); };
  const auto f = [](double d) { return std::exp(-0.5 * (d / 0.5) * (d / 0.5)); };
  EXPECT_DOUBLE_EQ(m.segmentFactor(at(0.25), at(2.25)), 1.0);       // free
  EXPECT_NEAR(m.segmentFactor(at(1.25), at(3.75)), f(0.25), 1e-6);  // across the line
  EXPECT_NEAR(m.segmentFactor(at(4.25), at(6.75)), f(1.75), 1e-6);  // into the middle
  EXPECT_NEAR(m.segmentFactor(at(4.75), at(5.75)), f(0.75), 1e-6);  // two cells in
  EXPECT_DOUBLE_EQ(m.segmentFactor(at(8.75), at(9.75)), 0.0);       // the occupied wall
  EXPECT_DOUBLE_EQ(m.segmentFactor(at(9.75), at(10.5)), 0.0);       // leaving the grid
  const WallConstraint wc(std::make_shared<WallMap>(m));
  Particle a, b;
  a.x = 1.25;
  b.x = 3.75;
  a.y = b.y = 2.25;
  EXPECT_NEAR(wc.weight(a, b), f(0.25), 1e-6);
  c.crossing_weight = 0.2;
  const WallMap soft_walls(g, c);
  EXPECT_DOUBLE_EQ(soft_walls.segmentFactor(at(8.75), at(9.75)), 0.2);
  EXPECT_NEAR(soft_walls.segmentFactor(at(4.25), at(6.75)), f(1.75), 1e-6);  // below 0.2
  // Invalid combinations name the field.
  WallMapConfig bad;
  bad.unknown_depth_sigma = -1.0;
  EXPECT_NE(bad.validate().find("unknown_depth_sigma"), std::string::npos);
  bad.unknown_depth_sigma = 0.5;
  bad.unknown_is_wall = false;
  EXPECT_NE(bad.validate().find("unknown_is_wall"), std::string::npos);
  bad.unknown_is_wall = true;
  bad.inflation_radius = 0.2;
  EXPECT_NE(bad.validate().find("inflation_radius"), std::string::npos);
  EXPECT_THROW(WallMap(g, bad), std::invalid_argument);
}

// Without soft cells the factor is crossing_weight exactly when the segment crosses a wall.
TEST(WallMap, SegmentFactorWithoutSoftCellsIsTheCrossingTest) {
  std::mt19937_64 rng(5);
  OccupancyGrid g = emptyGrid(30, 20, 0.25);
  std::uniform_int_distribution<int> ui(0, 29), uj(0, 19);
  for (int k = 0; k < 60; ++k)
    g.set(ui(rng), uj(rng), k % 2 ? OccupancyGrid::kOccupied : OccupancyGrid::kUnknown);
  WallMapConfig c;
  c.crossing_weight = 0.3;
  const WallMap m(g, c);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 5000; ++k) {
    const Eigen::Vector2d a(8.0 * u(rng) - 0.25, 5.5 * u(rng) - 0.25);
    const Eigen::Vector2d b = a + Eigen::Vector2d(u(rng) - 0.5, u(rng) - 0.5);
    ASSERT_EQ(m.segmentFactor(a, b), m.segmentCrossesWall(a, b) ? 0.3 : 1.0) << k;
  }
}

}  // namespace
}  // namespace pdr_localization

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pdr_localization/grid_traversal.h"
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

}  // namespace
}  // namespace pdr_localization

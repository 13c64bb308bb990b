#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pdr_localization

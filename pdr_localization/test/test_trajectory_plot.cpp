// plotWindow: the part of a map a plot of a walk is drawn over. Expectations worked by hand on
// grids whose resolution and origins are exact in binary, so that cell bounds are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "pdr_localization/io/trajectory_plot.h"

namespace pdr_localization {
namespace {

// 80 x 60 cells of 0.25 m, lower-left corner at (-5, 2) m, each cell a value of its own.
OccupancyGrid patternedMap(double yaw = 0.0, double origin_x = -5.0, double origin_y = 2.0) {
  GridInfo info;
  info.width = 80;
  info.height = 60;
  info.resolution = 0.25;
  info.origin_x = origin_x;
  info.origin_y = origin_y;
  info.origin_yaw = yaw;
  OccupancyGrid map(info);
  for (int j = 0; j < info.height; ++j)
    for (int i = 0; i < info.width; ++i) map.set(i, j, static_cast<int8_t>((7 * i + 3 * j) % 101));
  return map;
}

// Every cell of `window` is the map's cell at (i0 + i, j0 + j), at the same place in the world.
void expectCellsOf(const OccupancyGrid& map, const OccupancyGrid& window, int i0, int j0) {
  for (int j = 0; j < window.height(); ++j) {
    for (int i = 0; i < window.width(); ++i) {
      ASSERT_EQ(window.at(i, j), map.at(i0 + i, j0 + j)) << i << "," << j;
      const Eigen::Vector2d a = window.cellCenter(i, j), b = map.cellCenter(i0 + i, j0 + j);
      ASSERT_NEAR((a - b).norm(), 0.0, 1e-9) << i << "," << j;
    }
  }
}

TEST(PlotWindow, HoldsThePointsWithTheMarginInWholeCells) {
  const OccupancyGrid map = patternedMap();
  // (1, 3) is cell (24, 4), (4, 6) is (36, 16); a 1 m margin is 4 cells: cells 20..39 x 0..19.
  const OccupancyGrid w = io::plotWindow(map, {{1.0, 3.0}, {4.0, 6.0}}, 1.0);
  EXPECT_EQ(w.width(), 20);
  EXPECT_EQ(w.height(), 20);
  EXPECT_DOUBLE_EQ(w.info().origin_x, 0.0);
  EXPECT_DOUBLE_EQ(w.info().origin_y, 2.0);
  EXPECT_DOUBLE_EQ(w.resolution(), 0.25);
  expectCellsOf(map, w, 20, 0);
}

TEST(PlotWindow, PartCellsAreTakenWholeAndTheMapBoundsClamp) {
  const OccupancyGrid map = patternedMap();
  // (-4.9, 16.9): cell coordinates (0.4, 59.6); margin 0.3 m = 1.2 cells: from -0.8 (clamped to
  // 0) to 1.6 (up to cell 1 inclusive), rows 58.4 (from 58) to 60.8 (clamped to 60).
  const OccupancyGrid w = io::plotWindow(map, {{-4.9, 16.9}}, 0.3);
  EXPECT_EQ(w.width(), 2);
  EXPECT_EQ(w.height(), 2);
  EXPECT_DOUBLE_EQ(w.info().origin_x, -5.0);
  EXPECT_DOUBLE_EQ(w.info().origin_y, 2.0 + 58 * 0.25);
  expectCellsOf(map, w, 0, 58);
}

TEST(PlotWindow, ARotatedMapMovesItsOriginAlongItsOwnAxes) {
  // Turned a quarter turn: the grid's x axis points along world +y, its y axis along world -x.
  const OccupancyGrid map = patternedMap(M_PI / 2, 10.0, 0.0);
  // The centre of cell (20, 4), whose lower-left corner is 5 m along the grid's x and 1 m along
  // its y from the origin: world (10 - 1, 0 + 5) = (9, 5); no margin.
  const OccupancyGrid w = io::plotWindow(map, {{9.0 - 0.125, 5.0 + 0.125}}, 0.0);
  EXPECT_EQ(w.width(), 1);
  EXPECT_EQ(w.height(), 1);
  EXPECT_NEAR(w.info().origin_x, 9.0, 1e-12);
  EXPECT_NEAR(w.info().origin_y, 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.info().origin_yaw, M_PI / 2);
  expectCellsOf(map, w, 20, 4);
}

TEST(PlotWindow, NothingToFrameGivesTheWholeMap) {
  const OccupancyGrid map = patternedMap();
  for (const std::vector<Eigen::Vector2d>& points :
       {std::vector<Eigen::Vector2d>{}, std::vector<Eigen::Vector2d>{{500.0, 500.0}}}) {
    const OccupancyGrid w = io::plotWindow(map, points, 1.0);
    EXPECT_EQ(w.width(), map.width());
    EXPECT_EQ(w.height(), map.height());
    expectCellsOf(map, w, 0, 0);
  }
  // Points over the whole plan (a cloud spread globally): the whole map too.
  const OccupancyGrid w = io::plotWindow(map, {{-6.0, 1.0}, {20.0, 20.0}}, 0.0);
  EXPECT_EQ(w.width(), map.width());
  EXPECT_EQ(w.height(), map.height());
}

TEST(PlotWindow, RefusesABadMarginOrPoint) {
  const OccupancyGrid map = patternedMap();
  EXPECT_THROW(io::plotWindow(map, {{0.0, 3.0}}, -1.0), std::invalid_argument);
  EXPECT_THROW(io::plotWindow(map, {{0.0, 3.0}}, NAN), std::invalid_argument);
  EXPECT_THROW(io::plotWindow(map, {{0.0, NAN}}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace pdr_localization

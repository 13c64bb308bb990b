// Exactness of the segment traversal against hand-listed cells and a brute-force reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "pdr_localization/grid_traversal.h"

namespace pdr_localization {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells cellsOf(double ax, double ay, double bx, double by) {
  Cells out;
  for (const auto& c : segmentCells(Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by))) {
    out.emplace_back(c.x(), c.y());
  }
  return out;
}

Cells sorted(Cells c) {
  std::sort(c.begin(), c.end());
  return c;
}

// Reference: does the closed segment touch the closed square [i, i+1] x [j, j+1]? Liang-Barsky
// clipping; exact for the dyadic coordinates used below.
bool touches(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int i, int j) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x() - a.x(), b.y() - a.y()};
  const double p0[2] = {a.x(), a.y()};
  const double lo[2] = {static_cast<double>(i), static_cast<double>(j)};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p0[k] < lo[k] || p0[k] > lo[k] + 1.0) return false;
      continue;
    }
    double ta = (lo[k] - p0[k]) / d[k], tb = (lo[k] + 1.0 - p0[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

Cells bruteForce(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Cells out;
  const int i0 = static_cast<int>(std::floor(std::min(a.x(), b.x()))) - 1;
  const int i1 = static_cast<int>(std::floor(std::max(a.x(), b.x()))) + 1;
  const int j0 = static_cast<int>(std::floor(std::min(a.y(), b.y()))) - 1;
  const int j1 = static_cast<int>(std::floor(std::max(a.y(), b.y()))) + 1;
  for (int i = i0; i <= i1; ++i) {
    for (int j = j0; j <= j1; ++j) {
      if (touches(a, b, i, j)) out.emplace_back(i, j);
    }
  }
  return out;
}

TEST(GridTraversal, InsideOneCell) { EXPECT_EQ(cellsOf(0.2, 0.3, 0.7, 0.9), (Cells{{0, 0}})); }

TEST(GridTraversal, ShallowDiagonalInOrder) {
  // (0.5, 0.5) -> (3.5, 1.5): crosses x = 1 at y = 0.667, x = 2 at y = 1.0 -- exactly the corner
  // (2, 1) -- then x = 3 at y = 1.333.
  EXPECT_EQ(cellsOf(0.5, 0.5, 3.5, 1.5), (Cells{{0, 0}, {1, 0}, {2, 0}, {1, 1}, {2, 1}, {3, 1}}));
}

TEST(GridTraversal, ThroughACornerVisitsAllFourCells) {
  // The diagonal through (1, 1) and (2, 2): side cells (1, 0), (0, 1), (2, 1), (1, 2) included.
  EXPECT_EQ(cellsOf(0.5, 0.5, 2.5, 2.5),
            (Cells{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 1}, {1, 2}, {2, 2}}));
  // Going down-left through the same corners.
  EXPECT_EQ(sorted(cellsOf(2.5, 2.5, 0.5, 0.5)), sorted(cellsOf(0.5, 0.5, 2.5, 2.5)));
  // Anti-diagonal through (1, 1).
  EXPECT_EQ(cellsOf(0.5, 1.5, 1.5, 0.5), (Cells{{0, 1}, {1, 1}, {0, 0}, {1, 0}}));
}

TEST(GridTraversal, NearCornerMissesTheDiagonalCell) {
  // Passing just below the corner (1, 1) touches (1, 0) but not (0, 1).
  EXPECT_EQ(cellsOf(0.5, 0.5, 1.5, 1.25), (Cells{{0, 0}, {1, 0}, {1, 1}}));
  EXPECT_EQ(cellsOf(0.5, 0.5, 1.25, 1.5), (Cells{{0, 0}, {0, 1}, {1, 1}}));
}

TEST(GridTraversal, AxisAlignedSegments) {
  EXPECT_EQ(cellsOf(0.5, 0.5, 3.25, 0.5), (Cells{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(cellsOf(0.5, 2.5, 0.5, 0.75), (Cells{{0, 2}, {0, 1}, {0, 0}}));
  // Along the grid line y = 1: the rows on both sides.
  EXPECT_EQ(sorted(cellsOf(0.5, 1.0, 1.5, 1.0)), (Cells{{0, 0}, {0, 1}, {1, 0}, {1, 1}}));
  // Ending exactly on the line x = 2: cell (2, 0) is touched.
  EXPECT_EQ(cellsOf(0.5, 0.5, 2.0, 0.5), (Cells{{0, 0}, {1, 0}, {2, 0}}));
  // Negative coordinates.
  EXPECT_EQ(cellsOf(-0.5, -1.5, -2.5, -1.5), (Cells{{-1, -2}, {-2, -2}, {-3, -2}}));
}

TEST(GridTraversal, DegenerateSegments) {
  EXPECT_EQ(cellsOf(1.5, 2.5, 1.5, 2.5), (Cells{{1, 2}}));
  EXPECT_EQ(sorted(cellsOf(1.0, 2.5, 1.0, 2.5)), (Cells{{0, 2}, {1, 2}}));
  EXPECT_EQ(sorted(cellsOf(1.0, 2.0, 1.0, 2.0)), (Cells{{0, 1}, {0, 2}, {1, 1}, {1, 2}}));
}

TEST(GridTraversal, StartOnAGridLine) {
  // Starting on x = 1 going right touches (0, 0) behind the start.
  EXPECT_EQ(sorted(cellsOf(1.0, 0.5, 1.5, 0.75)), (Cells{{0, 0}, {1, 0}}));
  // Starting on the corner (1, 1) going up-right touches the 4 cells around it.
  EXPECT_EQ(sorted(cellsOf(1.0, 1.0, 1.5, 1.75)), (Cells{{0, 0}, {0, 1}, {1, 0}, {1, 1}}));
}

TEST(GridTraversal, NonFiniteVisitsNothing) {
  EXPECT_TRUE(cellsOf(NAN, 0.0, 1.0, 1.0).empty());
  EXPECT_FALSE(traverseSegment(Eigen::Vector2d(0, 0), Eigen::Vector2d(INFINITY, 1),
                               [](int, int) { return true; }));
}

TEST(GridTraversal, StopsAtTheFirstRejectedCell) {
  int visited = 0;
  const bool all =
      traverseSegment(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(9.5, 0.5), [&](int i, int) {
        ++visited;
        return i < 3;
      });
  EXPECT_FALSE(all);
  EXPECT_EQ(visited, 4);
}

TEST(GridTraversal, MatchesBruteForceOnRandomDyadicSegments) {
  // Coordinates on a 1/8 grid hit corners, edges and lines often, and all arithmetic is exact.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-40, 40);
  int corner_cases = 0;
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector2d a(coord(rng) / 8.0, coord(rng) / 8.0);
    const Eigen::Vector2d b(coord(rng) / 8.0, coord(rng) / 8.0);
    Cells got;
    std::set<std::pair<int, int>> unique;
    traverseSegment(a, b, [&](int i, int j) {
      got.emplace_back(i, j);
      unique.insert({i, j});
      return true;
    });
    ASSERT_EQ(unique.size(), got.size())
        << "duplicate cell for " << a.transpose() << " -> " << b.transpose();
    const Cells expected = bruteForce(a, b);
    ASSERT_EQ(sorted(got), expected) << a.transpose() << " -> " << b.transpose();
    corner_cases += got.size() > 1 && expected.size() % 2 == 1;
  }
  EXPECT_GT(corner_cases, 0);
}

TEST(GridTraversal, VisitsCellsInOrderAlongTheSegment) {
  // Consecutive cells share an edge or a corner, and the first holds the start.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-20.0, 20.0);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector2d a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const auto cells = segmentCells(a, b);
    ASSERT_FALSE(cells.empty());
    EXPECT_EQ(cells.front(), Eigen::Vector2i(std::floor(a.x()), std::floor(a.y())));
    EXPECT_EQ(cells.back(), Eigen::Vector2i(std::floor(b.x()), std::floor(b.y())));
    for (std::size_t k = 1; k < cells.size(); ++k) {
      const Eigen::Vector2i d = cells[k] - cells[k - 1];
      EXPECT_LE(std::abs(d.x()) + std::abs(d.y()), 1) << "gap in generic segment";
    }
  }
}

}  // namespace
}  // namespace pdr_localization

// The maps shipped in maps/: each floor of the two-floor OctoMap (exhibition_hall_2floors.bt,
// made by ./pdr make-map from the two floor images) must be its floor image again, cell for
// cell, through map_server's rule; and the stairs (the corridor's west end) are free on both.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdio>
#include <string>

#include "pdr_localization/io/map_io.h"

namespace {

using pdr_localization::OccupancyGrid;

struct Agreement {
  long compared = 0, differ = 0, outside = 0;
};

// Every cell of the image's grid against the slice's cell at the same world point.
Agreement compare(const OccupancyGrid& image, const OccupancyGrid& slice) {
  Agreement a;
  for (int j = 0; j < image.height(); ++j) {
    for (int i = 0; i < image.width(); ++i) {
      const int8_t want = image.at(i, j);
      const Eigen::Vector2d w = image.gridToWorld(Eigen::Vector2d(i + 0.5, j + 0.5));
      const Eigen::Vector2d g = slice.worldToGrid(w);
      const int si = static_cast<int>(std::floor(g.x())), sj = static_cast<int>(std::floor(g.y()));
      int8_t got = OccupancyGrid::kUnknown;
      if (slice.contains(si, sj)) {
        got = slice.at(si, sj);
      } else {
        ++a.outside;
      }
      ++a.compared;
      if (got != want) ++a.differ;
    }
  }
  return a;
}

TEST(ShippedMaps, TwoFloorOctomapSlicesAreTheFloorImages) {
  const std::string dir = PDR_MAPS_DIR;
  const std::string bt = dir + "/exhibition_hall_2floors.bt";
  const char* floors[] = {"exhibition_hall.yaml", "exhibition_hall_upper.yaml"};
  for (int k = 0; k < 2; ++k) {
    const OccupancyGrid image = pdr_localization::io::loadMap(dir + "/" + floors[k]).grid;
    // Storeys of 4 m: floor k is the slab [4k, 4k + 4).
    const OccupancyGrid slice = pdr_localization::io::sliceOctomap(bt, 4.0 * k, 4.0 * k + 4.0);
    const Agreement a = compare(image, slice);
    std::printf(
        "[ FIGURE ] maps/exhibition_hall_2floors.bt floor %d vs %s: %ld of %ld cells "
        "differ (%ld outside the slice)\n",
        k, floors[k], a.differ, a.compared, a.outside);
    EXPECT_EQ(a.differ, 0) << floors[k];
    // The stairs: free on both floors at the corridor's west end.
    const Eigen::Vector2d stairs = slice.worldToGrid(Eigen::Vector2d(1.5, 15.0));
    EXPECT_EQ(slice.at(static_cast<int>(stairs.x()), static_cast<int>(stairs.y())),
              OccupancyGrid::kFree);
  }
  // The floors differ (the upper one has other rooms and the void over the lobby).
  const OccupancyGrid g0 = pdr_localization::io::sliceOctomap(bt, 0.0, 4.0);
  const OccupancyGrid g1 = pdr_localization::io::sliceOctomap(bt, 4.0, 8.0);
  const Eigen::Vector2d lobby = g1.worldToGrid(Eigen::Vector2d(20.0, 6.0));
  EXPECT_EQ(g0.at(static_cast<int>(lobby.x()), static_cast<int>(lobby.y())), OccupancyGrid::kFree);
  EXPECT_EQ(g1.at(static_cast<int>(lobby.x()), static_cast<int>(lobby.y())),
            OccupancyGrid::kUnknown);
}

}  // namespace

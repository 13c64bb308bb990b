// The loop scenario walks through the default building without touching a wall.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/walk_trajectory.h"

namespace pdr_sim {
namespace {

// The binary PGM (P5) of maps/exhibition_hall.pgm; this test reads the image directly so that
// it checks the map file itself, independent of the localization package's loader.
struct Pgm {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  bool load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    in >> magic;
    if (magic != "P5") return false;
    auto next = [&]() {
      in >> std::ws;
      while (in.peek() == '#') {
        std::string comment;
        std::getline(in, comment);
        in >> std::ws;
      }
      int v;
      in >> v;
      return v;
    };
    width = next();
    height = next();
    const int maxval = next();
    in.get();
    if (maxval != 255) return false;
    pixels.resize(static_cast<size_t>(width) * height);
    in.read(reinterpret_cast<char*>(pixels.data()), pixels.size());
    return static_cast<bool>(in);
  }
};

TEST(LoopScenario, StaysAtLeastThirtyCentimetresFromEveryWall) {
  Pgm map;
  ASSERT_TRUE(map.load(PDR_MAPS_DIR "/exhibition_hall.pgm"));
  // maps/exhibition_hall.yaml: resolution 0.05, origin (-1, -1).
  const double res = 0.05, ox = -1.0, oy = -1.0, clearance = 0.30;
  auto occupied = [&](int col, int row_from_bottom) {
    if (col < 0 || col >= map.width || row_from_bottom < 0 || row_from_bottom >= map.height) {
      return true;
    }
    // map_server: occupancy = (255 - value) / 255 > 0.65 means occupied.
    const unsigned char v = map.pixels[(map.height - 1 - row_from_bottom) * map.width + col];
    return (255.0 - v) / 255.0 > 0.65;
  };
  std::mt19937_64 rng(1);
  Scenario sc = loadScenario("loop");
  const WalkTrajectory walk(sc, rng);
  const int r = static_cast<int>(std::ceil(clearance / res));
  int checked = 0;
  for (double t = 0.0; t < walk.duration(); t += 0.05, ++checked) {
    const Eigen::Vector3d p = walk.bodyPose(t).position;
    const int c0 = static_cast<int>(std::floor((p.x() - ox) / res));
    const int r0 = static_cast<int>(std::floor((p.y() - oy) / res));
    for (int dr = -r; dr <= r; ++dr) {
      for (int dc = -r; dc <= r; ++dc) {
        if (dr * dr + dc * dc > r * r) continue;
        ASSERT_FALSE(occupied(c0 + dc, r0 + dr))
            << "at t = " << t << " s the walker at (" << p.x() << ", " << p.y() << ") is within "
            << clearance << " m of an occupied cell";
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace pdr_sim

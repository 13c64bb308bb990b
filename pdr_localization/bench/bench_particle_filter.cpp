// Filter update per step at 1k / 10k / 100k particles on the site-1 floor plan (or, when the
// dataset is absent, a synthetic 100 x 60 m floor of corridors). Built only with
// -DPDR_BUILD_BENCH=ON.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "pdr_localization/io/map_io.h"
#include "pdr_localization/particle_filter.h"

namespace {

using namespace pdr_localization;

std::shared_ptr<const WallMap> benchMap() {
  const char* env = std::getenv("PDR_DATASETS_DIR");
  const std::string site =
      std::string(env && *env ? env : PDR_DATASETS_DIR) + "/indoor-location-site1-f1/map.yaml";
  if (std::ifstream(site).good()) {
    io::LoadOptions flat;
    flat.flatten_alpha = true;
    return std::make_shared<WallMap>(io::loadMap(site, flat).grid, WallMapConfig());
  }
  GridInfo info;
  info.width = 1000;
  info.height = 600;
  info.resolution = 0.1;
  OccupancyGrid g(info, OccupancyGrid::kFree);
  for (int j = 0; j < info.height; ++j) {
    for (int i = 0; i < info.width; ++i) {
      if (i % 100 < 3 || j % 100 < 3) g.set(i, j, OccupancyGrid::kOccupied);
    }
  }
  return std::make_shared<WallMap>(g, WallMapConfig());
}

void BM_FilterUpdatePerStep(benchmark::State& state) {
  static const auto map = benchMap();
  const int n = static_cast<int>(state.range(0));
  ParticleFilterConfig c;
  c.min_particles = c.max_particles = n;  // fixed size: the cost of n particles
  ParticleFilter pf(c, std::make_shared<StepMotionModel>(StepMotionConfig()),
                    std::make_shared<WallConstraint>(map), RandomEngine(1));
  pf.initGlobal(0.0);
  StepInput s;
  s.length = 0.7;
  s.length_variance = 0.05 * 0.05;
  s.heading_variance = 0.05 * 0.05;
  long k = 0;
  for (auto _ : state) {
    s.t = 0.55 * k;
    s.heading = 0.02 * k;  // a slow circle
    pf.update(s);
    ++k;
  }
  state.counters["resamples"] = pf.stats().resamples;
  state.counters["deaths"] = pf.stats().deaths;
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FilterUpdatePerStep)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

// Tracking: the particles start as a Gaussian (0.5 m, 0.1 rad) in the most open place of the map
// and the walker paces back and forth (5 steps each way), the filter's usual regime after the
// start (compact cloud, few walls near, occasional resampling).
void BM_FilterTrackingPerStep(benchmark::State& state) {
  static const auto map = benchMap();
  int bi = 0, bj = 0;
  for (int j = 0; j < map->grid().height(); ++j) {
    for (int i = 0; i < map->grid().width(); ++i) {
      if (map->clearance(i, j) > map->clearance(bi, bj)) {
        bi = i;
        bj = j;
      }
    }
  }
  const Eigen::Vector2d centre = map->grid().cellCenter(bi, bj);
  const int n = static_cast<int>(state.range(0));
  ParticleFilterConfig c;
  c.min_particles = c.max_particles = n;
  ParticleFilter pf(c, std::make_shared<StepMotionModel>(StepMotionConfig()),
                    std::make_shared<WallConstraint>(map), RandomEngine(1));
  pf.initGaussian(Eigen::Vector3d(centre.x(), centre.y(), 0.0),
                  Eigen::Vector3d(0.25, 0.25, 0.01).asDiagonal(), 0.0);
  StepInput s;
  s.length = 0.7;
  s.length_variance = 0.05 * 0.05;
  s.heading_variance = 0.05 * 0.05;
  long k = 0;
  for (auto _ : state) {
    s.t = 0.55 * k;
    s.heading = (k / 5) % 2 ? M_PI : 0.0;
    pf.update(s);
    ++k;
  }
  state.counters["clearance_m"] = map->clearance(bi, bj) * map->grid().resolution();
  state.counters["resamples"] = pf.stats().resamples;
  state.counters["deaths"] = pf.stats().deaths;
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FilterTrackingPerStep)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

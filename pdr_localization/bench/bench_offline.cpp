// A 1 h simulated walk (the loop scenario repeated, 100 Hz, the paper's sensor errors) through the
// offline runner's processing (OfflineRunner: attitude, steps, fuzzy step length, particle filter
// with 5000 particles on the default building). Reports the real-time factor (goal >= 1000).
// The simulation itself is done once, outside the timing; the output files are not written (the
// processing is what is timed; pdr_offline adds its CSV/bag writing on top).
// Second argument: 0 the filter alone, 1 with the smoother of pdr_offline --smooth (the lineage
// kept, pruned, and the smoothed track computed at the end), 2 the same with every node kept
// (prune_lineage off: the memory bound of 16 bytes per particle per step). Counters lineage_MB
// (peak) and lineage_end_MB.
// BM_SmoothedTrack: one smoothedTrack() call, dated by the steps' stamps (what the node's ~smooth
// does at each recomputation before building the message), after the first `steps` steps of the
// same walk with `particles` particles (the run up to there is outside the timing).
// Built only with -DPDR_BUILD_BENCH=ON.
#include <benchmark/benchmark.h>

#include "pdr_localization/io/map_io.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

using namespace pdr_localization;

struct Walk {
  std::vector<pdr_fusion::ImuSample> samples;
  double duration = 0.0;
  Eigen::Vector2d start;
  double start_yaw = 0.0;
};

const Walk& hourWalk() {
  static const Walk walk = [] {
    pdr_sim::Scenario sc = pdr_sim::loadScenario("loop");
    sc.duration = 3600.0;
    const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, 1);
    Walk w;
    w.samples.reserve(sim.samples.size());
    for (const auto& s : sim.samples) {
      pdr_fusion::ImuSample x;
      x.t = sc.start_time + s.t;
      x.accel = s.accel;
      x.gyro = s.gyro;
      w.samples.push_back(x);
    }
    w.duration = sim.samples.back().t - sim.samples.front().t;
    w.start = sc.start;
    const Eigen::Vector2d leg = sc.route.front().to - sc.start;
    w.start_yaw = std::atan2(leg.y(), leg.x());
    return w;
  }();
  return walk;
}

// The runner's configuration for the walk: the default building's start, `particles`, seed 1.
offline::OfflineConfig walkConfig(const Walk& walk, int particles) {
  offline::OfflineConfig config;
  config.step_length.rule_base = PDR_FUZZY_DEFAULT_BASE;
  config.filter.max_particles = particles;
  config.initial.has_position = config.initial.has_yaw = true;
  config.initial.x = walk.start.x();
  config.initial.y = walk.start.y();
  config.initial.yaw = walk.start_yaw;
  config.seed = 1;
  return config;
}

void BM_OfflineHourWalk(benchmark::State& state) {
  const Walk& walk = hourWalk();
  const auto grid =
      std::make_shared<OccupancyGrid>(io::loadMap(PDR_MAPS_DIR "/exhibition_hall.yaml").grid);
  offline::OfflineConfig config = walkConfig(walk, static_cast<int>(state.range(0)));
  config.filter.keep_lineage = state.range(1) > 0;
  config.filter.prune_lineage = state.range(1) == 1;
  std::size_t steps = 0, smoothed = 0;
  double peak = 0.0, end = 0.0;
  for (auto _ : state) {
    offline::OfflineRunner runner(config, grid);
    for (const auto& s : walk.samples) runner.addSample(s);
    steps = runner.steps().size();
    benchmark::DoNotOptimize(runner.pose());
    if (config.filter.keep_lineage) {
      const auto track = runner.smoothedPoses();
      smoothed = track.size();
      benchmark::DoNotOptimize(track.back());
      peak = runner.filter()->lineagePeakBytes() / 1e6;
      end = runner.filter()->lineageBytes() / 1e6;
    }
  }
  if (config.filter.keep_lineage) {
    state.counters["smoothed"] = static_cast<double>(smoothed);
    state.counters["lineage_MB"] = peak;
    state.counters["lineage_end_MB"] = end;
  }
  state.counters["walk_s"] = walk.duration;
  state.counters["steps"] = static_cast<double>(steps);
  // Seconds of walk per second of processing.
  state.counters["realtime_x"] =
      benchmark::Counter(walk.duration * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfflineHourWalk)
    ->Args({5000, 0})
    ->Args({5000, 1})
    ->Args({5000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_SmoothedTrack(benchmark::State& state) {
  const Walk& walk = hourWalk();
  const auto grid =
      std::make_shared<OccupancyGrid>(io::loadMap(PDR_MAPS_DIR "/exhibition_hall.yaml").grid);
  offline::OfflineConfig config = walkConfig(walk, static_cast<int>(state.range(0)));
  config.filter.keep_lineage = true;
  offline::OfflineRunner runner(config, grid);
  const std::size_t steps = static_cast<std::size_t>(state.range(1));
  for (const auto& s : walk.samples) {
    if (runner.steps().size() >= steps) break;
    runner.addSample(s);
  }
  std::size_t points = 0;
  for (auto _ : state) {
    const auto track = runner.smoothedPoses();
    points = track.size();
    benchmark::DoNotOptimize(track.back());
  }
  state.counters["steps"] = static_cast<double>(runner.steps().size());
  state.counters["points"] = static_cast<double>(points);
  state.counters["particles"] = static_cast<double>(runner.filter()->particles().size());
  state.counters["lineage_MB"] = runner.filter()->lineageBytes() / 1e6;
}
BENCHMARK(BM_SmoothedTrack)
    ->Args({2000, 300})
    ->Args({2000, 1000})
    ->Args({2000, 5000})
    ->Args({5000, 300})
    ->Args({5000, 1000})
    ->Args({5000, 5000})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

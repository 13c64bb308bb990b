// Accuracy of the offline runner's code (OfflineRunner: attitude, steps, fuzzy step length,
// particle filter) on the simulated `loop` (one lap, 97.5 m, back to its start) in the default
// building with the paper's sensor errors (Tables 1 and 2, noise, quantisation), 10 seeds.
// Figure: return-to-start error, filter and dead reckoning beside it. Goal (issue 7): filter <= 1
// m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "pdr_localization/io/map_io.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

using namespace pdr_localization;

struct LapResult {
  double filter_error = 0.0, dr_error = 0.0;
  std::size_t steps = 0, true_steps = 0;
};

LapResult runLap(const OccupancyGrid& grid, std::uint64_t seed, bool known_heading) {
  pdr_sim::Scenario sc = pdr_sim::loadScenario("loop");
  sc.sensor = pdr_sim::SensorParams::paperDefaults();
  const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, seed);
  offline::OfflineConfig config;
  config.step_length.rule_base = PDR_FUZZY_DEFAULT_BASE;
  config.filter.max_particles = 2000;
  config.initial.has_position = true;
  config.initial.x = sc.start.x();
  config.initial.y = sc.start.y();
  config.initial.has_yaw = known_heading;
  const Eigen::Vector2d first_leg = sc.route.front().to - sc.start;
  config.initial.yaw = std::atan2(first_leg.y(), first_leg.x());
  config.seed = seed;
  offline::OfflineRunner runner(config, std::make_shared<OccupancyGrid>(grid));
  for (const pdr_sim::ImuSample& s : sim.samples) {
    pdr_fusion::ImuSample x;
    x.t = sc.start_time + s.t;  // the bag's stamps
    x.accel = s.accel;
    x.gyro = s.gyro;
    runner.addSample(x);
  }
  runner.finish();
  const Eigen::Vector2d end = sim.steps.back().position;
  LapResult r;
  r.filter_error = std::hypot(runner.pose().x - end.x(), runner.pose().y - end.y());
  r.dr_error = (runner.deadReckoningInMap() - end).norm();
  r.steps = runner.steps().size();
  r.true_steps = sim.steps.size();
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A field outside its range is refused, worded as params.h words a core's field.
TEST(OfflineRunner, HeadingInvalidVarianceOutsideItsRangeIsRefused) {
  offline::OfflineConfig config;
  config.step_length.rule_base = PDR_FUZZY_DEFAULT_BASE;
  config.heading_invalid_variance = 0.0;
  try {
    offline::OfflineRunner runner(config, nullptr);
    ADD_FAILURE() << "heading_invalid_variance 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "heading_invalid_variance = 0 is outside (0, inf)");
  }
  config.heading_invalid_variance = -2.5;
  EXPECT_THROW((offline::OfflineRunner{config, nullptr}), std::invalid_argument);
}

TEST(OfflineAccuracy, LoopReturnsToStartWithinOneMetre) {
  const OccupancyGrid grid = io::loadMap(PDR_MAPS_DIR "/exhibition_hall.yaml").grid;
  std::vector<double> pf, dr;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const LapResult r = runLap(grid, seed, true);
    std::printf(
        "[ FIGURE ] loop seed %2llu: %zu of %zu steps, return-to-start error filter %.2f m, "
        "dead reckoning %.2f m\n",
        static_cast<unsigned long long>(seed), r.steps, r.true_steps, r.filter_error, r.dr_error);
    EXPECT_NEAR(static_cast<double>(r.steps), static_cast<double>(r.true_steps),
                0.05 * r.true_steps);
    pf.push_back(r.filter_error);
    dr.push_back(r.dr_error);
  }
  const double pf_mean = std::accumulate(pf.begin(), pf.end(), 0.0) / pf.size();
  const double dr_mean = std::accumulate(dr.begin(), dr.end(), 0.0) / dr.size();
  std::printf(
      "[ FIGURE ] loop, 10 seeds, paper sensor errors, 2000 particles, start pose known: "
      "return-to-start error filter median %.2f m, mean %.2f m, max %.2f m; dead "
      "reckoning median %.2f m, mean %.2f m, max %.2f m (goal: filter <= 1 m)\n",
      median(pf), pf_mean, *std::max_element(pf.begin(), pf.end()), median(dr), dr_mean,
      *std::max_element(dr.begin(), dr.end()));
  EXPECT_LE(pf_mean, 1.0);
  EXPECT_LE(median(pf), 1.0);
}

}  // namespace

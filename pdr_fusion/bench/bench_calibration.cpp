// Fit time of the calibrations (build with -DPDR_BUILD_BENCH=ON): the accelerometer's robust
// 9-parameter fit for 100 static intervals, the turntable gyro fit, and the static detection of
// a 10-minute recording.
#include <benchmark/benchmark.h>

#include "calibration_synthetic.h"
#include "pdr_fusion/calibration/gyro_calibration.h"

namespace pc = pdr_fusion::calibration;

namespace {

std::vector<pc::StaticInterval> accelIntervals(int n) {
  std::mt19937 rng(1);
  std::normal_distribution<double> n01(0.0, 1.0);
  const pdr_fusion::SensorErrorModel m = pc::testing::table1();
  std::vector<pc::StaticInterval> out;
  for (const Eigen::Vector3d& d : pc::testing::sphereDirections(n)) {
    pc::TriadSeries s;
    for (int i = 0; i < 200; ++i)
      s.push_back({i * 0.01, m.distort(pc::testing::kG * d) +
                                 0.03 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng))});
    out.push_back(pc::summarizeInterval(s, 0, s.size()));
  }
  return out;
}

void BM_AccelFit(benchmark::State& state) {
  const auto iv = accelIntervals(static_cast<int>(state.range(0)));
  pc::AccelCalibrationConfig cfg;
  for (auto _ : state) {
    auto fit = pc::calibrateAccelerometer(iv, cfg);
    benchmark::DoNotOptimize(fit);
  }
}
BENCHMARK(BM_AccelFit)->Arg(9)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_StaticDetection(benchmark::State& state) {
  std::vector<Eigen::Vector3d> dirs = pc::testing::sphereDirections(100);
  const auto rec = pc::testing::multiPoseRecording(dirs, pc::testing::table1(),
                                                   pc::testing::table2(), 0.03, 0.003, 2);
  pc::StaticDetectorConfig dc;
  dc.initial_still_duration = 10.0;
  for (auto _ : state) {
    auto det = pc::detectStaticIntervals(rec.accel, dc);
    benchmark::DoNotOptimize(det);
  }
  state.counters["samples"] = static_cast<double>(rec.accel.size());
}
BENCHMARK(BM_StaticDetection)->Unit(benchmark::kMillisecond);

void BM_GyroTurntableFit(benchmark::State& state) {
  std::vector<Eigen::Vector3d> axes;
  for (const Eigen::Vector3d& d : pc::testing::sphereDirections(12)) axes.push_back(d);
  const auto rec =
      pc::testing::turntableRecording(axes, 300.0 * M_PI / 180.0, pc::testing::table2(), 0.003, 3);
  for (auto _ : state) {
    auto fit = pc::calibrateGyroTurntableFromRecording(rec, pc::GyroTurntableConfig{});
    benchmark::DoNotOptimize(fit);
  }
}
BENCHMARK(BM_GyroTurntableFit)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

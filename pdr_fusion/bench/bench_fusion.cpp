// ns per sample of the attitude filter alone and of the whole FusionPipeline (calibration,
// attitude, heading, moving index, step detector) on a synthetic tilted walk at 100 Hz.
// Built only with -DPDR_BUILD_BENCH=ON.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "../test/synthetic_walk.h"
#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fusion/step_detector.h"

namespace {

const std::vector<pdr_fusion::ImuSample>& walk() {
  static const std::vector<pdr_fusion::ImuSample> samples = [] {
    pdr_fusion::test::WalkSpec s;
    s.walk = 60.0;
    s.turn_start = 30.0;
    return pdr_fusion::test::makeWalk(s);
  }();
  return samples;
}

void BM_AttitudeFilter(benchmark::State& state) {
  const auto& samples = walk();
  pdr_fusion::AttitudeFilter f{pdr_fusion::AttitudeConfig{}};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = samples[i];
    benchmark::DoNotOptimize(f.update(0.01, s.accel, *s.gyro));
    if (++i == samples.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AttitudeFilter);

void BM_FusionPipeline(benchmark::State& state) {
  const auto& samples = walk();
  pdr_fusion::PipelineConfig c;
  c.forward_axis = pdr_fusion::test::WalkSpec{}.mount.conjugate() * Eigen::Vector3d::UnitX();
  pdr_fusion::FusionPipeline p{c};
  std::size_t i = 0;
  double t_offset = 0.0;
  const double span = samples.back().t + 0.01;
  for (auto _ : state) {
    pdr_fusion::ImuSample s = samples[i];
    s.t += t_offset;  // keep time increasing across repetitions
    benchmark::DoNotOptimize(p.process(s));
    if (++i == samples.size()) {
      i = 0;
      t_offset += span;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FusionPipeline);

// The step detector alone, on its own input: a walk at 1.8 steps/s (forward and vertical
// oscillation per step, lateral sway per stride, a turn), continuous time.
void BM_StepDetector(benchmark::State& state) {
  const double kPi = 3.14159265358979323846, f = 1.8, dt = 0.01;
  std::vector<pdr_fusion::StepInput> in(6000);
  for (std::size_t k = 0; k < in.size(); ++k) {
    const double t = k * dt;
    pdr_fusion::StepInput& x = in[k];
    x.t = t;
    x.dt = dt;
    x.forward_accel = 1.7 * std::cos(2 * kPi * f * t);
    x.lateral_accel = 0.42 * std::cos(kPi * f * t + kPi / 4);
    x.vertical_accel = 2.0 * std::sin(2 * kPi * f * t);
    x.specific_force_norm = 9.80665 + x.vertical_accel;
    x.heading = 0.3;
    x.heading_cos = std::cos(0.3);
    x.heading_sin = std::sin(0.3);
    x.moving_index = 1.0;
    x.yaw_rate = t > 30.0 && t < 32.0 ? 1.5 : 0.0;
  }
  pdr_fusion::StepDetector d{pdr_fusion::StepDetectorConfig{}};
  std::vector<pdr_fusion::StepEvent> out;
  std::size_t i = 0;
  double t_offset = 0.0;
  for (auto _ : state) {
    pdr_fusion::StepInput x = in[i];
    x.t += t_offset;
    d.update(x, out);
    if (out.size() > 64) out.clear();
    if (++i == in.size()) {
      i = 0;
      t_offset += in.size() * dt;
    }
  }
  benchmark::DoNotOptimize(out.data());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StepDetector);

}  // namespace

BENCHMARK_MAIN();

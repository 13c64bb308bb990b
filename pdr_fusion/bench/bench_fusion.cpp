// ns per sample of the attitude filter alone and of the whole FusionPipeline (calibration,
// attitude, heading, moving index, step detector) on a synthetic tilted walk at 100 Hz.
// Built only with -DPDR_BUILD_BENCH=ON.
#include <benchmark/benchmark.h>

#include "../test/synthetic_walk.h"
#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/fusion_pipeline.h"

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

}  // namespace

BENCHMARK_MAIN();

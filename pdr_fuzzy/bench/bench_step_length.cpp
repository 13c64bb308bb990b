// Time per step-length evaluation (goal: < 2 us for the fuzzy default base).
#include <benchmark/benchmark.h>

#include <vector>

#include "pdr_fuzzy/mamdani_engine.h"
#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_fuzzy/step_length_estimator.h"

namespace {

const std::string kBase = std::string(PDR_FUZZY_CONFIG_DIR) + "/default_adult.yaml";

// Inputs spread over typical walking so every branch of the centroid is exercised.
std::vector<pdr_fuzzy::StepFeatures> inputs() {
  std::vector<pdr_fuzzy::StepFeatures> v;
  for (int i = 0; i < 37; ++i) {
    for (int j = 0; j < 29; ++j) {
      pdr_fuzzy::StepFeatures s;
      s.frequency = 1.0 + 1.6 * i / 36.0;
      s.strength = 0.1 + 1.7 * j / 28.0;
      s.vertical_p2p = 3.1416 * s.frequency * s.strength;
      s.period = 1.0 / s.frequency;
      v.push_back(s);
    }
  }
  return v;
}

void BM_FuzzyEngineEvaluate(benchmark::State& state) {
  pdr_fuzzy::MamdaniEngine engine(pdr_fuzzy::loadRuleBase(kBase));
  const auto in = inputs();
  size_t k = 0;
  for (auto _ : state) {
    const auto& s = in[k++ % in.size()];
    benchmark::DoNotOptimize(engine.evaluate(s.frequency, s.strength));
  }
}
BENCHMARK(BM_FuzzyEngineEvaluate);

void BM_FuzzyEstimatorWithVariances(benchmark::State& state) {
  pdr_fuzzy::FuzzyStepLength est(pdr_fuzzy::loadRuleBase(kBase));
  auto in = inputs();
  for (auto& s : in) {
    s.frequency_variance = 0.01;
    s.strength_variance = 0.01;
  }
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(est.estimate(in[k++ % in.size()]));
}
BENCHMARK(BM_FuzzyEstimatorWithVariances);

void BM_GaussianOutputSampled1000(benchmark::State& state) {
  pdr_fuzzy::RuleBase b = pdr_fuzzy::loadRuleBase(kBase);
  for (auto& t : b.length.terms) {
    t.mf = pdr_fuzzy::MembershipFunction::gaussian(t.mf.centre(), 0.05);
  }
  b.centroid_resolution = 1000;
  pdr_fuzzy::MamdaniEngine engine(b);
  const auto in = inputs();
  size_t k = 0;
  for (auto _ : state) {
    const auto& s = in[k++ % in.size()];
    benchmark::DoNotOptimize(engine.evaluate(s.frequency, s.strength));
  }
}
BENCHMARK(BM_GaussianOutputSampled1000);

void BM_Weinberg(benchmark::State& state) {
  pdr_fuzzy::WeinbergStepLength est(0.47, 0.05);
  const auto in = inputs();
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(est.estimate(in[k++ % in.size()]));
}
BENCHMARK(BM_Weinberg);

}  // namespace

BENCHMARK_MAIN();

// The paper's Table 3, replicated in simulation: a simulated walker with the paper's sensor
// errors (calibrated with the true model, as the paper calibrated its module) walks 50 steps of
// 30, 60 and 90 cm, two runs each. Steps come from the fusion pipeline (the paper's world-x
// velocity detector), lengths from the fuzzy base tuned on separate training walks, starting from
// the default base rescaled to the walker's height. Prints the table in the paper's layout.
// Goals, asserted for every walk: 50 of 50 steps (47-51 allowed), mean length within 2 cm whenever
// every step was detected (with steps missed, a right distance makes the mean longer: 30 m over
// 48 steps is 62.5 cm), distance error <= 2 %.
//
// The training walks: what a user tuning for this experiment walks, i.e. separate walks of short,
// normal and long steps covering the paces the test uses: 40 steps each of 30, 45, 60, 75 and
// 90 cm at the walker's own cadence for that length, other seeds than the test walks (which are
// never used for tuning). Why the paces themselves must be walked: the tuning fits each walk's
// summed length only (one equation per walk), and at short steps the simulated strength is
// mostly not the pendulum's (L / sqrt(S / f) is 0.70 m/sqrt(s) at 30 cm, 0.76 at 35 cm, 0.85 at
// 60-90 cm: the heel-strike push, whose peak does not vanish with the speed, and the sensor noise
// make a floor under the strength), so the short cells are steep and pinned only by walks at
// their pace. Measured (this test with other training sets): walks of 35-85 cm at 1.2 + L Hz
// (below the 30 cm walk's cadence and strength: extrapolation) read 30 cm +7 %; 25 and 35 cm
// walks bracketing 30 cm without walking it -4 to -10 %; the set below, with the training seeds
// 200, 300 or 400 instead of 100: 30 cm -0.2 to -1.3 %, 60 and 90 cm within 0.7 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_fuzzy/step_length_estimator.h"
#include "pdr_fuzzy/step_length_tuning.h"
#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

struct WalkRun {
  std::vector<pdr_fuzzy::StepFeatures> steps;
  size_t true_steps = 0;
  double true_distance = 0.0;
};

// Simulates the scenario and runs the fusion pipeline on its raw samples.
WalkRun walk(const pdr_sim::Scenario& scenario, uint64_t seed) {
  const pdr_sim::SimulationResult sim = pdr_sim::simulate(scenario, seed);
  pdr_fusion::PipelineConfig config;
  config.accel_calibration = scenario.sensor.accel.model;
  config.gyro_calibration = scenario.sensor.gyro.model;
  pdr_fusion::FusionPipeline pipeline(config);
  WalkRun run;
  for (const pdr_sim::ImuSample& s : sim.samples) {
    pdr_fusion::ImuSample in;
    in.t = s.t;
    in.accel = s.accel;
    in.gyro = s.gyro;
    const auto out = pipeline.process(in);
    if (!out) continue;
    for (const pdr_fusion::StepEvent& e : out->steps) {
      pdr_fuzzy::StepFeatures f;
      f.frequency = e.frequency;
      f.strength = e.strength;
      f.vertical_p2p = e.vertical_p2p;
      f.period = e.period;
      run.steps.push_back(f);
    }
  }
  run.true_steps = sim.steps.size();
  for (const auto& s : sim.steps) run.true_distance += s.length;
  return run;
}

// A straight walk of `steps` steps of `length` at `cadence`, from the paper scenario's set-up.
pdr_sim::Scenario straight(double length, double cadence, int steps) {
  pdr_sim::Scenario sc = pdr_sim::loadScenario("straight_60cm");
  sc.name = "training";
  sc.step_length = length;
  sc.cadence = cadence;
  sc.route.front().to = sc.start + Eigen::Vector2d(steps * length, 0.0);
  return sc;
}

// The simulated walker's cadence at step length L: piecewise linear through the three paper
// scenarios' (length, cadence) pairs. A walker asked for short, normal or long steps takes them at
// their own cadence for that length; this is that walker's.
double walkerCadence(double length) {
  std::vector<std::pair<double, double>> points;
  for (const char* name : {"straight_30cm", "straight_60cm", "straight_90cm"}) {
    const pdr_sim::Scenario sc = pdr_sim::loadScenario(name);
    points.emplace_back(sc.step_length, sc.cadence);
  }
  const size_t i = length < points[1].first ? 0 : 1;
  const auto& [l0, c0] = points[i];
  const auto& [l1, c1] = points[i + 1];
  return c0 + (c1 - c0) * (length - l0) / (l1 - l0);
}

TEST(Table3, ReplicationInSimulation) {
  // Training: five walks of short, normal and long steps, seeds 100-104 (the test walks: 1, 2).
  std::vector<pdr_fuzzy::Walk> training;
  const double train_lengths[] = {0.30, 0.45, 0.60, 0.75, 0.90};
  for (int i = 0; i < 5; ++i) {
    const double L = train_lengths[i];
    const WalkRun r = walk(straight(L, walkerCadence(L), 40), 100 + i);
    pdr_fuzzy::Walk w;
    w.name = "train " + std::to_string(L);
    w.steps = r.steps;
    w.distance = r.true_distance;
    training.push_back(w);
    double f = 0.0, s = 0.0;
    for (const auto& st : r.steps) {
      f += st.frequency;
      s += st.strength;
    }
    const double n = std::max<double>(1.0, static_cast<double>(r.steps.size()));
    std::printf(
        "[ FIGURE ] training walk of %.2f m steps at %.2f Hz: %zu of %zu steps detected, mean f "
        "%.2f Hz, S %.2f m/s\n",
        L, walkerCadence(L), r.steps.size(), r.true_steps, f / n, s / n);
  }
  // The subject's base: the default rescaled to the simulated walker's height, then tuned.
  pdr_fuzzy::RuleBase initial = pdr_fuzzy::loadRuleBase(PDR_DEFAULT_RULE_BASE);
  const double height = pdr_sim::loadScenario("straight_60cm").walker.height;
  pdr_fuzzy::scaleForHeight(&initial, height);
  pdr_fuzzy::TuningOptions options;
  pdr_fuzzy::TuningReport report;
  const pdr_fuzzy::RuleBase tuned = pdr_fuzzy::tuneRuleBase(initial, training, options, &report);
  std::printf(
      "[ FIGURE ] Table 3 replication: default base for a %.2f m walker tuned on %zu training "
      "walks, distance RMS %.3f -> %.3f m\n",
      height, training.size(), report.rms_before, report.rms_after);

  // The paper's layout, with the distance error added.
  std::printf("[ FIGURE ] %-10s | %-18s | %-23s | %-21s |\n", "", "step counting",
              "estimated length (cm)", "walking distance (m)");
  std::printf("[ FIGURE ] %-10s | %8s %9s | %9s %13s | %9s %11s | %7s\n", "experiment", "detected",
              "reference", "mean", "standard dev.", "estimated", "reference", "err [%]");
  int detected_total = 0, reference_total = 0;
  std::vector<std::string> features;
  for (const char* name : {"straight_30cm", "straight_90cm", "straight_60cm"}) {
    for (uint64_t seed : {1u, 2u}) {
      const pdr_sim::Scenario sc = pdr_sim::loadScenario(name);
      const WalkRun r = walk(sc, seed);
      pdr_fuzzy::FuzzyStepLength estimator(tuned), untuned(initial);
      double sum = 0.0, sq = 0.0, sum_untuned = 0.0, sum_f = 0.0, sum_s = 0.0;
      for (const pdr_fuzzy::StepFeatures& f : r.steps) {
        const double l = estimator.estimate(f).length;
        sum += l;
        sq += l * l;
        sum_untuned += untuned.estimate(f).length;
        sum_f += f.frequency;
        sum_s += f.strength;
      }
      const double n = static_cast<double>(r.steps.size());
      const double mean = n > 0 ? sum / n : 0.0;
      const double sd = n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : 0.0;
      const double error = 100.0 * (sum - r.true_distance) / r.true_distance;
      std::printf("[ FIGURE ] %-10s | %8zu %9zu | %9.2f %13.2f | %9.2f %11.2f | %7.2f\n", name + 9,
                  r.steps.size(), r.true_steps, 100.0 * mean, 100.0 * sd, sum, r.true_distance,
                  error);
      if (n > 0) {
        features.push_back(std::string(name + 9) + ": mean f " +
                           std::to_string(sum_f / n).substr(0, 4) + " Hz, S " +
                           std::to_string(sum_s / n).substr(0, 4) + " m/s, L / sqrt(S / f) " +
                           std::to_string(sc.step_length / std::sqrt(sum_s / sum_f)).substr(0, 4) +
                           ", untuned default base mean " +
                           std::to_string(100.0 * sum_untuned / n).substr(0, 5) + " cm");
      }
      detected_total += static_cast<int>(r.steps.size());
      reference_total += static_cast<int>(r.true_steps);
      EXPECT_GE(r.steps.size(), 47u) << name << " seed " << seed;
      EXPECT_LE(r.steps.size(), 51u) << name << " seed " << seed;
      EXPECT_LE(std::abs(error), 2.0) << name << " seed " << seed;
      if (r.steps.size() == r.true_steps) {
        EXPECT_NEAR(mean, sc.step_length, 0.02) << name << " seed " << seed;
      }
    }
  }
  std::printf("[ FIGURE ] %-10s | %8d %9d |\n", "total", detected_total, reference_total);
  for (const std::string& line : features) std::printf("[ FIGURE ] features %s\n", line.c_str());
}

}  // namespace

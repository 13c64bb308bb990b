// Real walks: ../shared/datasets/ipol-gait-dev (waist IMU, 20 m per trial, hand-checked
// footsteps). The steps here come from the data set's footstep annotations, not from the suite's
// step detector, so the figures show what the step-length estimators and the tuning can do with
// ideal step segmentation. Features per step (between consecutive foot strikes):
//   frequency = 1 / duration;  strength = sum | |a| - g | dt, g = mean |a| while standing before
//   the walk;  vertical_p2p = max - min of a . g_hat (g_hat: the standing gravity direction).
// Truth: the trial's 20 m cover the n annotated steps inside the trial (its TrialBoundaries);
// the n - 1 strike-to-strike intervals cover 20 (n - 1) / n m. 19 trials also annotate a few
// footsteps after the trial's end (63 in all, up to 13 s after the trial ended, off the 20 m):
// they are left out and counted (counting them made steps of 0.1 Hz and n too large). (The
// annotations' first sample of each footstep is used as its "strike"; any fixed point of the gait
// cycle gives the same step durations.)
#include <dirent.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_fuzzy/step_length_estimator.h"
#include "pdr_fuzzy/step_length_tuning.h"

using namespace pdr_fuzzy;

namespace {

// PDR_DATASETS_DIR in the environment overrides the compiled path (for worktrees that do not
// sit next to ../shared).
const std::string kData =
    std::string(std::getenv("PDR_DATASETS_DIR") ? std::getenv("PDR_DATASETS_DIR")
                                                : PDR_DATASETS_DIR) +
    "/ipol-gait-dev";
const std::string kBase = std::string(PDR_FUZZY_CONFIG_DIR) + "/default_adult.yaml";

struct Trial {
  std::string name;
  int subject = 0;
  double height = 0.0;  // [m]
  int age = 0;          // [years]
  Walk walk;
  int outside = 0;  // annotated footsteps outside the trial's boundaries (left out)
};

bool readTrial(const std::string& name, Trial* t) {
  YAML::Node meta = YAML::LoadFile(kData + "/" + name + ".json");  // JSON is YAML
  t->name = name;
  t->subject = meta["Subject"].as<int>();
  t->height = meta["Height"].as<double>() / 100.0;
  t->age = meta["Age"] ? meta["Age"].as<int>() : 0;
  std::map<long, Eigen::Vector3d> acc;
  std::ifstream in(kData + "/" + name + "_lb.txt");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double n, ax, ay, az;
    if (ls >> n >> ax >> ay >> az) acc[static_cast<long>(n)] = Eigen::Vector3d(ax, ay, az);
  }
  const long start = meta["TrialBoundaries"][0].as<long>();
  const long end = meta["TrialBoundaries"][1].as<long>();
  std::vector<long> strikes;
  for (const char* foot : {"LeftFootEvents", "RightFootEvents"}) {
    for (const auto& ev : meta[foot]) {
      const long n = ev[0].as<long>();
      if (n >= start && n <= end) {
        strikes.push_back(n);
      } else {
        ++t->outside;
      }
    }
  }
  std::sort(strikes.begin(), strikes.end());
  Eigen::Vector3d g_mean = Eigen::Vector3d::Zero();
  double g_norm = 0.0;
  int still = 0;
  for (const auto& [n, a] : acc) {
    if (n >= start - 10) break;
    g_mean += a;
    g_norm += a.norm();
    ++still;
  }
  if (still < 20 || strikes.size() < 4) return false;
  g_norm /= still;
  const Eigen::Vector3d up = g_mean.normalized();
  t->walk.name = name;
  for (size_t i = 0; i + 1 < strikes.size(); ++i) {
    StepFeatures s;
    s.period = (strikes[i + 1] - strikes[i]) / 100.0;
    s.frequency = 1.0 / s.period;
    double vmin = 1e9, vmax = -1e9;
    for (auto it = acc.lower_bound(strikes[i]); it != acc.end() && it->first < strikes[i + 1];
         ++it) {
      s.strength += std::abs(it->second.norm() - g_norm) * 0.01;
      const double v = it->second.dot(up);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
    s.vertical_p2p = vmax - vmin;
    t->walk.steps.push_back(s);
  }
  t->walk.distance = 20.0 * (strikes.size() - 1) / strikes.size();
  return true;
}

std::vector<Trial> readTrials() {
  std::vector<std::string> names;
  if (DIR* d = opendir(kData.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string f = e->d_name;
      if (f.size() > 5 && f.compare(f.size() - 5, 5, ".json") == 0)
        names.push_back(f.substr(0, f.size() - 5));
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  std::vector<Trial> trials;
  for (const std::string& n : names) {
    Trial t;
    if (readTrial(n, &t)) trials.push_back(t);
  }
  return trials;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

double distanceOf(StepLengthEstimator* est, const Walk& w) {
  double d = 0.0;
  for (const StepFeatures& s : w.steps) {
    const StepLengthEstimate e = est->estimate(s);
    if (e.valid) d += e.length;
  }
  return d;
}

struct Summary {
  double median = 0.0, p90 = 0.0;
};

Summary summarise(std::vector<double> abs_percent) {
  std::sort(abs_percent.begin(), abs_percent.end());
  Summary s;
  const size_t n = abs_percent.size();
  s.median = n % 2 ? abs_percent[n / 2] : 0.5 * (abs_percent[n / 2 - 1] + abs_percent[n / 2]);
  s.p90 = abs_percent[std::min(n - 1, static_cast<size_t>(std::ceil(0.9 * n)) - 1)];
  return s;
}

}  // namespace

TEST(IpolWalks, HeightOnlyAndLeaveOneOutTuning) {
  if (opendir(kData.c_str()) == nullptr) {
    std::printf("[ SKIP ] ipol walks: %s not found\n", kData.c_str());
    GTEST_SKIP() << kData << " not found";
  }
  const std::vector<Trial> trials = readTrials();
  ASSERT_GE(trials.size(), 40u);
  std::map<std::string, std::vector<double>> errors;  // |error| [%] per method
  auto record = [&errors](const std::string& method, double d, const Walk& w) {
    errors[method].push_back(100.0 * std::abs(d - w.distance) / w.distance);
  };
  size_t steps = 0, out_of_universe = 0, outside = 0, trials_outside = 0;
  std::map<std::string, double> predicted;  // height-only fuzzy distance per trial
  std::vector<double> true_ratio, predicted_ratio, frequencies, strengths;
  for (const Trial& t : trials) {
    steps += t.walk.steps.size();
    outside += t.outside;
    trials_outside += t.outside > 0;
    for (const StepFeatures& f : t.walk.steps) {
      frequencies.push_back(f.frequency);
      strengths.push_back(f.strength);
    }
    // Height only: the shipped default base (gait mechanics and published constants, no data
    // fitted) rescaled to the walker's height, and the height-scaled baselines.
    for (const char* model : {"fuzzy", "height", "weinberg", "kim"}) {
      StepLengthConfig c;
      c.model = model;
      c.rule_base = kBase;
      c.walker_height = t.height;
      auto est = makeStepLengthEstimator(c);
      const double d = distanceOf(est.get(), t.walk);
      record(std::string(model) + " (height only)", d, t.walk);
      if (std::string(model) == "fuzzy") {
        out_of_universe += est->counters().out_of_range;
        predicted[t.name] = d;
        const double n = static_cast<double>(t.walk.steps.size());
        true_ratio.push_back(t.walk.distance / n / t.height);
        predicted_ratio.push_back(d / n / t.height);
      }
    }
    // The previous way of adapting a base to a height: output terms only, inputs unchanged.
    {
      RuleBase b = loadRuleBase(kBase);
      scaleOutput(&b, t.height / b.reference_height);
      FuzzyStepLength fuzzy(b);
      record("fuzzy (height only, output scaled)", distanceOf(&fuzzy, t.walk), t.walk);
    }
    // Leave-one-out: tune on the subject's other trials.
    std::vector<Walk> train;
    for (const Trial& o : trials) {
      if (o.subject == t.subject && o.name != t.name) train.push_back(o.walk);
    }
    ASSERT_FALSE(train.empty()) << t.name;
    RuleBase start = loadRuleBase(kBase);
    scaleForHeight(&start, t.height);
    const RuleBase tuned = tuneRuleBase(start, train, TuningOptions(), nullptr);
    FuzzyStepLength fuzzy(tuned);
    record("fuzzy (leave-one-out tuned)", distanceOf(&fuzzy, t.walk), t.walk);
    StepLengthConfig w;
    w.model = "weinberg";
    const BaselineFit fit = fitBaseline(w, train);
    auto weinberg = makeStepLengthEstimator(fit.fitted);
    record("weinberg (leave-one-out K)", distanceOf(weinberg.get(), t.walk), t.walk);
  }
  // One population level of the height-scaled default, fitted on the other subjects' trials
  // only (leave-one-subject-out): a height-only estimate calibrated on walkers like these, never
  // on the walker measured.
  for (const Trial& t : trials) {
    double pd = 0.0, pp = 0.0;
    for (const Trial& o : trials) {
      if (o.subject == t.subject) continue;
      pd += predicted[o.name] * o.walk.distance;
      pp += predicted[o.name] * predicted[o.name];
    }
    record("fuzzy (height, level leave-subject-out)", pd / pp * predicted[t.name], t.walk);
    // One scale of the default base per walker, from the walker's other trials.
    double sd = 0.0, sp = 0.0;
    for (const Trial& o : trials) {
      if (o.subject != t.subject || o.name == t.name) continue;
      sd += predicted[o.name] * o.walk.distance;
      sp += predicted[o.name] * predicted[o.name];
    }
    record("fuzzy (leave-one-out scale)", sd / sp * predicted[t.name], t.walk);
  }
  // Not a method: the floor of the base's shape on these trials. One scale of the height-only
  // estimate fitted on all trials at once (the walker measured included): no height-only model of
  // this shape, whatever its level, does better than this on these inputs.
  double floor_scale = 0.0;
  {
    double pd = 0.0, pp = 0.0;
    for (const Trial& t : trials) {
      pd += predicted[t.name] * t.walk.distance;
      pp += predicted[t.name] * predicted[t.name];
    }
    for (const Trial& t : trials) {
      record("floor (one scale fitted on all trials)", pd / pp * predicted[t.name], t.walk);
    }
    floor_scale = pd / pp;
  }
  std::printf(
      "[ FIGURE ] ipol-gait-dev, %zu trials, %zu steps from the hand-checked footsteps "
      "(not the step detector); fuzzy inputs outside the universes: %zu\n",
      trials.size(), steps, out_of_universe);
  std::printf(
      "[ FIGURE ]   annotated footsteps after the trial's end, left out: %zu in %zu trials\n",
      outside, trials_outside);
  std::printf(
      "[ FIGURE ]   inputs 5/50/95th percentile: frequency %.2f/%.2f/%.2f Hz, strength "
      "%.2f/%.2f/%.2f m/s\n",
      percentile(frequencies, 0.05), percentile(frequencies, 0.5), percentile(frequencies, 0.95),
      percentile(strengths, 0.05), percentile(strengths, 0.5), percentile(strengths, 0.95));
  std::printf(
      "[ FIGURE ]   mean step length / height per trial, median: true %.3f, height-only fuzzy "
      "%.3f (the 0.415 h rule of thumb: 0.415)\n",
      percentile(true_ratio, 0.5), percentile(predicted_ratio, 0.5));
  // Sign and spread of the height-only error (estimated / true distance per trial).
  std::vector<double> ratio;
  for (const Trial& t : trials) ratio.push_back(predicted[t.name] / t.walk.distance);
  std::printf(
      "[ FIGURE ]   height-only fuzzy, estimated / true distance per trial: 10/50/90th "
      "percentile %.3f/%.3f/%.3f\n",
      percentile(ratio, 0.1), percentile(ratio, 0.5), percentile(ratio, 0.9));
  std::printf("[ FIGURE ]   the floor's scale (one scale fitted on all trials): %.3f\n",
              floor_scale);
  for (const auto& [method, e] : errors) {
    const Summary s = summarise(e);
    std::printf("[ FIGURE ]   %-40s distance error median %5.1f%%  90th percentile %5.1f%%\n",
                method.c_str(), s.median, s.p90);
  }
  // Per-trial distribution of the height-only error, one line per walker, and the trials at or
  // above the 90th percentile (what dominates it).
  std::map<int, std::vector<const Trial*>> by_subject;
  for (const Trial& t : trials) by_subject[t.subject].push_back(&t);
  for (const auto& [subject, list] : by_subject) {
    std::string line;
    for (const Trial* t : list) {
      const double e = 100.0 * (predicted[t->name] - t->walk.distance) / t->walk.distance;
      char cell[32];
      std::snprintf(cell, sizeof cell, " %s %+.1f", t->name.c_str(), e);
      line += cell;
    }
    std::printf("[ FIGURE ]   height-only error per trial [%%], subject %d (%.2f m, %d y):%s\n",
                subject, list.front()->height, list.front()->age, line.c_str());
  }
  const double p90_height_only = summarise(errors["fuzzy (height only)"]).p90;
  for (const Trial& t : trials) {
    const double e = 100.0 * (predicted[t.name] - t.walk.distance) / t.walk.distance;
    if (std::abs(e) < p90_height_only) continue;
    double f = 0.0, s = 0.0;
    for (const StepFeatures& st : t.walk.steps) {
      f += st.frequency;
      s += st.strength;
    }
    const double n = static_cast<double>(t.walk.steps.size());
    std::printf(
        "[ FIGURE ]   at/above the 90th percentile: %s (subject %d) %+.1f %%: %zu footsteps, steps "
        "of "
        "%.3f h, mean f %.2f Hz, S %.2f m/s\n",
        t.name.c_str(), t.subject, e, t.walk.steps.size() + 1, t.walk.distance / n / t.height,
        f / n, s / n);
  }
  // Not a method: how far any relation of this kind can go on these inputs. Power laws
  // L = c h^a S^b f^d on a grid of exponents (the pendulum relation is a = b = 1/2, d = -1/2), each
  // with its scale c fitted on all trials (in-sample: no height-only model of this family does
  // better); the best 90th percentile and the median that goes with it.
  {
    double best_p90 = 1e9, best_median = 0.0, best_a = 0.0, best_b = 0.0, best_d = 0.0;
    for (double a : {0.5, 1.0, 1.5}) {
      for (double b : {0.2, 0.25, 1.0 / 3.0, 0.4, 0.5, 0.6, 0.75}) {
        for (double d : {-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5}) {
          std::vector<double> p;
          double pd = 0.0, pp = 0.0;
          for (const Trial& t : trials) {
            double sum = 0.0;
            for (const StepFeatures& st : t.walk.steps)
              sum += std::pow(t.height, a) * std::pow(st.strength, b) * std::pow(st.frequency, d);
            p.push_back(sum);
            pd += sum * t.walk.distance;
            pp += sum * sum;
          }
          std::vector<double> e;
          for (size_t i = 0; i < trials.size(); ++i)
            e.push_back(100.0 * std::abs(pd / pp * p[i] - trials[i].walk.distance) /
                        trials[i].walk.distance);
          const Summary s = summarise(e);
          if (s.p90 < best_p90) {
            best_p90 = s.p90;
            best_median = s.median;
            best_a = a;
            best_b = b;
            best_d = d;
          }
        }
      }
    }
    std::printf(
        "[ FIGURE ]   best power law L = c h^a S^b f^d, exponents and c fitted on all trials "
        "(not a method): a %.2f b %.2f d %.2f, median %.1f%%, 90th percentile %.1f%%\n",
        best_a, best_b, best_d, best_median, best_p90);
  }
  const Summary height_only = summarise(errors["fuzzy (height only)"]);
  const Summary population = summarise(errors["fuzzy (height, level leave-subject-out)"]);
  const Summary tuned = summarise(errors["fuzzy (leave-one-out tuned)"]);
  // Measured: 5.7 % / 16.3 % height only (the earlier base, whose strength was read as a
  // sinusoid's: 18.0 % / 24.4 %, every trial long), 4.0 % / 12.0 % with the leave-subject-out
  // level, 1.9 % / 12.2 % tuned per walker; the floor of the base's shape (one scale fitted on
  // all trials) 3.8 % / 11.2 %. The guards sit a little above, so that a regression fails.
  EXPECT_LT(height_only.median, 7.0);
  EXPECT_LT(height_only.p90, 18.0);
  EXPECT_LT(population.median, 5.0);
  EXPECT_LT(population.p90, 14.0);
  EXPECT_LT(tuned.median, 3.0);
  EXPECT_LT(tuned.p90, 14.0);
  // Tuning on the walker's own walks must beat the untuned, height-scaled default.
  EXPECT_LT(tuned.median, height_only.median);
  // Strike-to-strike intervals across gaps in the annotation (in the U-turns) fall outside the
  // universes: clamped and counted, a small share of the steps.
  EXPECT_LT(out_of_universe, steps / 20);
}

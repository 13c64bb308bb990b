// Site-1 F1 of ../shared/datasets/indoor-location-site1-f1 (every trace found there: 106 handheld
// phone walks in a mall in the development split; another split of the same layout is read the
// same way through PDR_DATASETS_DIR; skipped when absent) with steps detected by our own pipeline
// (the offline runner's code: attitude, vertical-acceleration steps in handheld placement,
// height-model step length; see ownSteps for why; Kim lengths with a hand-held K from the other
// walks) from each trace's IMU recording, not simulated steps, the heading taken from the
// magnetometer at the first sample. The map is read as walkways (see the test: shops and drawn
// lines soft walls costed by depth; the plan as drawn is measured beside it). The filter starts at
// the first surveyed point, not told the heading: once with the offsets uniform over the circle,
// once with the magnetic heading prior, whose mean (the map's rotation from magnetic north, a
// building constant) and sigma come from the OTHER walks only (leave-one-out); our dead reckoning
// gets the best constant start rotation (an oracle). Also with each walk's magnetometer hard-iron
// offset fitted from its own recording and removed first (offline). Errors at the later surveyed
// points. Goal (issue 7): filter median <= 2 m and below the oracle dead reckoning; for scale, a
// naive step counter with Weinberg lengths and the oracle scores 2.1 m median, 5.2 m p90. The map,
// the leave-one-out constants and the filter's configuration come from site1_configuration.h, which
// site1_breakdown calls too; the test runs the breakdown with doc/site1.md's command for this
// configuration and requires the same figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "pdr_driver/recording_readers.h"
#include "pdr_localization/building_constants.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/offline/survey_pipeline.h"
#include "pdr_localization/trace_evaluation.h"
#include "site1_configuration.h"
#include "tool_run.h"

namespace pdr_localization {
namespace {

std::string datasetsDir() {
  const char* env = std::getenv("PDR_DATASETS_DIR");
  return env && *env ? env : PDR_DATASETS_DIR;
}

// A walk's magnetometer offset, fitted once from its own recording (offline::fitHardIron: needs the
// whole walk; the step model does not change it) and taken off every field reading; not fitted
// where the walk is too short (fewer than 100 oriented samples): its field as read.
struct HardIron {
  bool tried = false, fitted = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

// Our steps from the recording: the survey pipeline (offline/survey_pipeline.h, as
// ./pdr fit-building runs it: OfflineRunner without a map, handheld placement, the heading
// referenced to the magnetic field at the start; see the test).
// hard_iron (may be null): the walk's offset, fitted on the first call that passes it.
std::vector<StepInput> ownSteps(const std::string& imu_csv, const std::string& model, double kim_k,
                                std::string* error, HardIron* hard_iron = nullptr) {
  const pdr_driver::ReadResult r = pdr_driver::readImuCsv(imu_csv);
  if (!r.ok) {
    *error = r.error;
    return {};
  }
  // The handheld placement's defaults, as ./pdr offline --placement handheld and the nodes with
  // placement:=handheld use them: vertical-acceleration steps (the phone's forward velocity
  // follows the hand: 1.31 steps/s over the 4018 s between the first and last surveyed points,
  // far below walking's 1.6-2.0 Hz, against 1.63 from the vertical bounce) and a 1 s attitude
  // start (every recording begins walking at the first surveyed point: with the 3 s timeout the
  // first step came 3.3-3.6 s after it). See pdr_fusion::pipelineDefaults.
  // Step length: the fuzzy base reads the step strength of a pelvis sensor, which a hand-held
  // phone does not measure (with it our tracks come out 14 % long against the surveyed points).
  // "height": the cadence-only height model (0.415 h (f / 1.85 Hz)^0.72) at the walker height
  // the baselines are scaled for (1.70 m: the walkers' heights are unknown). "kim": Kim's
  // K cbrt(mean |a|) on the phone's own acceleration, K given (see the test: the handheld
  // constant from the other walks; 0: the default).
  // The heading starts at the tilt-compensated magnetic heading of the first sample
  // (mag_initial_yaw) and is carried on by the gyro alone (mag_gain 0): the steps' headings are
  // then magnetic, and the map's rotation from them is the building's (see the test). Relative
  // to the previous start at yaw 0 this rotates each walk's steps by a constant, nothing else.
  const offline::OfflineConfig config =
      offline::surveyConfig(pdr_fusion::Placement::Handheld, model, kim_k);
  EXPECT_EQ(config.pipeline.steps.method, pdr_fusion::StepMethod::VerticalAcceleration);
  std::vector<pdr_fusion::ImuSample> samples;
  for (const auto& x : r.samples) samples.push_back(offline::pipelineSample(x));
  if (hard_iron && !hard_iron->tried) {
    hard_iron->fitted = offline::fitHardIron(config, samples, &hard_iron->offset);
    hard_iron->tried = true;
  }
  if (hard_iron && hard_iron->fitted)
    samples = offline::removeHardIron(std::move(samples), hard_iron->offset);
  bool mag_aligned = false;
  // Each step's mag_yaw (the filter's optional field observation) is the step's field_yaw: the
  // circular mean of the horizontal field's direction over the step, in the heading's frame.
  std::vector<StepInput> steps = offline::surveySteps(config, samples, &mag_aligned);
  EXPECT_TRUE(mag_aligned) << imu_csv;
  return steps;
}

TEST(Site1OwnSteps, FilterWithUnknownHeadingVsOracleDeadReckoning) {
  const std::string site = datasetsDir() + "/indoor-location-site1-f1";
  if (!std::ifstream(site + "/map.yaml").good()) {
    std::printf("[ SKIP ] site1 own steps: %s/map.yaml is absent\n", site.c_str());
    GTEST_SKIP() << "dataset absent: " << site;
  }
  io::LoadOptions flat;
  flat.flatten_alpha = true;  // the walkways are transparent in floor_image.png
  // The plan as drawn: every grey line (shop fronts, labels) an impassable wall, the pale shop
  // interiors free.
  auto drawn =
      std::make_shared<WallMap>(io::loadMap(site + "/map.yaml", flat).grid, WallMapConfig());
  // The walkways: the same image read with free_thresh 0.05 (a user's own map.yaml with
  // `free_thresh: 0.05`: only the near-white walkways are free, the pale blue shops, p = 0.12,
  // and the grey outlines unknown) and the unknown cells soft, costed by their depth
  // (unknown_depth_sigma 1 m: crossing a drawn line or the edge of a shop costs little, walking
  // deep into one much; the black outer walls stay walls). 95 % of the surveyed points lie on
  // the walkways, 1.1 % in shop interiors (printed below).
  const OccupancyGrid walkway_grid = site1::walkwayGrid(site + "/map.yaml", 0.05);
  WallMapConfig soft;
  soft.unknown_depth_sigma = 1.0;
  auto walkways = std::make_shared<WallMap>(walkway_grid, soft);
  auto drawn_constraint = std::make_shared<WallConstraint>(drawn);
  auto constraint = std::make_shared<WallConstraint>(walkways);
  struct Walk {
    std::string csv;
    std::vector<StepInput> steps;
    std::vector<Waypoint> waypoints;
    WalkFit fit;  // its rotation, track scale with Kim's default K, field's map yaw
    HardIron hard_iron;
    std::vector<StepInput> hi_steps;  // the same with the walk's hard-iron offset removed
    WalkFit hi_fit;
  };
  std::vector<Walk> walks;
  long traces = 0, failed = 0, too_short = 0;  // too short: < 2 steps found or < 2 surveyed
  std::vector<double> dr_height;  // the height model's oracle dead reckoning (the former bar)
  long waypoints_total = 0, on_walkways = 0, in_shops = 0;
  long hi_unfitted = 0;  // walks too short for a hard-iron fit
  for (const std::string& id : io::listTraceIds(site + "/traces", ".imu.csv")) {
    std::string error;
    Walk w;
    w.csv = site + "/traces/" + id + ".imu.csv";
    w.waypoints = io::readWaypointCsv(site + "/traces/" + id + ".waypoints.csv");
    const auto height_steps = ownSteps(w.csv, "height", 0.0, &error);
    if (error.empty()) w.steps = ownSteps(w.csv, "kim", 0.0, &error);
    if (error.empty()) w.hi_steps = ownSteps(w.csv, "kim", 0.0, &error, &w.hard_iron);
    if (!error.empty()) {
      ADD_FAILURE() << error;
      ++failed;
      continue;
    }
    if (w.steps.size() < 2 || w.waypoints.size() < 2) {
      ++too_short;
      continue;
    }
    const auto e = oracleDeadReckoningErrors(height_steps, w.waypoints, nullptr);
    dr_height.insert(dr_height.end(), e.begin(), e.end());
    w.fit = fitWalk({w.steps, w.waypoints});
    w.hi_fit = fitWalk({w.hi_steps, w.waypoints});
    for (const Waypoint& p : w.waypoints) {
      const Eigen::Vector2i c = walkway_grid.cellOf(Eigen::Vector2d(p.x, p.y));
      ++waypoints_total;
      on_walkways += walkway_grid.contains(c.x(), c.y()) &&
                     walkway_grid.at(c.x(), c.y()) == OccupancyGrid::kFree;
      in_shops += drawn->grid().contains(c.x(), c.y()) &&
                  drawn->grid().at(c.x(), c.y()) == OccupancyGrid::kFree &&
                  walkway_grid.at(c.x(), c.y()) != OccupancyGrid::kFree;
    }
    ++traces;
    hi_unfitted += !w.hard_iron.fitted;
    walks.push_back(std::move(w));
  }
  // Leave-one-out constants need two other walks at least (a circular spread).
  ASSERT_GT(traces, 2) << site << ": fewer than 3 traces with 2 steps and 2 surveyed points";
  // The building's constants for each walk from the OTHER walks only (leave-one-out, fitBuilding
  // as ./pdr fit-building computes them from all): never this walk's.
  std::vector<WalkFit> fits;
  for (const Walk& w : walks) fits.push_back(w.fit);
  const std::vector<BuildingConstants> loo = site1::leaveOneOut(fits);
  std::vector<WalkFit> hi_fits;
  for (const Walk& w : walks) hi_fits.push_back(w.hi_fit);
  const std::vector<BuildingConstants> hi_loo = site1::leaveOneOut(hi_fits);
  // Kim's K for a hand-held phone: the default (0.604, a waist sensor's at 1.70 m) times the
  // median scale of the other walks (a placement constant).
  long steps = 0;
  double walked = 0.0, estimated = 0.0;
  std::vector<double> loo_k;
  {
    std::vector<std::vector<StepInput>> rescaled(walks.size());
    for (std::size_t i = 0; i < walks.size(); ++i) {
      const double k = site1::leaveOneOutStepConstant(
          offline::surveyConfig(pdr_fusion::Placement::Handheld, "kim", 0.0), loo[i]);
      loo_k.push_back(k);
      std::string error;
      rescaled[i] = ownSteps(walks[i].csv, "kim", k, &error);
      EXPECT_TRUE(error.empty()) << error;
      const double hi_k = site1::leaveOneOutStepConstant(
          offline::surveyConfig(pdr_fusion::Placement::Handheld, "kim", 0.0), hi_loo[i]);
      walks[i].hi_steps = ownSteps(walks[i].csv, "kim", hi_k, &error, &walks[i].hard_iron);
      EXPECT_TRUE(error.empty()) << error;
    }
    for (std::size_t i = 0; i < walks.size(); ++i) {
      Walk& w = walks[i];
      w.steps = std::move(rescaled[i]);
      for (std::size_t k = 1; k < w.waypoints.size(); ++k)
        walked += std::hypot(w.waypoints[k].x - w.waypoints[k - 1].x,
                             w.waypoints[k].y - w.waypoints[k - 1].y);
      for (const auto& s : w.steps)
        if (s.t >= w.waypoints.front().t && s.t <= w.waypoints.back().t) estimated += s.length;
      steps += static_cast<long>(w.steps.size());
    }
  }
  // The map's rotation from the magnetic heading (each walk's oracle rotation, with Kim's default
  // K: the rotation does not depend on the track's scale) is the building's (its floor plan's
  // north arrow and the local declination), so it must cluster across walks; for each walk it is
  // estimated leave-one-out, from the other walks' oracle rotations only (circular mean, and
  // their circular standard deviation as the prior's sigma). So is the map yaw of the horizontal
  // field through each walk (circular mean over its surveyed span of mag_yaw + its oracle
  // rotation).
  std::vector<double> all_dev, loo_sigma, loo_error;
  {
    const double mean = fitBuilding(fits).heading_offset_mean;
    for (const Walk& w : walks) all_dev.push_back(std::abs(wrapAngle(w.fit.rotation - mean)));
  }
  std::vector<double> pf, pf_prior, pf_drawn, pf_oracle, pf_field, pf_field_uniform, dr;
  std::vector<double> pf_smoothed;  // the field run's smoothed track (whole walk, offline)
  std::vector<double> pf_hi, pf_hi_smoothed, dr_hi;  // each walk's hard-iron offset removed
  for (std::size_t i = 0; i < walks.size(); ++i) {
    const ParticleFilterConfig prior = site1::withStartHeadingPrior(ParticleFilterConfig(), loo[i]);
    loo_sigma.push_back(prior.heading_offset_sigma);
    loo_error.push_back(std::abs(wrapAngle(walks[i].fit.rotation - prior.heading_offset_mean)));
    const Walk& w = walks[i];
    const auto ev = evaluateTrace(w.steps, w.waypoints, constraint, ParticleFilterConfig(),
                                  StepMotionConfig(), 1);
    const auto evp = evaluateTrace(w.steps, w.waypoints, constraint, prior, StepMotionConfig(), 1);
    const auto evd =
        evaluateTrace(w.steps, w.waypoints, drawn_constraint, prior, StepMotionConfig(), 1);
    // The oracle's start heading (the map yaw of the first step), as a yardstick of the map.
    double start_yaw = NAN;
    for (const auto& st : w.steps)
      if (st.t >= w.waypoints.front().t) {
        start_yaw = wrapAngle(w.fit.rotation + st.heading);
        break;
      }
    const auto evo = evaluateTrace(w.steps, w.waypoints, constraint, ParticleFilterConfig(),
                                   StepMotionConfig(), 1, 1.0, start_yaw);
    // The field through the walk observed at each step (per-step sigma 0.5 rad), the map yaw of
    // the field from the other walks.
    EXPECT_EQ(loo[i].field_walks, walks.size() - 1);  // every walk carried the field
    ParticleFilterConfig field = site1::withFieldObservation(prior, loo[i], 0.5);
    const ParticleFilterConfig field_uniform =
        site1::withFieldObservation(ParticleFilterConfig(), loo[i], 0.5);
    // The same run also smooths (keep_lineage: the filter's own draws and estimates unchanged).
    field.keep_lineage = true;
    const auto evf = evaluateTrace(w.steps, w.waypoints, constraint, field, StepMotionConfig(), 1);
    const auto evfu =
        evaluateTrace(w.steps, w.waypoints, constraint, field_uniform, StepMotionConfig(), 1);
    pf_field.insert(pf_field.end(), evf.filter_errors.begin(), evf.filter_errors.end());
    // The same filter on the steps with the walk's own hard-iron offset removed, the building's
    // constants from the other walks' corrected steps.
    ParticleFilterConfig hi = site1::withFieldObservation(
        site1::withStartHeadingPrior(ParticleFilterConfig(), hi_loo[i]), hi_loo[i], 0.5);
    hi.keep_lineage = true;
    const auto evh = evaluateTrace(w.hi_steps, w.waypoints, constraint, hi, StepMotionConfig(), 1);
    pf_hi.insert(pf_hi.end(), evh.filter_errors.begin(), evh.filter_errors.end());
    pf_hi_smoothed.insert(pf_hi_smoothed.end(), evh.smoothed_errors.begin(),
                          evh.smoothed_errors.end());
    dr_hi.insert(dr_hi.end(), evh.dead_reckoning_errors.begin(), evh.dead_reckoning_errors.end());
    pf_smoothed.insert(pf_smoothed.end(), evf.smoothed_errors.begin(), evf.smoothed_errors.end());
    pf_field_uniform.insert(pf_field_uniform.end(), evfu.filter_errors.begin(),
                            evfu.filter_errors.end());
    pf.insert(pf.end(), ev.filter_errors.begin(), ev.filter_errors.end());
    pf_prior.insert(pf_prior.end(), evp.filter_errors.begin(), evp.filter_errors.end());
    pf_drawn.insert(pf_drawn.end(), evd.filter_errors.begin(), evd.filter_errors.end());
    pf_oracle.insert(pf_oracle.end(), evo.filter_errors.begin(), evo.filter_errors.end());
    dr.insert(dr.end(), ev.dead_reckoning_errors.begin(), ev.dead_reckoning_errors.end());
  }
  const double deg = 180.0 / M_PI;
  std::printf(
      "[ FIGURE ] site1 F1 magnetic heading: map yaw - magnetic start heading (oracle) over %zu "
      "walks: |deviation from the circular mean| median %.1f deg p90 %.1f deg; leave-one-out "
      "estimate: error median %.1f deg p90 %.1f deg, sigma %.1f-%.1f deg\n",
      walks.size(), percentile(all_dev, 0.5) * deg, percentile(all_dev, 0.9) * deg,
      percentile(loo_error, 0.5) * deg, percentile(loo_error, 0.9) * deg,
      percentile(loo_sigma, 0.0) * deg, percentile(loo_sigma, 1.0) * deg);
  std::printf(
      "[ FIGURE ] site1 F1 maps and steps: %ld surveyed points, %.1f %% on the walkways, %.1f %% "
      "in shop interiors; Kim's K leave-one-out %.3f-%.3f (default %.3f); our dead reckoning "
      "with the height model at 1.70 m (the former steps) median %.2f m p90 %.2f m; filter with "
      "the magnetic prior on the plan as drawn (grey lines walls) median %.2f m p90 %.2f m; "
      "filter told the oracle start heading on the walkways median %.2f m p90 %.2f m\n",
      waypoints_total, 100.0 * on_walkways / waypoints_total, 100.0 * in_shops / waypoints_total,
      percentile(loo_k, 0.0), percentile(loo_k, 1.0), pdr_fuzzy::StepLengthConfig().kim_k,
      percentile(dr_height, 0.5), percentile(dr_height, 0.9), percentile(pf_drawn, 0.5),
      percentile(pf_drawn, 0.9), percentile(pf_oracle, 0.5), percentile(pf_oracle, 0.9));
  std::printf(
      "[ FIGURE ] site1 F1, %ld handheld traces (%ld left out: fewer than 2 steps found or 2 "
      "surveyed points), our own steps (%ld, Kim lengths with the "
      "leave-one-out K, %.0f m between the first and last surveyed points for %.0f m of straight "
      "legs), walkways map (soft unknown cells): filter with the magnetic heading prior and the "
      "field observed through the walk (leave-one-out constants) median %.2f m p90 %.2f m; "
      "with the prior only median %.2f m p90 %.2f m; field observed, start heading uniform "
      "median %.2f m p90 %.2f m; heading unknown (uniform), no field median %.2f m p90 %.2f m; "
      "our dead reckoning (oracle start heading) median %.2f m p90 %.2f m (goal: filter median "
      "<= 2 m and below dead reckoning)\n",
      traces, too_short, steps, estimated, walked, percentile(pf_field, 0.5),
      percentile(pf_field, 0.9), percentile(pf_prior, 0.5), percentile(pf_prior, 0.9),
      percentile(pf_field_uniform, 0.5), percentile(pf_field_uniform, 0.9), percentile(pf, 0.5),
      percentile(pf, 0.9), percentile(dr, 0.5), percentile(dr, 0.9));
  std::printf(
      "[ FIGURE ] site1 F1 smoothed (the same filter run, magnetic prior and field observed, its "
      "track smoothed over the whole walk by the particles' lineage: offline): median %.2f m p90 "
      "%.2f m against the filter's causal estimate median %.2f m p90 %.2f m and our dead "
      "reckoning with the oracle start heading median %.2f m p90 %.2f m\n",
      percentile(pf_smoothed, 0.5), percentile(pf_smoothed, 0.9), percentile(pf_field, 0.5),
      percentile(pf_field, 0.9), percentile(dr, 0.5), percentile(dr, 0.9));
  std::printf(
      "[ FIGURE ] site1 F1 hard iron (each walk's magnetometer offset fitted from its own "
      "recording, offline, before the run; %ld walks too short for a fit, read as they are; "
      "constants leave-one-out from the other walks' corrected steps): filter with the magnetic "
      "prior and the field observed median %.2f m "
      "p90 %.2f m, smoothed median %.2f m p90 %.2f m; our dead reckoning (oracle start heading) "
      "median %.2f m p90 %.2f m\n",
      hi_unfitted, percentile(pf_hi, 0.5), percentile(pf_hi, 0.9), percentile(pf_hi_smoothed, 0.5),
      percentile(pf_hi_smoothed, 0.9), percentile(dr_hi, 0.5), percentile(dr_hi, 0.9));
  // The phone's own constant field taken off its readings must not make the worst errors worse
  // (measured: p90 5.53 -> 4.78 m here, 4.84 -> 4.58 m on a 30-trace subset; the median's gain
  // is not seen on that subset, so it is not asserted).
  EXPECT_LT(percentile(pf_hi, 0.9), percentile(pf_field, 0.9));
  // What the walk tells later about where the walker was earlier (the start heading settled by
  // the field and the walkways after the start) must improve the estimate at the surveyed points.
  EXPECT_EQ(pf_smoothed.size(), pf_field.size());
  EXPECT_LT(percentile(pf_smoothed, 0.5), percentile(pf_field, 0.5));
  // The prior comes from other walks only; a building constant that holds must still beat
  // knowing nothing about the heading.
  EXPECT_LT(percentile(pf_prior, 0.5), percentile(pf, 0.5));
  // The field through the walk, a building constant from the other walks, must tell the heading
  // better than no field at all.
  EXPECT_LT(percentile(pf_field_uniform, 0.5), percentile(pf, 0.5));
  // The walkways reading keeps the filter nearer the truth than the plan's every line as a wall
  // (the surveyed walks cross drawn lines: particles die there).
  EXPECT_LT(percentile(pf_prior, 0.9), percentile(pf_drawn, 0.9));
  EXPECT_EQ(failed, 0);
  // site1_breakdown with the command doc/site1.md gives for this configuration must print these
  // figures (its steps, field per step, leave-one-out constants, map and filter are this test's;
  // site1_configuration.h holds what both call).
  {
    const std::string args = site +
                             " --model kim --magnetic --filter --quiet --loo-scale --free-thresh "
                             "0.05 --depth-sigma 1 --loo-prior --mag-obs 0.5 --smooth --seed 1";
    const testing::ToolRun run = testing::runTool(PDR_SITE1_BREAKDOWN_EXE, args);
    EXPECT_EQ(run.status, 0) << run.out;
    char causal[128], smoothed[128];
    std::snprintf(causal, sizeof causal, "\nfilter: median %.2f p90 %.2f ",
                  percentile(pf_field, 0.5), percentile(pf_field, 0.9));
    std::snprintf(smoothed, sizeof smoothed, "\nsmoothed: median %.2f p90 %.2f;",
                  percentile(pf_smoothed, 0.5), percentile(pf_smoothed, 0.9));
    EXPECT_NE(run.out.find(causal), std::string::npos)
        << "site1_breakdown " << args << " does not print the test's" << causal << ":\n"
        << run.out.substr(run.out.size() > 400 ? run.out.size() - 400 : 0);
    EXPECT_NE(run.out.find(smoothed), std::string::npos)
        << "site1_breakdown " << args << " does not print the test's" << smoothed;
  }
  // The straight legs between surveyed points are a lower bound of the distance walked; our
  // steps must cover at least most of it (a detector that misses the walking fails here).
  EXPECT_GT(estimated, 0.8 * walked);
}

}  // namespace
}  // namespace pdr_localization

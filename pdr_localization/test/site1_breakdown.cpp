// Developer tool (not a test): per-walk breakdown of our own handheld dead reckoning on a
// dataset laid out as indoor-location-site1-f1 (traces/<id>.imu.csv + <id>.waypoints.csv), beside
// a naive step counter (acceleration-norm peaks, Weinberg lengths on the norm, yaw rate about the
// low-passed gravity direction). For each walk: steps, the time of the first step after the first
// waypoint, the least-squares scale and rotation of the track onto the waypoints, and the oracle
// (rotation only) errors. Usage: site1_breakdown --help (site1_breakdown_options.cpp).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_driver/output_folder.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_fusion/hard_iron.h"
#include "pdr_fusion/running_hard_iron.h"
#include "pdr_fusion/step_field.h"
#include "pdr_localization/building_constants.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/offline/survey_pipeline.h"
#include "pdr_localization/trace_evaluation.h"
#include "site1_breakdown_options.h"
#include "site1_configuration.h"
#include "site1_field_maps.h"
#include "site1_smoothers.h"

using namespace pdr_localization;

namespace {

// Track positions (relative to start) at the later waypoints.
std::vector<Eigen::Vector2d> atWaypoints(const std::vector<StepInput>& steps,
                                         const std::vector<Waypoint>& wps) {
  std::vector<TrackPoint> track{{wps.front().t, 0.0, 0.0}};
  double x = 0, y = 0;
  for (const auto& s : steps) {
    if (s.t < wps.front().t) continue;
    x += s.length * std::cos(s.heading);
    y += s.length * std::sin(s.heading);
    track.push_back({s.t, x, y});
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 1; k < wps.size(); ++k) out.push_back(interpolateTrack(track, wps[k].t));
  return out;
}

// Least-squares similarity (complex z -> a z) of the track onto the waypoint offsets.
void similarity(const std::vector<Eigen::Vector2d>& p, const std::vector<Waypoint>& wps,
                double* scale, double* rot) {
  double re = 0, im = 0, nn = 0;
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const double qx = wps[k].x - wps[0].x, qy = wps[k].y - wps[0].y;
    const Eigen::Vector2d& z = p[k - 1];
    // conj(z) * q
    re += z.x() * qx + z.y() * qy;
    im += z.x() * qy - z.y() * qx;
    nn += z.squaredNorm();
  }
  *scale = nn > 0 ? std::hypot(re, im) / nn : NAN;
  *rot = std::atan2(im, re);
}

std::vector<StepInput> naiveSteps(const std::vector<pdr_driver::ImuSample>& samples, double k) {
  std::vector<StepInput> steps;
  if (samples.size() < 10) return steps;
  Eigen::Vector3d g = samples.front().accel;
  double lp = samples.front().accel.norm(), yaw = 0.0;
  double t_prev = samples.front().t, last_step = -1e9;
  double amin = 1e9, amax = -1e9, prev = lp, prev2 = lp;
  bool have_trough = false;
  double trough = 1e9;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const double dt = s.t - t_prev;
    t_prev = s.t;
    if (!(dt > 0)) continue;
    const double ag = 1.0 - std::exp(-dt / 1.0);  // gravity low-pass, 1 s
    g += ag * (s.accel - g);
    if (s.has_gyro) yaw += s.gyro.dot(g.normalized()) * dt;
    const double al = 1.0 - std::exp(-dt * 2 * M_PI * 3.0);  // 3 Hz low-pass of the norm
    lp += al * (s.accel.norm() - lp);
    amin = std::min(amin, lp);
    amax = std::max(amax, lp);
    // local max of lp
    if (prev > prev2 && prev >= lp) {
      if (have_trough && prev - trough > 1.0 && s.t - last_step > 0.3) {
        StepInput st;
        st.t = s.t;
        st.length = k * std::pow(std::max(0.0, amax - amin), 0.25);
        st.heading = yaw;
        steps.push_back(st);
        last_step = s.t;
        amin = 1e9;
        amax = -1e9;
        have_trough = false;
      }
    }
    if (prev < prev2 && prev <= lp) {
      trough = prev;
      have_trough = true;
    }
    prev2 = prev;
    prev = lp;
  }
  return steps;
}

// Yaw about the low-passed gravity direction (as naiveSteps), at every sample.
std::vector<std::pair<double, double>> naiveYaw(const std::vector<pdr_driver::ImuSample>& samples,
                                                double tau) {
  std::vector<std::pair<double, double>> out;
  if (samples.empty()) return out;
  Eigen::Vector3d g = samples.front().accel;
  double yaw = 0.0, t_prev = samples.front().t;
  for (const auto& s : samples) {
    const double dt = s.t - t_prev;
    t_prev = s.t;
    if (dt > 0) {
      g += (1.0 - std::exp(-dt / tau)) * (s.accel - g);
      if (s.has_gyro) yaw += s.gyro.dot(g.normalized()) * dt;
    }
    out.emplace_back(s.t, yaw);
  }
  return out;
}

// --walk-dir: the horizontal specific force (gravity removed, heading frame) in the device's
// heading frame: forward = the walking heading's axis (device +y, handheld), left = 90 degrees
// counter-clockwise from it.
struct HorizontalAccel {
  double t, forward, left, up;
};

enum class WalkDirMethod {
  StepPca,     // principal axis of the step-frequency component
  Pca,         // principal axis of the window-demeaned acceleration
  Quadrature,  // the step-frequency component in quadrature with the vertical one
};

// Walking direction relative to the device's forward axis [rad, counter-clockwise, |.| <= pi/2]
// from the steps with index in [first, last): the principal axis of the horizontal acceleration's
// component at the step frequency. Each window spans two steps (one stride, t_{k-2} to t_k): the
// step-frequency oscillation (forward-backward) is its second harmonic, the lateral sway (one
// cycle per stride) its first, orthogonal to it over the window, and the mean drops out too.
// Pca instead: the covariance of the window-demeaned acceleration (all frequencies). Quadrature:
// the direction of the horizontal step-frequency component a quarter period off the vertical
// one (a tilt error leaks the vertical oscillation into the horizontal in phase with it, so the
// quadrature part is free of it). Sign: towards the device's forward axis. NaN without a window.
// `linearity`: 1 - (minor / major eigenvalue) of the summed matrix (0: no axis).
double walkDirection(const std::vector<HorizontalAccel>& a, const std::vector<double>& step_t,
                     std::size_t first, std::size_t last, WalkDirMethod method,
                     double* linearity = nullptr) {
  const bool pca = method == WalkDirMethod::Pca;
  double qf = 0.0, ql = 0.0;
  double mff = 0.0, mfl = 0.0, mll = 0.0;
  int windows = 0;
  for (std::size_t k = std::max<std::size_t>(first, 2); k < std::min(last, step_t.size()); ++k) {
    const double t0 = step_t[k - 2], t1 = step_t[k];
    const double w = t1 - t0;
    if (!(w > 0.0) || w > 2.5) continue;  // not one stride (a pause between the steps)
    // The first sample after t0.
    const std::size_t i =
        std::upper_bound(a.begin(), a.end(), t0,
                         [](double t, const HorizontalAccel& x) { return t < x.t; }) -
        a.begin();
    std::complex<double> cf = 0.0, cl = 0.0, cu = 0.0;
    double sf = 0.0, sl = 0.0, sff = 0.0, sfl = 0.0, sll = 0.0;
    int n = 0;
    for (std::size_t j = i; j < a.size() && a[j].t <= t1; ++j) {
      const std::complex<double> e = std::polar(1.0, -4.0 * M_PI * (a[j].t - t0) / w);
      cf += a[j].forward * e;
      cl += a[j].left * e;
      cu += a[j].up * e;
      sf += a[j].forward;
      sl += a[j].left;
      sff += a[j].forward * a[j].forward;
      sfl += a[j].forward * a[j].left;
      sll += a[j].left * a[j].left;
      ++n;
    }
    if (n < 8) continue;
    qf += std::imag(cf * std::conj(cu)) / (n * n);
    ql += std::imag(cl * std::conj(cu)) / (n * n);
    if (pca) {
      mff += sff - sf * sf / n;
      mfl += sfl - sf * sl / n;
      mll += sll - sl * sl / n;
    } else {
      mff += std::norm(cf) / (n * n);
      mfl += std::real(cf * std::conj(cl)) / (n * n);
      mll += std::norm(cl) / (n * n);
    }
    ++windows;
  }
  if (windows == 0) return NAN;
  const double tr = mff + mll, det = mff * mll - mfl * mfl;
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  if (linearity) *linearity = 1.0 - (0.5 * tr - disc) / (0.5 * tr + disc);
  if (method == WalkDirMethod::Quadrature) {
    const double d = std::atan2(ql, qf);
    return std::abs(d) <= M_PI / 2 ? d : wrapAngle(d + M_PI);
  }
  // Principal axis of [[mff, mfl], [mfl, mll]]: angle 0.5 atan2(2 mfl, mff - mll), in
  // (-pi/2, pi/2], the half with a positive forward component.
  return 0.5 * std::atan2(2.0 * mfl, mff - mll);
}

// Factors on the oracle track's lengths for the map's view of the scale (--why).
const std::vector<double> kScaleFactors{0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2};

// The breakdown itself; main() reports what it throws (an unreadable trace or map names itself).
int breakdown(int argc, char** argv) {
  const std::string site = site1::checkBreakdownArguments(argc, argv);
  std::string model = "fuzzy";
  double naive_k = 0.45;
  bool quiet = false;
  bool quiet_hi = true;
  double init_timeout = -1.0;
  bool filter = false;
  double height = 0.0;
  std::string method;
  int particles = 5000;
  unsigned seed = 1;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--model") && i + 1 < argc)
      model = argv[++i];
    else if (!std::strcmp(argv[i], "--k") && i + 1 < argc)
      naive_k = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--quiet"))
      quiet = true;
    else if (!std::strcmp(argv[i], "--filter"))
      filter = true;
    else if (!std::strcmp(argv[i], "--height") && i + 1 < argc)
      height = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--method") && i + 1 < argc)
      method = argv[++i];
    else if (!std::strcmp(argv[i], "--particles") && i + 1 < argc)
      particles = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      seed = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--init-timeout") && i + 1 < argc)
      init_timeout = std::atof(argv[++i]);
  }
  double naive_heading_tau = 0.0;  // --naive-heading TAU: steps' headings from naiveYaw
  for (int i = 2; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--naive-heading")) naive_heading_tau = std::atof(argv[i + 1]);
  std::string track_dir;  // --track-dir DIR: the filter's track per walk as DIR/<id>.track.csv
  for (int i = 2; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--track-dir")) track_dir = argv[i + 1];
  bool mag_mode = false;
  double mag_window = 2.0;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--mag")) mag_mode = true;
    if (!std::strcmp(argv[i], "--mag-window") && i + 1 < argc) mag_window = std::atof(argv[i + 1]);
  }
  std::vector<double> mag_c;
  bool magnetic = false, loo_prior = false, oracle_start = false, no_map = false, why = false,
       smooth = false;
  double start_sigma = 1.0, ess_ratio = 0.5;
  double mag_gain = 0.0, prior_sigma_scale = 1.0;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--magnetic")) magnetic = true;
    if (!std::strcmp(argv[i], "--loo-prior")) loo_prior = true;
    if (!std::strcmp(argv[i], "--oracle-start")) oracle_start = true;
    if (!std::strcmp(argv[i], "--no-map")) no_map = true;
    if (!std::strcmp(argv[i], "--why")) why = true;
    if (!std::strcmp(argv[i], "--smooth")) smooth = true;
    if (!std::strcmp(argv[i], "--start-sigma") && i + 1 < argc)
      start_sigma = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--ess") && i + 1 < argc) ess_ratio = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--mag-gain") && i + 1 < argc) mag_gain = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--prior-sigma-scale") && i + 1 < argc)
      prior_sigma_scale = std::atof(argv[i + 1]);
  }
  // --hi-report (with --running-hard-iron): per walk, when the running estimate was known and
  // how far it ends from the whole-walk fit.
  bool hi_report = false;
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--hi-report")) hi_report = true;
  std::vector<double> hi_known, hi_fraction, hi_diff;
  std::size_t hi_walks = 0;
  using Job = Site1Walk;
  bool walk_dir = false;
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--walk-dir")) walk_dir = true;
  std::vector<Job> jobs;
  // Per job: its walk fit (fitWalk: rotation, track scale, field's map yaw, as the test's), the
  // pipeline's configuration and samples (--loo-scale runs the steps again with the other walks'
  // step constant).
  std::vector<WalkFit> job_fits;
  std::vector<offline::OfflineConfig> job_configs;
  std::vector<std::vector<pdr_fusion::ImuSample>> job_samples;
  long gated_total = 0, steps_total = 0;  // steps whose field the gate refused
  std::vector<double> all_mean_err;       // the weighted mean of all particles as the estimate
  std::vector<std::string> mag_ids;
  std::vector<double> own_err, naive_err, own_scales, naive_scales, pf_err;
  std::shared_ptr<WallConstraint> constraint;
  for (int i = 2; i < argc; ++i)
    if (!filter && !std::strcmp(argv[i], "--smoothers"))
      throw std::invalid_argument("--smoothers needs --filter");
  if (filter) {
    WallMapConfig wc;
    for (int i = 2; i < argc; ++i) {
      if (!std::strcmp(argv[i], "--crossing-weight") && i + 1 < argc)
        wc.crossing_weight = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--inflation") && i + 1 < argc)
        wc.inflation_radius = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--depth-sigma") && i + 1 < argc)
        wc.unknown_depth_sigma = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--unknown-free")) wc.unknown_is_wall = false;
    }
    // --free-thresh P: the map's free_thresh as a user's own YAML would set it (the pale shop
    // interiors, p = 0.12, become unknown below 0.12).
    double free_thresh = io::readMapYaml(site + "/map.yaml").free_thresh;
    for (int i = 2; i < argc; ++i)
      if (!std::strcmp(argv[i], "--free-thresh") && i + 1 < argc)
        free_thresh = std::atof(argv[i + 1]);
    const OccupancyGrid grid = site1::walkwayGrid(site + "/map.yaml", free_thresh);
    auto walls = std::make_shared<WallMap>(grid, wc);
    constraint = std::make_shared<WallConstraint>(walls);
  }
  ParticleFilterConfig fc;
  fc.max_particles = particles;
  fc.keep_lineage = smooth;
  std::vector<double> sm_err, dr_scaled_err;
  std::map<std::string, std::vector<double>> smoother_err;  // --smoothers, by candidate
  std::vector<std::vector<double>> scale_logs;              // per walk, per kScaleFactors (--why)
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--absolute-variance")) fc.heading_variance_increments = false;
  std::printf(
      "id steps naive first_step_delay init_t own_scale own_rot_err naive_scale own_med naive_med "
      "own_sim_med naive_sim_med\n");
  for (const std::string& id : io::listTraceIds(site + "/traces", ".imu.csv")) {
    const auto r = pdr_driver::readImuCsv(site + "/traces/" + id + ".imu.csv");
    if (!r.ok) {
      std::fprintf(stderr, "%s\n", r.error.c_str());
      continue;
    }
    const auto wps = io::readWaypointCsv(site + "/traces/" + id + ".waypoints.csv");
    offline::OfflineConfig config;
    config.pipeline = pdr_fusion::pipelineDefaults(pdr_fusion::Placement::Handheld);
    config.step_length.rule_base = PDR_FUZZY_DEFAULT_BASE;
    config.step_length.model = model;
    config.step_length.walker_height = height;
    if (init_timeout > 0) config.pipeline.attitude.init_timeout = init_timeout;
    if (magnetic) {
      config.pipeline.heading.use_magnetometer = true;
      config.pipeline.heading.mag_initial_yaw = true;
      config.pipeline.heading.mag_gain = mag_gain;
    }
    if (!method.empty()) config.pipeline.steps.method = pdr_fusion::stepMethodFromString(method);
    // --running-hard-iron: the pipeline's causal running estimate of the offset
    // (heading.mag_hard_iron running) on the readings as recorded; the steps' field_yaw and the
    // magnetic start heading read the field corrected once it is known. --running-hard-iron-wait:
    // the field is not read before (mag_hard_iron_before wait). --hi-forgetting S,
    // --hi-excitation E: its forgetting_time and min_excitation.
    for (int i = 2; i < argc; ++i) {
      pdr_fusion::HeadingConfig& h = config.pipeline.heading;
      if (!std::strcmp(argv[i], "--running-hard-iron") ||
          !std::strcmp(argv[i], "--running-hard-iron-wait")) {
        h.mag_hard_iron = pdr_fusion::MagHardIron::Running;
        if (!std::strcmp(argv[i], "--running-hard-iron-wait"))
          h.mag_hard_iron_before = pdr_fusion::MagHardIronBefore::Wait;
      }
      if (!std::strcmp(argv[i], "--hi-forgetting") && i + 1 < argc)
        h.mag_hard_iron_running.forgetting_time = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--hi-excitation") && i + 1 < argc)
        h.mag_hard_iron_running.min_excitation = std::atof(argv[i + 1]);
    }
    for (int i = 2; i < argc; ++i)
      if (!std::strcmp(argv[i], "--hard-iron") &&
          config.pipeline.heading.mag_hard_iron != pdr_fusion::MagHardIron::None)
        throw std::invalid_argument("--hard-iron and --running-hard-iron: give one");
    offline::OfflineRunner runner(config, nullptr);
    double init_t = NAN;
    // Magnetic field in the heading source's frame (orientation * body field), per sample.
    Eigen::Vector3d cur_mag = Eigen::Vector3d::Zero();
    bool cur_has_mag = false;
    std::vector<std::pair<double, Eigen::Vector3d>> field;
    std::vector<Eigen::Quaterniond> field_q;  // orientation at each field sample
    std::vector<Eigen::Vector3d> field_body;  // body-frame field at each sample
    std::vector<HorizontalAccel> haccel;      // --walk-dir
    runner.on_oriented = [&](const pdr_fusion::PipelineOutput& o) {
      if (std::isnan(init_t)) init_t = o.t - r.samples.front().t;
      if (walk_dir) {
        const Eigen::Vector3d a =
            o.orientation * o.accel - Eigen::Vector3d(0, 0, config.pipeline.steps.gravity);
        const Eigen::Vector2d& u = o.walking_direction;
        haccel.push_back(
            {o.t, a.x() * u.x() + a.y() * u.y(), u.x() * a.y() - u.y() * a.x(), a.z()});
      }
      if (cur_has_mag) {
        field.emplace_back(o.t, o.orientation * cur_mag);
        field_q.push_back(o.orientation);
        field_body.push_back(cur_mag);
      }
    };
    std::vector<pdr_fusion::ImuSample> pipeline_samples;
    double hi_known_t = NAN;  // --hi-report: the first sample the step stage's estimate was known
    for (const auto& x : r.samples) {
      cur_mag = x.mag;
      cur_has_mag = x.has_mag;
      pdr_fusion::ImuSample s = offline::pipelineSample(x);
      if (!magnetic) s.mag.reset();
      runner.addSample(s);
      if (std::isnan(hi_known_t) && runner.stepStage().hardIron().known()) hi_known_t = x.t;
      if (filter) pipeline_samples.push_back(s);
    }
    runner.finish();
    if (hi_report && config.pipeline.heading.mag_hard_iron != pdr_fusion::MagHardIron::None) {
      // The running estimate against the whole-walk fit (--hard-iron's), and how much of the
      // walk it corrected: per walk, and the medians at the end.
      pdr_fusion::HardIronFit fit(0.0);
      for (std::size_t k = 0; k < field.size(); ++k) fit.add(field_q[k], field_body[k]);
      Eigen::Vector3d h_fit = Eigen::Vector3d::Constant(NAN);
      fit.solve(&h_fit, nullptr);
      const pdr_fusion::RunningHardIron& est = runner.stepStage().hardIron();
      long corrected = 0;
      for (const auto& st : runner.steps()) corrected += st.t - st.period > hi_known_t;
      const double span = r.samples.back().t - r.samples.front().t;
      const double known_after = hi_known_t - r.samples.front().t;
      if (std::isfinite(known_after)) hi_known.push_back(known_after);
      ++hi_walks;
      hi_fraction.push_back(
          runner.steps().empty() ? 0.0 : static_cast<double>(corrected) / runner.steps().size());
      const Eigen::Vector2d d = (est.offset() - h_fit).head<2>();
      if (est.known()) hi_diff.push_back(d.norm());
      std::printf(
          "RHI %s %.1f s: known after %.1f s, %ld of %zu steps corrected, running (%.1f, %.1f, "
          "%.1f) uT (%d directions), whole walk (%.1f, %.1f, %.1f) uT, horizontal difference "
          "%.1f uT\n",
          id.c_str(), span, known_after, corrected, runner.steps().size(), 1e6 * est.offset().x(),
          1e6 * est.offset().y(), 1e6 * est.offset().z(), est.estimatedDirections(),
          1e6 * h_fit.x(), 1e6 * h_fit.y(), 1e6 * h_fit.z(), 1e6 * d.norm());
    }
    bool hard_iron = false;
    for (int i = 2; i < argc; ++i)
      if (!std::strcmp(argv[i], "--hard-iron")) hard_iron = true;
    if (hard_iron && field.size() > 100) {
      // The walk's own hard-iron offset h (body frame) and world field B: R m = B + R h in least
      // squares over the whole recording; the field then corrected to R (m - h).
      // pdr_fusion::HardIronFit without its ridge (as this option was first measured).
      pdr_fusion::HardIronFit fit(0.0);
      for (std::size_t k = 0; k < field.size(); ++k) fit.add(field_q[k], field_body[k]);
      Eigen::Vector3d h, world;
      fit.solve(&h, &world);  // field.size() > 100 >= kMinSamples
      if (!quiet_hi)
        std::printf("HI %s |h| %.1f uT |B| %.1f uT\n", id.c_str(), 1e6 * h.norm(),
                    1e6 * world.norm());
      for (std::size_t k = 0; k < field.size(); ++k)
        field[k].second = field_q[k] * (field_body[k] - h);
    }
    std::vector<StepInput> own;
    std::vector<double> step_norm, step_dip;
    for (const auto& st : runner.steps()) own.push_back(st.filterInput());
    if (hard_iron && field.size() > 100) {
      // Each step's mag_yaw from the corrected field, over the step's own samples as the
      // pipeline's field_yaw (pdr_fusion::StepField: t in (t - period, t]).
      pdr_fusion::StepField corrected(INFINITY);
      for (const auto& f : field) corrected.add(f.first, Eigen::Quaterniond::Identity(), f.second);
      // --hard-iron-after S: only the steps that begin S s after the walk's first sample (the
      // whole-walk offset with a running estimate's delay: what the delay alone costs).
      double after = -INFINITY;
      for (int i = 2; i + 1 < argc; ++i)
        if (!std::strcmp(argv[i], "--hard-iron-after")) after = std::atof(argv[i + 1]);
      for (std::size_t k = 0; k < own.size(); ++k) {
        const double begin = own[k].t - runner.steps()[k].period;
        if (begin - r.samples.front().t > after)
          own[k].mag_yaw = corrected.yawBetween(begin, own[k].t);
      }
    }
    {
      // Otherwise each step's mag_yaw is the pipeline's field_yaw (filterInput), as the test's.
      std::size_t k = 0;
      for (auto& st : own) {
        while (k < field.size() && field[k].first <= st.t) ++k;
        // norm and dip of the field at the step's end (for gating)
        if (k > 0) {
          const Eigen::Vector3d& m = field[k - 1].second;
          step_norm.push_back(m.norm());
          step_dip.push_back(std::atan2(-m.z(), std::hypot(m.x(), m.y())));
        } else {
          step_norm.push_back(NAN);
          step_dip.push_back(NAN);
        }
      }
    }
    if (naive_heading_tau > 0.0) {
      // The steps' headings replaced by the naive yaw at their times, keeping the start heading.
      const auto yaw = naiveYaw(r.samples, naive_heading_tau);
      std::size_t k = 0;
      double offset = NAN;
      for (auto& st : own) {
        while (k + 1 < yaw.size() && yaw[k + 1].first <= st.t) ++k;
        if (std::isnan(offset)) offset = st.heading - yaw[k].second;
        st.heading = wrapAngle(yaw[k].second + offset);
      }
    }
    const auto naive = naiveSteps(r.samples, naive_k);
    if (own.size() < 2 || wps.size() < 2) continue;
    double rot_o = 0, rot_n = 0;
    const auto eo = oracleDeadReckoningErrors(own, wps, &rot_o);
    const auto en = oracleDeadReckoningErrors(naive, wps, &rot_n);
    double so, ro, sn, rn;
    const auto po = atWaypoints(own, wps), pn = atWaypoints(naive, wps);
    similarity(po, wps, &so, &ro);
    similarity(pn, wps, &sn, &rn);
    // errors after the similarity fit (shape only)
    auto simErr = [&](const std::vector<Eigen::Vector2d>& p, double s, double rr) {
      std::vector<double> e;
      const double c = std::cos(rr), sn2 = std::sin(rr);
      for (std::size_t k = 1; k < wps.size(); ++k) {
        const Eigen::Vector2d& z = p[k - 1];
        e.push_back(std::hypot(wps[0].x + s * (c * z.x() - sn2 * z.y()) - wps[k].x,
                               wps[0].y + s * (sn2 * z.x() + c * z.y()) - wps[k].y));
      }
      return e;
    };
    double first = NAN;
    for (const auto& s : own)
      if (s.t >= wps.front().t) {
        first = s.t - wps.front().t;
        break;
      }
    long n_own = 0, n_naive = 0;
    for (const auto& s : own) n_own += s.t >= wps.front().t && s.t <= wps.back().t;
    for (const auto& s : naive) n_naive += s.t >= wps.front().t && s.t <= wps.back().t;
    if (mag_mode) {
      // Horizontal field direction in the heading frame over the first mag_window seconds
      // after the first waypoint (circular mean), and the map yaw of that direction under the
      // oracle rotation: a building constant if the magnetometer tells the heading.
      double sx = 0, sy = 0, nn = 0, dd = 0;
      int n = 0;
      std::vector<double> along;  // c(t) through the walk, sampled every second
      double next_t = wps.front().t;
      for (const auto& f : field) {
        if (f.first < wps.front().t) continue;
        const Eigen::Vector3d& m = f.second;
        const double psi = std::atan2(m.y(), m.x());
        if (f.first <= wps.front().t + mag_window) {
          sx += std::cos(psi);
          sy += std::sin(psi);
          nn += m.norm();
          dd += std::atan2(-m.z(), std::hypot(m.x(), m.y()));
          ++n;
        }
        if (f.first >= next_t && f.first <= wps.back().t) {
          along.push_back(wrapAngle(psi + rot_o));
          next_t += 1.0;
        }
      }
      if (n > 0) {
        const double psi0 = std::atan2(sy, sx);
        const double c = wrapAngle(psi0 + rot_o);
        mag_c.push_back(c);
        mag_ids.push_back(id);
        double ax = 0, ay = 0;
        for (double a : along) {
          ax += std::cos(a);
          ay += std::sin(a);
        }
        const double am = std::atan2(ay, ax);
        std::vector<double> dev;
        for (double a : along) dev.push_back(std::abs(wrapAngle(a - c)));
        std::printf(
            "MAG %s oracle_rot %.1f psiN0 %.1f c %.1f R %.2f norm %.1f dip %.1f walk_mean_c %.1f "
            "walk_dev_med %.1f p90 %.1f deg\n",
            id.c_str(), rot_o * 180 / M_PI, psi0 * 180 / M_PI, c * 180 / M_PI,
            std::hypot(sx, sy) / n, 1e6 * nn / n, dd / n * 180 / M_PI, am * 180 / M_PI,
            percentile(dev, 0.5) * 180 / M_PI, percentile(dev, 0.9) * 180 / M_PI);
      }
    }
    own_err.insert(own_err.end(), eo.begin(), eo.end());
    naive_err.insert(naive_err.end(), en.begin(), en.end());
    own_scales.push_back(so);
    naive_scales.push_back(sn);
    if (filter || walk_dir) {
      jobs.push_back({id, own, wps, rot_o, so, step_norm, step_dip});
      job_fits.push_back(fitWalk({own, wps}));
      job_configs.push_back(config);
      job_samples.push_back(std::move(pipeline_samples));
    }
    if (walk_dir) {
      std::vector<double> step_t;
      for (const auto& st : runner.steps()) step_t.push_back(st.t);
      const std::size_t ns = step_t.size();
      Job& jb = jobs.back();
      jb.delta = walkDirection(haccel, step_t, 0, ns, WalkDirMethod::StepPca, &jb.linearity);
      jb.delta10 = walkDirection(haccel, step_t, 0, 10, WalkDirMethod::StepPca);
      jb.delta_half1 = walkDirection(haccel, step_t, 0, ns / 2, WalkDirMethod::StepPca);
      jb.delta_half2 = walkDirection(haccel, step_t, ns / 2, ns, WalkDirMethod::StepPca);
      jb.delta_pca = walkDirection(haccel, step_t, 0, ns, WalkDirMethod::Pca);
      jb.delta_quad = walkDirection(haccel, step_t, 0, ns, WalkDirMethod::Quadrature);
      std::vector<StepInput> turned = own;  // own and runner.steps() are one to one
      for (std::size_t k = 0; k < turned.size() && k < ns; ++k) {
        const double d =
            walkDirection(haccel, step_t, k >= 10 ? k - 10 : 0, k + 11, WalkDirMethod::StepPca);
        if (std::isfinite(d)) turned[k].heading = wrapAngle(turned[k].heading + d);
      }
      jb.local_steps = turned;
    }
    if (!quiet)
      std::printf("%s %ld %ld %.2f %.2f %.3f %.1f %.3f %.2f %.2f %.2f %.2f\n", id.c_str(), n_own,
                  n_naive, first, init_t, so, 0.0, sn, percentile(eo, 0.5), percentile(en, 0.5),
                  percentile(simErr(po, so, ro), 0.5), percentile(simErr(pn, sn, rn), 0.5));
  }
  if (hi_report && !hi_known.empty()) {
    std::printf(
        "running hard iron: known in %zu of %zu walks, after median %.1f s (p90 %.1f s), steps "
        "corrected median %.0f%%, horizontal difference to the whole-walk fit median %.1f uT "
        "(p90 %.1f uT)\n",
        hi_known.size(), hi_walks, percentile(hi_known, 0.5), percentile(hi_known, 0.9),
        100.0 * percentile(hi_fraction, 0.5), 1e6 * percentile(hi_diff, 0.5),
        1e6 * percentile(hi_diff, 0.9));
  }
  if (walk_dir) {
    // The walking direction's angle delta from the device's forward axis per walk, and what
    // removing it does to the field's and the start prior's errors against the oracle rotation
    // (WHYMAG's): the steps' headings + delta rotate the oracle rotation by -delta, and the
    // building constants (leave-one-out, as the filter takes them) are then the other walks'.
    const std::size_t n = jobs.size();
    std::vector<double> field_c(n, NAN);  // the walk's mean field yaw (heading frame)
    for (std::size_t j = 0; j < n; ++j) {
      double ax = 0, ay = 0;
      for (const auto& st : jobs[j].steps)
        if (std::isfinite(st.mag_yaw) && st.t >= jobs[j].wps.front().t &&
            st.t <= jobs[j].wps.back().t) {
          ax += std::cos(st.mag_yaw);
          ay += std::sin(st.mag_yaw);
        }
      if (ax != 0 || ay != 0) field_c[j] = std::atan2(ay, ax);
    }
    // Field and prior errors [deg] of every walk with each walk's headings rotated by d(j).
    auto errors = [&](const std::function<double(std::size_t)>& d, std::vector<double>* field_err,
                      std::vector<double>* prior_err) {
      field_err->assign(n, NAN);
      prior_err->assign(n, NAN);
      for (std::size_t i = 0; i < n; ++i) {
        double nx = 0, ny = 0, px = 0, py = 0;
        for (std::size_t j = 0; j < n; ++j) {
          if (j == i || !std::isfinite(d(j))) continue;
          const double rot = jobs[j].rotation - d(j);
          px += std::cos(rot);
          py += std::sin(rot);
          if (std::isfinite(field_c[j])) {
            nx += std::cos(field_c[j] + rot);
            ny += std::sin(field_c[j] + rot);
          }
        }
        if (!std::isfinite(d(i))) continue;
        const double rot = jobs[i].rotation - d(i);
        if (std::isfinite(field_c[i]))
          (*field_err)[i] = wrapAngle(std::atan2(ny, nx) - field_c[i] - rot) * 180 / M_PI;
        (*prior_err)[i] = wrapAngle(std::atan2(py, px) - rot) * 180 / M_PI;
      }
    };
    auto absStats = [](const std::vector<double>& v, double* med, double* p90) {
      std::vector<double> a;
      for (double x : v)
        if (std::isfinite(x)) a.push_back(std::abs(x));
      *med = percentile(a, 0.5);
      *p90 = percentile(a, 0.9);
      return a.size();
    };
    auto pearson = [](const std::vector<double>& x, const std::vector<double>& y) {
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
      int m = 0;
      for (std::size_t k = 0; k < x.size(); ++k) {
        if (!std::isfinite(x[k]) || !std::isfinite(y[k])) continue;
        sx += x[k];
        sy += y[k];
        sxx += x[k] * x[k];
        syy += y[k] * y[k];
        sxy += x[k] * y[k];
        ++m;
      }
      return (sxy - sx * sy / m) / std::sqrt((sxx - sx * sx / m) * (syy - sy * sy / m));
    };
    // The oracle rotation of the rotated headings is the rotation minus delta (checked here).
    double rot_check = 0.0;
    for (const Job& j : jobs) {
      if (!std::isfinite(j.delta)) continue;
      std::vector<StepInput> turned = j.steps;
      for (auto& st : turned) st.heading = wrapAngle(st.heading + j.delta);
      double rot = 0.0;
      oracleDeadReckoningErrors(turned, j.wps, &rot);
      rot_check = std::max(rot_check, std::abs(wrapAngle(rot - (j.rotation - j.delta))));
    }
    std::vector<double> f0, p0, f1, p1, f10, p10, fp, pp, fq, pq, delta, delta10, delta_pca,
        delta_quad, d10_dev, dhalf_dev, lin;
    errors([](std::size_t) { return 0.0; }, &f0, &p0);
    errors([&](std::size_t j) { return jobs[j].delta; }, &f1, &p1);
    errors([&](std::size_t j) { return jobs[j].delta10; }, &f10, &p10);
    errors([&](std::size_t j) { return jobs[j].delta_pca; }, &fp, &pp);
    errors([&](std::size_t j) { return jobs[j].delta_quad; }, &fq, &pq);
    for (std::size_t j = 0; j < n; ++j) {
      delta.push_back(jobs[j].delta * 180 / M_PI);
      delta10.push_back(jobs[j].delta10 * 180 / M_PI);
      delta_pca.push_back(jobs[j].delta_pca * 180 / M_PI);
      delta_quad.push_back(jobs[j].delta_quad * 180 / M_PI);
      d10_dev.push_back(wrapAngle(jobs[j].delta10 - jobs[j].delta) * 180 / M_PI);
      dhalf_dev.push_back(wrapAngle(jobs[j].delta_half2 - jobs[j].delta_half1) * 180 / M_PI);
      lin.push_back(jobs[j].linearity);
      std::printf(
          "WALKDIR %s delta %.1f delta10 %.1f halves %.1f %.1f delta_pca %.1f delta_quad %.1f "
          "linearity %.2f field_err %.1f -> %.1f prior_err %.1f -> %.1f deg\n",
          jobs[j].id.c_str(), delta[j], delta10[j], jobs[j].delta_half1 * 180 / M_PI,
          jobs[j].delta_half2 * 180 / M_PI, delta_pca[j], delta_quad[j], lin[j], f0[j], f1[j],
          p0[j], p1[j]);
    }
    std::vector<double> dr_plain, dr_local;
    for (std::size_t i = 0; i < n; ++i) {
      // The lengths times the other walks' median scale, as --loo-scale.
      std::vector<double> others;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) others.push_back(jobs[j].scale);
      const double k = percentile(others, 0.5);
      for (auto* v : {&jobs[i].steps, &jobs[i].local_steps}) {
        std::vector<StepInput> scaled = *v;
        for (auto& st : scaled) st.length *= k;
        double rot = 0.0;
        const auto e = oracleDeadReckoningErrors(scaled, jobs[i].wps, &rot);
        auto& out = v == &jobs[i].steps ? dr_plain : dr_local;
        out.insert(out.end(), e.begin(), e.end());
      }
    }
    std::printf(
        "walk-dir: oracle dead reckoning (leave-one-out scale) median %.2f p90 %.2f m; each step's "
        "heading + delta of the 21 steps around it: median %.2f p90 %.2f m\n",
        percentile(dr_plain, 0.5), percentile(dr_plain, 0.9), percentile(dr_local, 0.5),
        percentile(dr_local, 0.9));
    double m, q;
    std::size_t c = absStats(delta, &m, &q);
    std::printf("walk-dir: %zu walks; |delta| median %.1f p90 %.1f deg", c, m, q);
    absStats(d10_dev, &m, &q);
    std::printf("; |delta(first 10 steps) - delta| median %.1f p90 %.1f deg", m, q);
    absStats(dhalf_dev, &m, &q);
    std::printf("; |second half - first half| median %.1f p90 %.1f deg", m, q);
    std::printf("; linearity median %.2f", percentile(lin, 0.5));
    std::printf("; oracle rotation check %.2g rad\n", rot_check);
    const std::vector<std::pair<const char*, std::pair<std::vector<double>*, std::vector<double>*>>>
        rows{{"none", {&f0, &p0}},
             {"delta", {&f1, &p1}},
             {"delta first 10 steps", {&f10, &p10}},
             {"delta by window-demeaned PCA", {&fp, &pp}},
             {"delta in quadrature with the vertical", {&fq, &pq}}};
    for (const auto& row : rows) {
      double fm, fq, pm, pq;
      absStats(*row.second.first, &fm, &fq);
      absStats(*row.second.second, &pm, &pq);
      std::printf(
          "walk-dir: subtracted %s: |field error| median %.1f p90 %.1f deg, |prior error| "
          "median %.1f p90 %.1f deg\n",
          row.first, fm, fq, pm, pq);
    }
    std::printf(
        "walk-dir: correlation of delta with the field error %.2f, with the prior error %.2f; "
        "delta_pca with the field error %.2f, delta_quad %.2f; delta with delta_pca %.2f, with "
        "delta_quad %.2f\n",
        pearson(delta, f0), pearson(delta, p0), pearson(delta_pca, f0), pearson(delta_quad, f0),
        pearson(delta, delta_pca), pearson(delta, delta_quad));
    // Without the walks whose delta is far (> 30 degrees) from the median (the outliers).
    const double dmed = percentile(delta, 0.5);
    std::vector<double> dt, ft;
    for (std::size_t j = 0; j < n; ++j)
      if (std::abs(delta[j] - dmed) <= 30.0) {
        dt.push_back(delta[j]);
        ft.push_back(f0[j]);
      }
    std::printf(
        "walk-dir: delta median %.1f deg; the %zu walks within 30 deg of it: correlation with the "
        "field error %.2f\n",
        dmed, dt.size(), pearson(dt, ft));
  }
  if (filter) {
    StepMotionConfig mc;
    for (int i = 2; i < argc; ++i) {
      if (!std::strcmp(argv[i], "--offset-walk") && i + 1 < argc)
        mc.offset_walk_sigma = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--scale-walk") && i + 1 < argc)
        mc.scale_walk_sigma = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--heading-min") && i + 1 < argc)
        mc.heading_sigma_min = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--length-min") && i + 1 < argc)
        mc.length_sigma_min = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--scale-sigma") && i + 1 < argc)
        fc.initial_scale_sigma = std::atof(argv[i + 1]);
    }
    fc.resample_ess_ratio = ess_ratio;
    double gate_norm = 0.0, gate_dip = 0.0;  // --gate-norm UT, --gate-dip DEG
    for (int i = 2; i + 1 < argc; ++i) {
      if (!std::strcmp(argv[i], "--gate-norm")) gate_norm = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--gate-dip")) gate_dip = std::atof(argv[i + 1]);
    }
    double mag_obs_sigma = 0.0;  // --mag-obs SIGMA: the field through the walk observed
    for (int i = 2; i + 1 < argc; ++i)
      if (!std::strcmp(argv[i], "--mag-obs")) mag_obs_sigma = std::atof(argv[i + 1]);
    bool loo_scale = false;
    for (int i = 2; i < argc; ++i)
      if (!std::strcmp(argv[i], "--loo-scale")) loo_scale = true;
    std::vector<double> scaled_dr;
    // Each walk's building constants from the OTHER walks (fitBuilding leave-one-out, as the
    // test's): start-heading prior, field's map yaw, step scale.
    const std::vector<BuildingConstants> loo = site1::leaveOneOut(job_fits);
    if (loo_scale) {
      // Each walk's steps run again with the step model's constant times the median scale of the
      // OTHER walks (a placement constant), as the test's; their lengths and length variances
      // replace the first run's (the same steps: the constant changes nothing else). The fuzzy
      // model has no one constant: its lengths are multiplied by the scale, variances by its
      // square.
      for (std::size_t ji = 0; ji < jobs.size(); ++ji) {
        std::vector<StepInput>& steps = jobs[ji].steps;
        if (job_configs[ji].step_length.model == "fuzzy") {
          for (auto& st : steps) {
            st.length *= loo[ji].step_scale;
            st.length_variance *= loo[ji].step_scale * loo[ji].step_scale;
          }
        } else {
          const offline::OfflineConfig again = site1::withStepConstant(
              job_configs[ji], site1::leaveOneOutStepConstant(job_configs[ji], loo[ji]));
          const std::vector<StepInput> rerun =
              offline::surveySteps(again, job_samples[ji], nullptr);
          if (rerun.size() != steps.size())
            throw std::logic_error(jobs[ji].id + ": the steps run again with the step constant " +
                                   "are " + std::to_string(rerun.size()) + ", not " +
                                   std::to_string(steps.size()));
          for (std::size_t k = 0; k < steps.size(); ++k) {
            if (rerun[k].t != steps[k].t)
              throw std::logic_error(jobs[ji].id + ": step " + std::to_string(k) +
                                     " run again with the step constant moved in time");
            steps[k].length = rerun[k].length;
            steps[k].length_variance = rerun[k].length_variance;
          }
        }
      }
      for (std::size_t ji = 0; ji < jobs.size(); ++ji) {
        double rot = 0;
        const auto e = oracleDeadReckoningErrors(jobs[ji].steps, jobs[ji].wps, &rot);
        scaled_dr.insert(scaled_dr.end(), e.begin(), e.end());
      }
      std::printf("loo-scale: oracle dead reckoning median %.2f p90 %.2f\n",
                  percentile(scaled_dr, 0.5), percentile(scaled_dr, 0.9));
    }
    // --smoothers: the candidate offline smoothers (site1_smoothers.h) beside the causal filter
    // and the genealogy smoother of the same run; --lags L1,L2,.. (steps; default 10,20,40),
    // --ffbsi M (backward-simulated trajectories; default 0: none), --no-two-pass.
    bool smoothers = false;
    SmootherCandidates candidates;
    for (int i = 2; i < argc; ++i) {
      if (!std::strcmp(argv[i], "--smoothers")) smoothers = true;
      if (!std::strcmp(argv[i], "--no-two-pass")) candidates.two_pass = false;
      if (!std::strcmp(argv[i], "--ffbsi") && i + 1 < argc) {
        char* end = nullptr;
        const long m = std::strtol(argv[i + 1], &end, 10);
        if (end == argv[i + 1] || *end || m < 0 || m > 100000)
          throw std::invalid_argument(std::string("--ffbsi ") + argv[i + 1] +
                                      ": not a count of trajectories in [0, 100000]");
        candidates.ffbsi_trajectories = static_cast<int>(m);
      }
      if (!std::strcmp(argv[i], "--lags") && i + 1 < argc) {
        candidates.lags.clear();
        for (const char* c = argv[i + 1]; *c;) {
          char* end = nullptr;
          const long v = std::strtol(c, &end, 10);
          if (end == c || v <= 0 || (*end && *end != ','))
            throw std::invalid_argument(std::string("--lags ") + argv[i + 1] +
                                        ": not a comma-separated list of steps > 0");
          candidates.lags.push_back(static_cast<int>(v));
          c = *end == ',' ? end + 1 : end;
        }
      }
    }
    for (int i = 2; i + 1 < argc; ++i) {
      if (!std::strcmp(argv[i], "--field-map"))
        printFieldDirectionMap(jobs, std::atof(argv[i + 1]));
      if (!std::strcmp(argv[i], "--norm-map"))
        printFieldNormMap(jobs, std::atof(argv[i + 1]), seed);
    }
    for (std::size_t ji = 0; ji < jobs.size(); ++ji) {
      const std::string& id = jobs[ji].id;
      const std::vector<StepInput>& own = jobs[ji].steps;
      const std::vector<Waypoint>& wps = jobs[ji].wps;
      if (loo_prior) {
        // The other walks' oracle rotations (magnetic steps: the map's rotation from the field):
        // their circular mean and standard deviation (the test's prior), the sigma times
        // --prior-sigma-scale.
        fc = site1::withStartHeadingPrior(fc, loo[ji]);
        fc.heading_offset_sigma = std::min(M_PI, prior_sigma_scale * fc.heading_offset_sigma);
      }
      std::vector<StepInput> gated_steps = jobs[ji].steps;
      if (mag_obs_sigma > 0.0) {
        // The map yaw of the field from the OTHER walks: each walk's circular mean of
        // mag_yaw + its oracle rotation (fitWalk), averaged on the circle.
        if (gate_norm > 0.0 || gate_dip > 0.0) {
          std::vector<double> ns, ds;
          for (std::size_t j = 0; j < jobs.size(); ++j) {
            if (j == ji) continue;
            for (double v : jobs[j].norm)
              if (std::isfinite(v)) ns.push_back(v);
            for (double v : jobs[j].dip)
              if (std::isfinite(v)) ds.push_back(v);
          }
          const double rn = percentile(ns, 0.5), rd = percentile(ds, 0.5);
          long gated = 0;
          for (std::size_t k = 0; k < gated_steps.size(); ++k) {
            const double n = jobs[ji].norm[k], d = jobs[ji].dip[k];
            if ((gate_norm > 0.0 && !(std::abs(n - rn) <= gate_norm * 1e-6)) ||
                (gate_dip > 0.0 && !(std::abs(d - rd) <= gate_dip * M_PI / 180))) {
              gated_steps[k].mag_yaw = NAN;
              ++gated;
            }
          }
          gated_total += gated;
          steps_total += static_cast<long>(gated_steps.size());
        }
        fc = site1::withFieldObservation(fc, loo[ji], mag_obs_sigma);
      }
      double start_yaw = NAN;
      if (oracle_start) {
        for (const auto& st : own)
          if (st.t >= wps.front().t) {
            start_yaw = wrapAngle(jobs[ji].rotation + st.heading);
            break;
          }
      }
      std::shared_ptr<const MapConstraint> used = constraint;
      if (no_map)
        used =
            std::make_shared<NoConstraint>(Eigen::Vector2d(-1e4, -1e4), Eigen::Vector2d(1e4, 1e4));
      const auto ev = evaluateTrace(gated_steps, wps, used, fc, mc, seed, start_sigma, start_yaw);
      if (smoothers) {
        if (!std::isnan(start_yaw))
          throw std::invalid_argument("--smoothers: not with --oracle-start");
        for (auto& [name, e] :
             candidateSmootherErrors(gated_steps, wps, used, fc, mc, seed, start_sigma, candidates))
          smoother_err[name].insert(smoother_err[name].end(), e.begin(), e.end());
      }
      if (!quiet) {
        // Truth support: share of weight within 3 m of the waypoint, nearest particle.
        ParticleFilter pf(fc, std::make_shared<StepMotionModel>(mc), constraint,
                          RandomEngine(seed));
        pf.initKnownPosition(Eigen::Vector2d(wps[0].x, wps[0].y), Eigen::Matrix2d::Identity(), 0.0);
        std::size_t k = 1;
        std::vector<TrackPoint> all_track{{wps.front().t, wps.front().x, wps.front().y}};
        if (!quiet) std::printf("SUP %s", id.c_str());
        for (const auto& st : own) {
          if (st.t < wps.front().t) continue;
          while (k < wps.size() && wps[k].t <= st.t) {
            double near = 1e9, share = 0;
            for (const auto& q : pf.particles()) {
              const double d = std::hypot(q.x - wps[k].x, q.y - wps[k].y);
              near = std::min(near, d);
              if (d < 3.0) share += q.weight;
            }
            if (!quiet)
              std::printf(" [%.1f %.2f n%zu c%d]", near, share, pf.particles().size(),
                          pf.estimate().clusters);
            ++k;
          }
          pf.update(st);
          double mx = 0, my = 0;
          for (const auto& q : pf.particles()) {
            mx += q.weight * q.x;
            my += q.weight * q.y;
          }
          all_track.push_back({st.t, mx, my});
        }
        for (std::size_t k2 = 1; k2 < wps.size(); ++k2) {
          const Eigen::Vector2d p = interpolateTrack(all_track, wps[k2].t);
          all_mean_err.push_back(std::hypot(p.x() - wps[k2].x, p.y() - wps[k2].y));
        }
        if (!quiet) std::printf("\n");
      }
      if (why) {
        // Where the error comes from, against the oracle (rotation of these scaled steps).
        double rot = 0.0;
        const auto dre = oracleDeadReckoningErrors(own, wps, &rot);
        const double true_scale = trackScale(own, wps);
        // The same filter run again (same seed and initialisation as evaluateTrace): offset error
        // of the estimate after k steps, its scale at the end, the main cluster's weight share.
        ParticleFilter pf(fc, std::make_shared<StepMotionModel>(mc), used, RandomEngine(seed));
        if (std::isnan(start_yaw)) {
          pf.initKnownPosition(Eigen::Vector2d(wps[0].x, wps[0].y),
                               Eigen::Matrix2d::Identity() * start_sigma * start_sigma, 0.0);
        } else {
          double h0 = 0.0;
          for (const auto& st : own)
            if (st.t >= wps.front().t) {
              h0 = st.heading;
              break;
            }
          const double v = start_sigma * start_sigma;
          pf.initGaussian(Eigen::Vector3d(wps[0].x, wps[0].y, start_yaw),
                          Eigen::Vector3d(v, v, 0.01).asDiagonal(), h0);
        }
        std::vector<double> off_err;
        double cw_sum = 0.0;
        long n = 0;
        for (const auto& st : own) {
          if (st.t < wps.front().t) continue;
          pf.update(st);
          off_err.push_back(std::abs(wrapAngle(pf.estimate().heading_offset - rot)) * 180 / M_PI);
          cw_sum += pf.estimate().cluster_weight;
          ++n;
        }
        auto at = [&](std::size_t k) {
          return off_err.empty() ? NAN : off_err[std::min(k, off_err.size() - 1)];
        };
        // The map's factor along the oracle dead-reckoned track and along the surveyed legs.
        double dr_log = 0.0, legs_log = 0.0;
        long dr_hit = 0, legs_hit = 0;
        if (constraint) {
          const WallMap& wm = constraint->map();
          double x = wps[0].x, y = wps[0].y;
          for (const auto& st : own) {
            if (st.t < wps.front().t || st.t > wps.back().t) continue;
            const double nx = x + st.length * std::cos(st.heading + rot);
            const double ny = y + st.length * std::sin(st.heading + rot);
            const double f = wm.segmentFactor(Eigen::Vector2d(x, y), Eigen::Vector2d(nx, ny));
            dr_log += std::log(std::max(f, 1e-300));
            dr_hit += f < 0.5;
            x = nx;
            y = ny;
          }
          for (std::size_t k = 1; k < wps.size(); ++k) {
            const double f = wm.segmentFactor(Eigen::Vector2d(wps[k - 1].x, wps[k - 1].y),
                                              Eigen::Vector2d(wps[k].x, wps[k].y));
            legs_log += std::log(std::max(f, 1e-300));
            legs_hit += f < 0.5;
          }
        }
        // The map's log factor along the oracle track (the walk's least-squares scale and
        // rotation) with its lengths multiplied by m: does the map prefer a shorter track?
        if (constraint) {
          const WallMap& wm = constraint->map();
          std::printf("WHYSCALE %s", id.c_str());
          std::vector<double> row;
          for (double m : kScaleFactors) {
            double x = wps[0].x, y = wps[0].y, lg = 0.0;
            for (const auto& st : own) {
              if (st.t < wps.front().t || st.t > wps.back().t) continue;
              const double l = m * true_scale * st.length;
              const double nx = x + l * std::cos(st.heading + rot);
              const double ny = y + l * std::sin(st.heading + rot);
              lg += std::log(std::max(
                  wm.segmentFactor(Eigen::Vector2d(x, y), Eigen::Vector2d(nx, ny)), 1e-300));
              x = nx;
              y = ny;
            }
            std::printf(" %.2f:%.2f", m, lg);
            row.push_back(lg);
          }
          std::printf("\n");
          scale_logs.push_back(row);
        }
        // The start prior's and the walk's field's errors against the oracle rotation.
        double fx = 0.0, fy = 0.0;
        for (const auto& st : own)
          if (std::isfinite(st.mag_yaw) && st.t >= wps.front().t && st.t <= wps.back().t) {
            fx += std::cos(fc.mag_north_yaw - st.mag_yaw);
            fy += std::sin(fc.mag_north_yaw - st.mag_yaw);
          }
        std::printf("WHYMAG %s prior_err %.1f field_err %.1f\n", id.c_str(),
                    wrapAngle(fc.heading_offset_mean - rot) * 180 / M_PI,
                    wrapAngle(std::atan2(fy, fx) - rot) * 180 / M_PI);
        std::printf(
            "WHY %s wps %zu steps %ld dr_med %.2f pf_med %.2f gap %.2f off_err_deg 1:%.1f 5:%.1f "
            "10:%.1f 20:%.1f 40:%.1f end:%.1f scale_est %.3f scale_true %.3f cluster_w %.2f "
            "dr_track_log %.1f dr_steps_below_half %ld legs_log %.1f legs_below_half %ld "
            "deaths %ld sm_med %.2f\n",
            id.c_str(), wps.size(), n, percentile(dre, 0.5), percentile(ev.filter_errors, 0.5),
            percentile(ev.filter_errors, 0.5) - percentile(dre, 0.5), at(0), at(4), at(9), at(19),
            at(39), off_err.empty() ? NAN : off_err.back(), pf.estimate().scale, true_scale,
            n ? cw_sum / n : NAN, dr_log, dr_hit, legs_log, legs_hit, ev.stats.deaths,
            percentile(ev.smoothed_errors, 0.5));
      }
      if (!track_dir.empty()) {
        pdr_driver::createFolder(track_dir);
        const std::string path = track_dir + "/" + id + ".track.csv";
        FILE* f = std::fopen(path.c_str(), "w");
        if (!f) throw std::runtime_error(path + ": cannot write");
        for (const auto& p : ev.filter_track) std::fprintf(f, "%.3f,%.3f,%.3f\n", p.t, p.x, p.y);
        if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
      }
      pf_err.insert(pf_err.end(), ev.filter_errors.begin(), ev.filter_errors.end());
      sm_err.insert(sm_err.end(), ev.smoothed_errors.begin(), ev.smoothed_errors.end());
      dr_scaled_err.insert(dr_scaled_err.end(), ev.dead_reckoning_errors.begin(),
                           ev.dead_reckoning_errors.end());
      if (!quiet) {
        std::printf("PF %s med %.2f max %.2f deaths %ld rev %ld glob %ld prior_err %.1f deg errs",
                    id.c_str(), percentile(ev.filter_errors, 0.5),
                    percentile(ev.filter_errors, 1.0), ev.stats.deaths, ev.stats.revivals,
                    ev.stats.global_injections,
                    wrapAngle(jobs[ji].rotation - fc.heading_offset_mean) * 180 / M_PI);
        for (double e : ev.filter_errors) std::printf(" %.1f", e);
        std::printf("\n");
      }
    }
  }
  std::printf(
      "own: median %.2f p90 %.2f, scale median %.3f p10 %.3f p90 %.3f | naive (K %.2f): median "
      "%.2f p90 %.2f scale median %.3f\n",
      percentile(own_err, 0.5), percentile(own_err, 0.9), percentile(own_scales, 0.5),
      percentile(own_scales, 0.1), percentile(own_scales, 0.9), naive_k, percentile(naive_err, 0.5),
      percentile(naive_err, 0.9), percentile(naive_scales, 0.5));
  if (mag_mode && !mag_c.empty()) {
    double ax = 0, ay = 0;
    for (double a : mag_c) {
      ax += std::cos(a);
      ay += std::sin(a);
    }
    const double mean = std::atan2(ay, ax);
    std::vector<double> dev;
    for (double a : mag_c) dev.push_back(std::abs(wrapAngle(a - mean)));
    std::printf(
        "magnetic: %zu traces, map yaw of the horizontal field: circular mean %.1f deg, R %.3f, "
        "|deviation| median %.1f p90 %.1f max %.1f deg\n",
        mag_c.size(), mean * 180 / M_PI, std::hypot(ax, ay) / mag_c.size(),
        percentile(dev, 0.5) * 180 / M_PI, percentile(dev, 0.9) * 180 / M_PI,
        percentile(dev, 1.0) * 180 / M_PI);
  }
  if (steps_total > 0)
    std::printf("gate: %ld of %ld steps' field refused\n", gated_total, steps_total);
  if (!scale_logs.empty()) {
    // Per factor m: the median over walks of the map's log factor along the oracle track with
    // its lengths times m, and in how many walks it is above / below that of m = 1.
    std::printf(
        "map along the oracle track, lengths x m (median log factor; walks above / below m = 1):");
    const std::size_t one = 4;  // kScaleFactors[4] == 1
    for (std::size_t k = 0; k < kScaleFactors.size(); ++k) {
      std::vector<double> v;
      int above = 0, below = 0;
      for (const auto& r : scale_logs) {
        v.push_back(r[k]);
        above += r[k] > r[one] + 1e-9;
        below += r[k] < r[one] - 1e-9;
      }
      std::printf(" %.2f: %.2f (%d/%d)", kScaleFactors[k], percentile(v, 0.5), above, below);
    }
    std::printf("\n");
  }
  for (const auto& [name, e] : smoother_err)
    std::printf("SMOOTHER %-12s median %.2f p90 %.2f (%zu points)\n", name.c_str(),
                percentile(e, 0.5), percentile(e, 0.9), e.size());
  if (filter && smooth)
    std::printf("smoothed: median %.2f p90 %.2f; oracle dead reckoning median %.2f p90 %.2f\n",
                percentile(sm_err, 0.5), percentile(sm_err, 0.9), percentile(dr_scaled_err, 0.5),
                percentile(dr_scaled_err, 0.9));
  if (filter)
    std::printf("filter: median %.2f p90 %.2f (mean of all particles: median %.2f p90 %.2f)\n",
                percentile(pf_err, 0.5), percentile(pf_err, 0.9), percentile(all_mean_err, 0.5),
                percentile(all_mean_err, 0.9));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return breakdown(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "site1_breakdown: %s\n", e.what());
    return 1;
  }
}

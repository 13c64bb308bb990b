// pdr_offline: the whole live pipeline (attitude, steps, step length, particle filter on a map)
// on a recording, without a ROS master (OfflineRunner, the nodes' cores chained as their topics
// chain them). Writes into --out DIR:
//   steps.csv       t,length,frequency,strength,heading,vertical_p2p   (one row per step; t in the
//                   input's own time base + --time-offset [s], length [m], frequency [Hz], strength
//                   [m/s], heading [rad, ENU yaw, the heading source's frame; nan when
//                   unavailable], vertical_p2p [m/s^2])
//   poses.csv       t,x,y,yaw,var_x,var_y,var_yaw,floor  (the start, then one row per step: the
//                   filter's estimate with --map, dead reckoning without; map frame; floor: the
//                   map's floor, --floor unless --barometer changed it)
//   result.bag      imu/data_raw, pdr/steps, pdr/pose, particlecloud, pdr/path, /tf (map -> odom
//                   -> base_link) and the latched map, for rviz (rosbag play --clock); with
//                   --barometer also floor (std_msgs/Int32) and the new floor's map at a change
//   trajectory.png  the map around the walk, the estimate, dead reckoning and the particles at a
//                   few moments
//   smoothed.csv    t,x,y,yaw,floor  (--smooth: the filter's track smoothed over the whole input,
//                   the rows of poses.csv with their floors; also pdr/smoothed_path in
//                   result.bag, violet in the plot)
//   waypoints.csv   t,x,y  (the surveyed waypoints: --waypoints, or the recording's own; same
//                   time base and frame as poses.csv), drawn in the plot
//   errors.csv      t,x,y,scored,estimate_x,estimate_y,error,oracle_error[,smoothed_x,
//                   smoothed_y,smoothed_error]  (one row per waypoint after the first, the start:
//                   the estimate at its time and its distance [m]; oracle_error: dead reckoning
//                   with the oracle rotation; scored 0 and NaN more than kSpanTolerance, 1 s,
//                   outside the recording's span), and the
//                   summary line (median, p90, max)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "offline_options.h"
#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
#include "pdr_fusion/calibration/mag_offset_store.h"
#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/offline/survey_pipeline.h"
#include "recording_input.h"
#include "result_bag.h"
#include "run_outputs.h"
#include "run_record.h"
#include "run_scores.h"

namespace {

using namespace pdr_localization;
using namespace offline_tool;

// Whether --mag-hard-iron walk fits the walk's own offset in a first pass: for the run, or, when
// --mag-offset gives the run's, for --mag-offset-out's store alone.
bool hardIronPass(const Options& o) {
  return o.mag_hard_iron == "walk" && (o.mag_offset.empty() || !o.mag_offset_out.empty());
}

// The run: the input through the runner into the outputs, then the summary. Throws
// std::runtime_error naming the input or the output file at fault.
void run(const Options& o, const std::shared_ptr<const OccupancyGrid>& map,
         offline::OfflineRunner& runner) {
  RunWaypoints waypoints(o);  // a --waypoints file with a bad row fails before the run
  pdr_driver::createFolder(o.out_dir);
  removeStaleOutputs(o);
  offline_tool::RunTables tables(o.out_dir);
  const std::string bag_path = o.out_dir + "/result.bag";
  auto bagError = [&](const std::exception& e) {
    return std::runtime_error(bag_path + ": " + e.what());
  };
  std::unique_ptr<offline_tool::ResultBag> bag;
  try {
    bag = std::make_unique<offline_tool::ResultBag>(bag_path, o.write_bag);
  } catch (const std::exception& e) {
    throw bagError(e);
  }

  offline_tool::TrajectoryRecord record;
  record.snapshot(runner.filter());
  std::vector<TrackPoint> estimate;  // poses.csv's positions, to score at the waypoints
  auto writePose = [&](const offline::OfflinePose& p) {
    tables.writePose(p);
    record.addPose(p, runner.deadReckoningInMap());
    estimate.push_back({p.t, p.x, p.y});
  };
  runner.on_oriented = [&](const pdr_fusion::PipelineOutput& out) { bag->writeOriented(out); };
  runner.on_floor = [&](double t, int floor, const OccupancyGrid& map) {
    bag->writeFloor(floor, t);
    bag->writeMap(map, t);
    std::fprintf(stderr, "pdr_offline: t = %.2f s: floor %d (altitude %.2f m)\n", t, floor,
                 runner.floorTracker()->altitude());
  };
  runner.on_step = [&](const offline::OfflineStep& s, const offline::OfflinePose& p) {
    tables.writeStep(s);
    writePose(p);
    bag->writeStep(s, p, runner.odometry(), runner.filter(), false);
    record.stepAt(s.t, runner.filter());
  };
  bool first = true;
  auto feed = [&](const pdr_fusion::ImuSample& s, const sensor_msgs::Imu* msg) {
    if (first) {
      offline::OfflinePose p0 = runner.pose();
      p0.t = s.t;
      writePose(p0);
      bag->setFirstTime(s.t);
      if (map) bag->writeMap(*map, s.t);
      if (o.barometer) bag->writeFloor(runner.floor(), s.t);
      first = false;
    }
    if (bag->enabled()) bag->writeImu(msg ? *msg : offline_tool::toImuMsg(s, bag->stampOf(s.t)));
    runner.addSample(s);
  };
  ProgressBar progress;
  std::size_t n = 0;
  double t_begin = 0.0, t_end = 0.0;
  try {
    n = readInput(
        o,
        [&](double t0, double t1) {
          record.setSpan(t0, t1);
          t_begin = t0;
          t_end = t1;
        },
        feed, [&](double f) { progress.show(f); },
        [&](double t, double pressure) { runner.addPressure(t, pressure); },
        waypoints.recordingWanted(),
        // a first pass (--forward-axis auto's, --mag-hard-iron walk's) said what the input holds
        !o.forward_auto && !hardIronPass(o));
  } catch (const std::exception&) {
    progress.clear();
    throw;
  }
  runner.finish();  // steps still held at the end of the input
  progress.clear();
  if (!runner.steps().empty()) record.snapshot(runner.filter());  // the particles at the end
  tables.close();

  std::vector<StampedPose2d> smoothed;
  if (o.smooth) {
    smoothed = runner.smoothedPoses();
    tables.writeSmoothed(smoothed);
    record.setSmoothed(smoothed);
  }
  try {
    if (o.smooth) bag->writeSmoothedPath(smoothed);
    bag->finish();
  } catch (const std::exception& e) {
    throw bagError(e);
  }
  std::optional<RunScore> score;
  if (!waypoints.waypoints().empty()) {
    score =
        scoreAndWrite(o, waypoints, runTracks(estimate, smoothed, runner.steps(), t_begin, t_end),
                      runner.hasFilter() ? "filter" : "dead reckoning");
    if (!runner.hasFilter() && o.initial.size() < 3)
      std::fprintf(stderr,
                   "pdr_offline: note: without --map, dead reckoning starts at %s heading 0, "
                   "not told the waypoints' frame (--initial-pose X,Y,YAW): the oracle's "
                   "errors are the ones that do not depend on it\n",
                   o.initial.empty() ? "(0, 0)" : "--initial-pose's position with");
  } else {
    if (!waypoints.source().empty())
      std::fprintf(stderr, "pdr_offline: no waypoints in %s: the run is not scored\n",
                   waypoints.source().c_str());
    for (const char* file : {"waypoints.csv", "errors.csv"}) removeStaleOutput(o.out_dir, file);
  }
  const std::string png = o.out_dir + "/trajectory.png";
  try {
    writeTrajectoryPng(png, map.get(), record.estimate, record.dead_reckoning, record.snapshots,
                       record.smoothed, score ? &*score : nullptr);
  } catch (const std::exception& e) {
    throw std::runtime_error(png + ": " + e.what());
  }
  printSummary(runner, n, o.out_dir);
  // Waypoints given for the run none of which it can be scored at: on another clock, or another
  // recording's (an error, after the outputs, which are the run's).
  if (waypoints.given() && (!score || score->errors.empty())) {
    char span[160];
    std::snprintf(span, sizeof span, "lies within %.0f s of the recording's time span [%f, %f] s",
                  kSpanTolerance, t_begin, t_end);
    throw std::runtime_error("--waypoints " + o.waypoints_path + ": no waypoint after the first " +
                             span + " (another recording's, or on another clock than its stamps?)");
  }
}

// A pass over the input before the run, each sample to `feed` (with `report`, what the reader
// says about the input goes to stderr: the first pass says it). Exits 1 naming the input when it
// cannot be read. Returns the samples read.
std::size_t firstPass(const Options& o,
                      const std::function<void(const pdr_fusion::ImuSample&)>& feed, bool report) {
  try {
    return readInput(
        o, [](double, double) {},
        [&](const pdr_fusion::ImuSample& s, const sensor_msgs::Imu*) { feed(s); }, [](double) {},
        nullptr, nullptr, report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s\n", e.what());
    std::exit(1);
  }
}

// --forward-axis auto: a first pass of the input through the fusion pipeline alone; the forward
// axis it estimated goes into `config`. Exits 1 when the walk does not determine it.
void estimateForwardAxis(const Options& o, offline::OfflineConfig& config) {
  pdr_fusion::FusionPipeline pipeline(config.pipeline);
  firstPass(
      o, [&](const pdr_fusion::ImuSample& s) { pipeline.process(s); }, true);
  const pdr_fusion::ForwardAxisEstimate& e = pipeline.forwardAxisEstimator().estimate();
  if (!e.known) {
    std::fprintf(stderr,
                 "pdr_offline: --forward-axis auto: the walk does not determine the forward axis "
                 "(%llu windows of walking, %.1f s; axis standard error %.1f deg, at most %.1f; "
                 "sign score %.1f, at least %.1f; %llu windows dropped in turns): give "
                 "--forward-axis X,Y,Z\n",
                 static_cast<unsigned long long>(e.windows), e.walking_time, e.sigma * 180.0 / M_PI,
                 config.pipeline.forward_estimate.max_sigma * 180.0 / M_PI, e.sign_score,
                 config.pipeline.forward_estimate.min_sign_score,
                 static_cast<unsigned long long>(e.turn_windows));
    std::exit(1);
  }
  config.pipeline.forward_axis = e.axis;
  std::fprintf(stderr,
               "pdr_offline: --forward-axis auto: %.4f,%.4f,%.4f (standard error %.1f deg, sign "
               "score %.1f, from %.1f s of walking)\n",
               e.axis.x(), e.axis.y(), e.axis.z(), e.sigma * 180.0 / M_PI, e.sign_score,
               e.walking_time);
}

// --mag-hard-iron walk: a pass of the input through the runner's attitude stage
// (offline::HardIronPass), after --forward-axis auto's when both are given. Exits 1 when no
// oriented sample carries a field; with fewer than HardIronFit::kMinSamples (a walk of a second
// or two) the run reads the field as recorded, and says so (pdr_fit_building reads such a walk
// so too: the building's constants and the run agree).
std::optional<Eigen::Vector3d> estimateHardIron(const Options& o,
                                                const offline::OfflineConfig& config) {
  offline::HardIronPass pass(config);
  const std::size_t n = firstPass(
      o, [&](const pdr_fusion::ImuSample& s) { pass.add(s); }, !o.forward_auto);
  Eigen::Vector3d offset;
  if (!pass.solve(&offset)) {
    std::fprintf(stderr,
                 "pdr_offline: --mag-hard-iron walk: %s: %zu of its %zu samples are oriented "
                 "with a field reading, at least %zu needed for the fit: %s\n",
                 o.input.c_str(), pass.fitted(), n, pdr_fusion::HardIronFit::kMinSamples,
                 pass.fitted() == 0      ? "no magnetometer in the input (--mag-topic for a bag?)"
                 : !o.mag_offset.empty() ? "nothing to add to --mag-offset-out's store"
                                         : "the field is read as recorded");
    if (pass.fitted() == 0) std::exit(1);
    return std::nullopt;
  }
  const Eigen::Vector3d ut = offset * 1e6;  // the readers' field is in tesla
  std::fprintf(stderr,
               "pdr_offline: --mag-hard-iron walk: offset %.2f,%.2f,%.2f uT (device frame; %.2f "
               "uT in all) from %zu oriented samples, %s\n",
               ut.x(), ut.y(), ut.z(), ut.norm(), pass.fitted(),
               o.mag_offset.empty()
                   ? "taken from every reading"
                   : "for --mag-offset-out's store (the run takes --mag-offset's)");
  return offset;
}

// --mag-offset-out's store as it was before the run (none when the file is not there yet).
// Exits 2 naming the file when it is there but not a store.
std::optional<pdr_fusion::calibration::MagOffsetFile> previousStore(const Options& o) {
  if (o.mag_offset_out.empty()) return std::nullopt;
  try {
    return pdr_fusion::calibration::readMagOffsetStore(o.mag_offset_out);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr,
                 "pdr_offline: --mag-offset-out: %s (not a store to add this run to: move it "
                 "away to start one)\n",
                 e.what());
    std::exit(2);
  }
}

// --mag-offset-out: the offset the run ended with added to the store, the median of its last
// runs written as the nodes' heading/mag_offset. False (and said) when the run has none: a walk
// too short to fit, a running estimate never known.
bool writeMagOffset(const Options& o, const offline::OfflineRunner& runner,
                    const std::optional<pdr_fusion::calibration::MagOffsetFile>& previous,
                    const std::optional<Eigen::Vector3d>& own_fit) {
  const pdr_fusion::RunningHardIron& running = runner.attitudeStage().hardIron();
  std::optional<Eigen::Vector3d> offset = own_fit;
  std::string source = "pdr_offline --mag-hard-iron walk, fitted over " + o.input;
  if (o.mag_hard_iron == "running") {
    offset.reset();
    if (running.known()) offset = running.offset();
    source = "pdr_offline --mag-hard-iron running, the estimate at the end of " + o.input;
  }
  if (!offset) {
    std::fprintf(stderr, "pdr_offline: --mag-offset-out %s: no offset to write (%s)\n",
                 o.mag_offset_out.c_str(),
                 o.mag_hard_iron == "running" ? "the running estimate was never known: the walk "
                                                "did not turn enough"
                                              : "the walk was too short to fit one");
    return false;
  }
  const std::size_t keep = o.mag_offset_keep > 0 ? o.mag_offset_keep : 3;
  const pdr_fusion::calibration::MagOffsetFile store =
      pdr_fusion::calibration::addRun(previous, *offset, keep);
  pdr_driver::createParentFolder(o.mag_offset_out);
  pdr_fusion::calibration::writeMagOffsetFile(o.mag_offset_out, store,
                                              "the median of the last " +
                                                  std::to_string(store.runs.size()) +
                                                  " runs (the last: " + source + ")");
  const Eigen::Vector3d ut = *offset * 1e6, median = store.offset * 1e6;
  std::fprintf(stderr,
               "pdr_offline: --mag-offset-out %s: this run %.2f,%.2f,%.2f uT (%s); the store's "
               "median of %zu runs %.2f,%.2f,%.2f uT\n",
               o.mag_offset_out.c_str(), ut.x(), ut.y(), ut.z(), source.c_str(), store.runs.size(),
               median.x(), median.y(), median.z());
  return true;
}

// --start-at-waypoint: the first surveyed point of the run (--waypoints, <id>.waypoints.csv
// beside the recording, or the recording's own, read in a first pass) as --initial-pose X,Y.
// Exits 1 naming the input when there is none.
std::vector<double> firstWaypoint(const Options& o) {
  std::vector<Waypoint> wps;
  try {
    RunWaypoints waypoints(o);
    if (waypoints.recordingWanted() != nullptr)
      readInput(
          o, [](double, double) {}, [](const pdr_fusion::ImuSample&, const sensor_msgs::Imu*) {},
          [](double) {}, nullptr, waypoints.recordingWanted(), false);
    wps = waypoints.waypoints();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s\n", e.what());
    std::exit(1);
  }
  if (wps.empty()) {
    std::fprintf(stderr,
                 "pdr_offline: --start-at-waypoint: %s has no surveyed points (give --waypoints "
                 "W.csv or --initial-pose X,Y)\n",
                 o.input.c_str());
    std::exit(1);
  }
  std::fprintf(stderr, "pdr_offline: --start-at-waypoint: %.3f,%.3f (t = %.3f s)\n", wps[0].x,
               wps[0].y, wps[0].t);
  return {wps[0].x, wps[0].y};
}

}  // namespace

int main(int argc, char** argv) {
  pdr_driver::CommandLine cli("pdr_offline", argc, argv, offline_tool::offlineUsage());
  cli.repeatable({"--column"});
  Options o = parseOptions(cli);
  if (o.start_at_waypoint) o.initial = firstWaypoint(o);
  std::shared_ptr<const OccupancyGrid> map;
  offline::OfflineConfig config = configure(o, cli, &map);
  if (o.forward_auto) estimateForwardAxis(o, config);
  // The offset known beforehand, or the walk's own: the pipeline's heading.mag_offset (taken
  // from every reading; with --mag-hard-iron running the running estimate's start).
  auto& mag_offset = config.pipeline.heading.mag_offset;
  std::optional<Eigen::Vector3d> own_fit;  // the walk's own (first pass), for the run or the store
  if (hardIronPass(o)) own_fit = estimateHardIron(o, config);
  if (!o.mag_offset.empty()) {
    mag_offset = Eigen::Vector3d(o.mag_offset[0], o.mag_offset[1], o.mag_offset[2]) * 1e-6;
    std::fprintf(stderr, "pdr_offline: --mag-offset %.2f,%.2f,%.2f uT %s\n", o.mag_offset[0],
                 o.mag_offset[1], o.mag_offset[2],
                 o.mag_hard_iron == "running"
                     ? "(known beforehand): the running estimate's start"
                     : "taken from every reading (known beforehand, in place of the walk's own "
                       "fit)");
  } else {
    mag_offset = own_fit;
  }
  const std::optional<pdr_fusion::calibration::MagOffsetFile> store = previousStore(o);
  std::unique_ptr<offline::OfflineRunner> runner;
  try {
    runner = std::make_unique<offline::OfflineRunner>(config, map);
  } catch (const pdr_fuzzy::RuleBaseError& e) {
    std::fprintf(stderr, "pdr_offline: --step-length: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    cli.fail(e.what());
  }
  try {
    run(o, map, *runner);
    if (!o.mag_offset_out.empty()) return writeMagOffset(o, *runner, store, own_fit) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s\n", e.what());
    return 1;
  }
  return 0;
}

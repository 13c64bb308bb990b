// pdr_fit_building: the building's constants (the start-heading prior, the map yaw of the
// field, the placement's step-length constant; building_constants.h) from surveyed walks, each
// run through our own pipeline (offline/survey_pipeline.h), into a building.yaml that
// pdr_offline --building applies.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_localization/building_constants.h"
#include "pdr_localization/io/building_yaml.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/offline/survey_pipeline.h"
#include "pdr_localization/waypoint_scoring.h"

namespace {

using namespace pdr_localization;

const char* kUsage =
    "usage: pdr_fit_building (--dataset DIR | --trace FILE...) --out building.yaml [options]\n"
    "  --dataset DIR          surveyed walks as CSV: every DIR/traces/<id>.imu.csv (header t,\n"
    "                         ax ay az [m/s^2], gx gy gz [rad/s], mx my mz [uT]) with its\n"
    "                         DIR/traces/<id>.waypoints.csv (t [s], x y [m, map frame])\n"
    "  --trace FILE           (repeatable) a Microsoft Indoor Location Competition trace with\n"
    "                         its TYPE_WAYPOINT lines (as ./pdr import --format indoor-location)\n"
    "  --out FILE             the building file to write (building.yaml; its folder, and\n"
    "                         --leave-one-out-dir's, created when not there)\n"
    "  --placement waist|handheld   the pipeline's placement (default handheld)\n"
    "  --step-model kim|weinberg|constant|height   the step model whose constant is fitted\n"
    "                         (default kim: Kim's K; height: the walker height)\n"
    "  --mag-sigma S          [rad] per-step sigma of the field observation written into the\n"
    "                         file (default 0.5; not fitted)\n"
    "  --mag-hard-iron none|walk|running   walk: each walk's own magnetometer hard-iron offset\n"
    "                         (a phone's own field) fitted over its recording and removed\n"
    "                         before its steps are taken (a walk with fewer than 100 oriented\n"
    "                         field samples is read as recorded, named and counted); running:\n"
    "                         the pipeline's causal running estimate. The file says which\n"
    "                         (mag_hard_iron), and pdr_offline --building and the nodes read\n"
    "                         their field the same way (default none)\n"
    "  --leave-out ID         fit without walk ID (a trace id or trace file name without its\n"
    "                         extension), to evaluate on that walk honestly\n"
    "  --leave-one-out-dir D  also write D/<id>.yaml for every walk, fitted without that walk\n"
    "                         (one pass: each walk through the pipeline once)\n"
    "Each walk needs a magnetometer (the steps' headings start at the magnetic heading), at\n"
    "least 2 surveyed points in time order, none more than 1 s outside the recording, and\n"
    "steps between the first and the last.\n"
    "Exit status: 0 done, 1 input error, 2 bad arguments.\n";

struct Options {
  std::string dataset, out, placement = "handheld", step_model = "kim", leave_out, loo_dir;
  std::string mag_hard_iron = "none";
  std::vector<std::string> traces;
  double mag_sigma = 0.5;
};

Options parseOptions(pdr_driver::CommandLine& cli) {
  Options o;
  while (cli.next()) {
    if (cli.is("--dataset")) {
      o.dataset = cli.value();
    } else if (cli.is("--trace")) {
      o.traces.push_back(cli.value());
    } else if (cli.is("--out")) {
      o.out = cli.value();
    } else if (cli.is("--placement")) {
      o.placement = cli.value();
      if (o.placement != "waist" && o.placement != "handheld")
        cli.fail("--placement '" + o.placement + "' is not waist or handheld");
    } else if (cli.is("--step-model")) {
      o.step_model = cli.value();
    } else if (cli.is("--mag-sigma")) {
      o.mag_sigma = cli.number(1e-3, 10.0);
    } else if (cli.is("--mag-hard-iron")) {
      o.mag_hard_iron = cli.value();
      if (!pdr_fusion::building::isMagHardIronMode(o.mag_hard_iron))
        cli.fail("--mag-hard-iron '" + o.mag_hard_iron + "' is not " +
                 pdr_fusion::building::kMagHardIronModes);
    } else if (cli.is("--leave-out")) {
      o.leave_out = cli.value();
    } else if (cli.is("--leave-one-out-dir")) {
      o.loo_dir = cli.value();
    } else {
      cli.unknown();
    }
  }
  if (o.dataset.empty() == o.traces.empty()) cli.fail("give either --dataset or --trace");
  if (o.out.empty()) cli.fail("--out is required");
  cli.refuseOverwriting("--out", o.out, o.traces);
  if (!o.loo_dir.empty() && !o.leave_out.empty())
    cli.fail("--leave-out and --leave-one-out-dir exclude each other");
  return o;
}

// One walk as read: its name, the file named in errors, the samples and the surveyed points.
struct WalkInput {
  std::string id, file;
  pdr_driver::ReadResult recording;
  std::vector<Waypoint> waypoints;
};

// The walks of --dataset or --trace; throws std::runtime_error naming the file.
std::vector<WalkInput> readWalks(const Options& o) {
  std::vector<WalkInput> walks;
  if (!o.dataset.empty()) {
    const std::string dir = o.dataset + "/traces";
    const std::vector<std::string> ids = io::listTraceIds(dir, ".imu.csv");
    if (ids.empty()) throw std::runtime_error(dir + ": no <id>.imu.csv walk");
    for (const std::string& id : ids) {
      WalkInput w;
      w.id = id;
      w.file = dir + "/" + id + ".imu.csv";
      const std::string wp = dir + "/" + id + ".waypoints.csv";
      if (!std::filesystem::exists(wp))
        throw std::runtime_error(wp + ": missing (the surveyed points of " + w.file + ")");
      w.waypoints = io::readWaypointCsv(wp);
      if (w.waypoints.size() < 2)
        throw std::runtime_error(wp + ": " + std::to_string(w.waypoints.size()) +
                                 " surveyed points, at least 2 needed");
      w.recording = pdr_driver::readImuCsv(w.file);
      walks.push_back(std::move(w));
    }
  }
  for (const std::string& path : o.traces) {
    WalkInput w;
    w.id = std::filesystem::path(path).stem().string();
    w.file = path;
    std::vector<pdr_driver::Waypoint> wps;
    w.recording = pdr_driver::readIndoorLocationTrace(path, &wps);
    for (const auto& p : wps) w.waypoints.push_back({p.t, p.x, p.y});
    if (w.recording.ok && w.waypoints.size() < 2)
      throw std::runtime_error(path + ": " + std::to_string(w.waypoints.size()) +
                               " TYPE_WAYPOINT lines, at least 2 needed");
    walks.push_back(std::move(w));
  }
  return walks;
}

// The building file fitted without walk `w` (--leave-one-out-dir).
std::string looFile(const Options& o, const WalkInput& w) {
  return o.loo_dir + "/" + w.id + ".yaml";
}

// What --mag-hard-iron walk did to one walk: its offset removed, or too few samples to fit one.
struct HardIronResult {
  bool fitted = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // [T, as the readers give the field]
  std::size_t samples = 0;                           // oriented samples with a field
};

// The walk through the pipeline and its own values; throws std::runtime_error naming the file and
// what the walk lacks. With *hard_iron (--mag-hard-iron walk) the walk's own offset is fitted and
// removed first.
WalkFit surveyWalk(const WalkInput& w, const offline::OfflineConfig& config,
                   HardIronResult* hard_iron) {
  const pdr_driver::ReadResult& r = w.recording;
  if (!r.ok) throw std::runtime_error(r.error);
  if (r.samples.empty()) throw std::runtime_error(w.file + ": no samples");
  if (!r.has_mag)
    throw std::runtime_error(w.file +
                             ": no magnetometer (mx my mz / TYPE_MAGNETIC_FIELD): the steps' "
                             "headings must start at the magnetic heading");
  // The tools' rule (waypoint_scoring.h): a point within kSpanTolerance outside the recording
  // (site 1: up to a third of a second) sees the track held at that end. One further outside
  // is refused here, where the other tools leave it out unscored: a walk's points are few and
  // its constants go into every later run, and a point that far outside says that the walk's
  // points are on another clock or in other units than its samples, the others too.
  const TimeSpan span{r.samples.front().t, r.samples.back().t};
  for (std::size_t k = 0; k < w.waypoints.size(); ++k) {
    const Waypoint& p = w.waypoints[k];
    if (!span.scores(p.t)) {
      char text[240];
      std::snprintf(text, sizeof text,
                    ": surveyed point %zu at t = %.3f s lies more than %.0f s outside the "
                    "recording (%.3f to %.3f s): another clock or unit than the samples'?",
                    k + 1, p.t, kSpanTolerance, span.begin, span.end);
      throw std::runtime_error(w.file + text);
    }
    if (k > 0 && p.t < w.waypoints[k - 1].t)
      throw std::runtime_error(w.file + ": surveyed point " + std::to_string(k + 1) +
                               " is earlier than the one before it");
  }
  std::vector<pdr_fusion::ImuSample> samples;
  samples.reserve(r.samples.size());
  for (const auto& x : r.samples) samples.push_back(offline::pipelineSample(x));
  if (hard_iron) {
    offline::HardIronPass pass(config);
    for (const pdr_fusion::ImuSample& s : samples) pass.add(s);
    hard_iron->samples = pass.fitted();
    hard_iron->fitted = pass.solve(&hard_iron->offset);
    if (hard_iron->fitted) samples = offline::removeHardIron(std::move(samples), hard_iron->offset);
  }
  bool mag_aligned = false;
  SurveyedWalk walk{offline::surveySteps(config, samples, &mag_aligned), w.waypoints};
  if (!mag_aligned)
    throw std::runtime_error(w.file + ": the heading never started from the magnetic field (a " +
                             "field of zero or a vertical one?)");
  std::size_t surveyed = 0;
  for (const StepInput& s : walk.steps)
    surveyed += s.t >= w.waypoints.front().t && s.t <= w.waypoints.back().t;
  if (surveyed == 0)
    throw std::runtime_error(w.file + ": no step between the first and the last surveyed point");
  return fitWalk(walk);
}

// The building file of `constants` for the survey configuration.
io::BuildingFile buildingFile(const Options& o, const offline::OfflineConfig& config,
                              const BuildingConstants& constants) {
  io::BuildingFile b;
  b.constants = constants;
  b.placement = o.placement;
  b.step_method = pdr_fusion::toString(config.pipeline.steps.method);
  b.step_model = o.step_model;
  b.step_constant = offline::stepConstant(config.step_length) * constants.step_scale;
  b.has_field = constants.field_walks > 0;
  b.mag_sigma = o.mag_sigma;
  b.mag_hard_iron = o.mag_hard_iron;
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  pdr_driver::CommandLine cli("pdr_fit_building", argc, argv, kUsage);
  cli.repeatable({"--trace"});
  const Options o = parseOptions(cli);
  offline::OfflineConfig config;
  try {
    config = offline::surveyConfig(pdr_fusion::placementFromString(o.placement, "--placement"),
                                   o.step_model, 0.0);
    if (o.mag_hard_iron == "running")
      config.pipeline.heading.mag_hard_iron = pdr_fusion::MagHardIron::Running;
  } catch (const std::exception& e) {
    cli.fail(std::string("--step-model: ") + e.what());
  }
  io::BuildingFile building;
  std::size_t unfitted = 0;  // --mag-hard-iron walk: walks too short for a fit
  try {
    const std::vector<WalkInput> walks = readWalks(o);
    long leave_out = -1;
    for (std::size_t i = 0; i < walks.size(); ++i)
      if (walks[i].id == o.leave_out) leave_out = static_cast<long>(i);
    if (!o.leave_out.empty() && leave_out < 0)
      cli.fail("--leave-out '" + o.leave_out + "': no such walk");
    if (!o.loo_dir.empty()) {  // D/<id>.yaml per walk: none may be --out or another walk's
      std::vector<pdr_driver::CommandLine::Output> outputs = {{"--out", o.out}};
      for (const WalkInput& w : walks)
        outputs.push_back({"--leave-one-out-dir's file for " + w.file, looFile(o, w)});
      cli.refuseSameFile(outputs);
    }
    const std::size_t used = walks.size() - (leave_out >= 0 || !o.loo_dir.empty() ? 1 : 0);
    if (used < 2)
      throw std::runtime_error("the building's constants need at least 2 walks, got " +
                               std::to_string(used));
    std::vector<WalkFit> fits;
    const bool fit_hard_iron = o.mag_hard_iron == "walk";
    for (std::size_t i = 0; i < walks.size(); ++i) {
      HardIronResult hard_iron;
      fits.push_back(surveyWalk(walks[i], config, fit_hard_iron ? &hard_iron : nullptr));
      const WalkFit& f = fits.back();
      char field[160] = "";
      if (fit_hard_iron && hard_iron.fitted) {
        std::snprintf(field, sizeof field, ", hard iron %.1f,%.1f,%.1f uT removed",
                      1e6 * hard_iron.offset.x(), 1e6 * hard_iron.offset.y(),
                      1e6 * hard_iron.offset.z());
      } else if (fit_hard_iron) {
        std::snprintf(field, sizeof field,
                      ", hard iron NOT removed (%zu oriented field samples, %zu needed): the "
                      "field as recorded",
                      hard_iron.samples, pdr_fusion::HardIronFit::kMinSamples);
        ++unfitted;
      }
      std::printf(
          "%s: rotation %.1f deg, track scale %.3f, field map yaw %.1f deg (%zu steps)%s%s\n",
          walks[i].id.c_str(), f.rotation * 180.0 / M_PI, f.scale, f.field_yaw * 180.0 / M_PI,
          f.field_steps, field, static_cast<long>(i) == leave_out ? " (left out)" : "");
    }
    building = buildingFile(o, config, fitBuilding(fits, leave_out));
    pdr_driver::createParentFolder(o.out);
    io::writeBuildingYaml(o.out, building);
    if (!o.loo_dir.empty()) {
      pdr_driver::createFolder(o.loo_dir);
      for (std::size_t i = 0; i < walks.size(); ++i)
        io::writeBuildingYaml(looFile(o, walks[i]),
                              buildingFile(o, config, fitBuilding(fits, static_cast<long>(i))));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_fit_building: %s\n", e.what());
    return 1;
  }
  const BuildingConstants& c = building.constants;
  std::fprintf(stderr,
               "pdr_fit_building: %zu walks: heading offset %.2f deg (sigma %.2f), field map yaw "
               "%.2f deg (%zu walks), step scale %.3f (p10 %.3f, p90 %.3f): %s %.4f -> %s\n",
               c.walks, c.heading_offset_mean * 180.0 / M_PI, c.heading_offset_sigma * 180.0 / M_PI,
               c.mag_north_yaw * 180.0 / M_PI, c.field_walks, c.step_scale, c.step_scale_p10,
               c.step_scale_p90, o.step_model.c_str(), building.step_constant, o.out.c_str());
  if (unfitted > 0)
    std::fprintf(stderr,
                 "pdr_fit_building: --mag-hard-iron walk: %zu walk(s) too short for a hard-iron "
                 "fit read as recorded (named above)\n",
                 unfitted);
  return 0;
}

// pdr_tune_step_length: fits a walker's rule base from walks of known distance.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
#include "pdr_fusion/calibration/calibration_io.h"
#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_fuzzy/step_length_tuning.h"
#include "walk_recording.h"

namespace {

const char* kUsage =
    "usage: pdr_tune_step_length --walk FILE:DISTANCE [--walk FILE:DISTANCE ...] --out BASE\n"
    "                            [--rule-base START] [--walker-height METRES] [--fit-inputs]\n"
    "                            [--per-cell] [--prior-weight W] [--model NAME]\n"
    "                            [--steps-topic T] [--imu-topic T] [--placement P]\n"
    "                            [--calibration FILE]\n"
    "\n"
    "Fits the output term centres of a Mamdani step-length rule base (and with --fit-inputs the\n"
    "input term centres) by least squares so that each walk's summed step lengths match its\n"
    "true distance, prints the distance errors before and after, and writes the tuned base.\n"
    "\n"
    "  --walk FILE:DISTANCE  one walk and its true distance [m]; repeat for each walk. FILE:\n"
    "                        * a CSV of steps, header t,frequency,strength[,vertical_p2p]\n"
    "                          (the offline runner's steps.csv);\n"
    "                        * a CSV of raw IMU samples, header t,ax,ay,az[,gx,gy,gz]\n"
    "                          (s, m/s^2, rad/s): steps detected by pdr_fusion's pipeline;\n"
    "                        * a .bag: the pdr_msgs/StepEvent on the steps topic, or when there\n"
    "                          are none the sensor_msgs/Imu on the IMU topic, through the\n"
    "                          pipeline\n"
    "  --out BASE            tuned base to write (.yaml, or .fll for fuzzylite; its folder is\n"
    "                        created when it is not there)\n"
    "  --rule-base START     base to start from (.yaml or .fll); default: the package's\n"
    "                        config/default_adult.yaml\n"
    "  --walker-height M     rescale the start base to a walker of M metres first (dynamic\n"
    "                        similarity from its reference height)\n"
    "  --fit-inputs          also translate the input terms\n"
    "  --per-cell            give every rule-table cell its own output term before fitting\n"
    "  --prior-weight W      weight of the shifts' prior [m per m], default 1\n"
    "  --model NAME          fuzzy (default) or a baseline: weinberg, kim, constant, height.\n"
    "                        A baseline's one constant (K, the length, or for height the\n"
    "                        walker height) is fitted by linear least squares and BASE is\n"
    "                        written as step_length_node parameters (rosparam YAML)\n"
    "  --steps-topic T       bag topic of step events, default pdr/step_events\n"
    "  --imu-topic T         bag topic of raw IMU samples, default imu/data_raw\n"
    "  --placement P         raw IMU recordings: waist (default) or handheld\n"
    "  --calibration FILE    raw IMU recordings: pdr_calibrate's YAML, applied before the\n"
    "                        pipeline (default: the samples are used as they are)\n";

void printWalks(const std::vector<pdr_fuzzy::WalkResult>& before,
                const std::vector<pdr_fuzzy::WalkResult>& after) {
  std::printf("%-40s %6s %10s %12s %8s %12s %8s\n", "walk", "steps", "true [m]", "before [m]",
              "err %", "after [m]", "err %");
  for (size_t i = 0; i < before.size(); ++i) {
    const pdr_fuzzy::WalkResult& b = before[i];
    const pdr_fuzzy::WalkResult& a = after[i];
    std::printf("%-40s %6zu %10.3f %12.3f %8.2f %12.3f %8.2f\n", b.name.c_str(), b.steps,
                b.distance, b.estimated, 100.0 * b.error() / b.distance, a.estimated,
                100.0 * a.error() / a.distance);
  }
}

std::vector<pdr_fuzzy::Walk> readWalks(const std::vector<std::pair<std::string, double>>& walk_args,
                                       const pdr_fuzzy::tools::RecordingOptions& options) {
  std::vector<pdr_fuzzy::Walk> walks;
  for (const auto& [file, d] : walk_args) {
    pdr_fuzzy::tools::Recording r = pdr_fuzzy::tools::readWalkRecording(file, d, options);
    std::printf("%s: %s\n", file.c_str(), r.source.c_str());
    walks.push_back(std::move(r.walk));
  }
  return walks;
}

int fitBaselineMain(const std::string& model, double height,
                    const std::vector<std::pair<std::string, double>>& walk_args,
                    const pdr_fuzzy::tools::RecordingOptions& recording, const std::string& out) {
  using namespace pdr_fuzzy;
  try {
    StepLengthConfig c;
    c.model = model;
    c.walker_height = height;
    const std::vector<Walk> walks = readWalks(walk_args, recording);
    const BaselineFit fit = fitBaseline(c, walks);
    printWalks(fit.before, fit.after);
    std::printf("RMS distance error: before %.3f m, after %.3f m\n", fit.rms_before, fit.rms_after);
    const char* key = model == "weinberg"   ? "weinberg_k"
                      : model == "kim"      ? "kim_k"
                      : model == "constant" ? "constant_length"
                                            : "walker_height";
    std::printf("fitted %s = %.6g\n", key, fit.value);
    pdr_driver::createParentFolder(out);
    FILE* f = std::fopen(out.c_str(), "w");
    if (!f) throw std::runtime_error(out + ": cannot write");
    std::fprintf(f,
                 "# step_length_node parameters fitted by pdr_tune_step_length on %zu walk(s)\n"
                 "model: %s\n%s: %.9g\n",
                 walks.size(), model.c_str(), key, fit.value);
    if (std::fclose(f) != 0) throw std::runtime_error(out + ": write failed");
    std::printf("wrote %s\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_tune_step_length: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pdr_fuzzy;
  std::vector<std::pair<std::string, double>> walk_args;
  std::string out, start = PDR_FUZZY_DEFAULT_BASE;
  double height = 0.0;
  TuningOptions options;
  std::string model = "fuzzy";
  bool fuzzy_only_option = false;
  tools::RecordingOptions recording;
  std::string calibration;
  pdr_driver::CommandLine cli("pdr_tune_step_length", argc, argv, kUsage);
  cli.repeatable({"--walk"});
  while (cli.next()) {
    if (cli.is("--walk")) {
      const std::string w = cli.value();
      const size_t colon = w.rfind(':');
      if (colon == std::string::npos || colon == 0 || colon + 1 == w.size()) {
        cli.fail("--walk '" + w + "' is not FILE:DISTANCE");
      }
      const double d = cli.toNumber(w.substr(colon + 1), "--walk distance");
      if (!(d > 0.0)) cli.fail("--walk distance must be > 0 m, got " + w.substr(colon + 1));
      walk_args.emplace_back(w.substr(0, colon), d);
    } else if (cli.is("--out")) {
      out = cli.value();
    } else if (cli.is("--rule-base")) {
      start = cli.value();
      fuzzy_only_option = true;
    } else if (cli.is("--walker-height")) {
      height = cli.number(0.5, 2.5);
    } else if (cli.is("--fit-inputs")) {
      options.fit_input_centres = true;
      fuzzy_only_option = true;
    } else if (cli.is("--per-cell")) {
      options.split_cells = true;
      fuzzy_only_option = true;
    } else if (cli.is("--prior-weight")) {
      options.prior_weight = cli.number(0.0, 1e9);
      fuzzy_only_option = true;
    } else if (cli.is("--steps-topic")) {
      recording.steps_topic = cli.value();
    } else if (cli.is("--imu-topic")) {
      recording.imu_topic = cli.value();
    } else if (cli.is("--placement")) {
      const std::string p = cli.value();
      if (p == "waist") {
        recording.pipeline.placement = pdr_fusion::Placement::Waist;
      } else if (p == "handheld") {
        recording.pipeline.placement = pdr_fusion::Placement::Handheld;
      } else {
        cli.fail("--placement '" + p + "' is not waist or handheld");
      }
    } else if (cli.is("--calibration")) {
      calibration = cli.value();
    } else if (cli.is("--model")) {
      model = cli.value();
      bool known = false;
      for (const std::string& m : stepLengthModelNames()) known = known || m == model;
      if (!known)
        cli.fail("--model '" + model + "' is not fuzzy, weinberg, kim, constant or height");
    } else {
      cli.unknown();
    }
  }
  if (walk_args.empty()) cli.fail("at least one --walk FILE:DISTANCE is needed");
  if (out.empty()) cli.fail("--out BASE is needed");
  for (const auto& walk : walk_args) cli.refuseOverwriting("--out", out, {walk.first});
  cli.refuseOverwriting("--out", out, {calibration});
  if (model != "fuzzy" && fuzzy_only_option) {
    cli.fail("--rule-base, --fit-inputs, --per-cell and --prior-weight apply to --model fuzzy");
  }
  if (model == "height" && height <= 0.0) cli.fail("--model height needs --walker-height");
  try {
    if (!calibration.empty()) {
      const auto loaded = pdr_fusion::calibration::loadCalibrationFile(calibration);
      if (!loaded) {
        std::fprintf(stderr, "pdr_tune_step_length: %s\n", loaded.error().message.c_str());
        return 1;
      }
      const pdr_fusion::calibration::ImuCalibration& c = loaded.value();
      if (!c.accelerometer && !c.gyroscope) {
        std::fprintf(stderr,
                     "pdr_tune_step_length: %s has neither an accelerometer nor a gyroscope "
                     "section\n",
                     calibration.c_str());
        return 1;
      }
      if (c.accelerometer) recording.pipeline.accel_calibration = *c.accelerometer;
      if (c.gyroscope) recording.pipeline.gyro_calibration = *c.gyroscope;
    }
    if (model != "fuzzy") return fitBaselineMain(model, height, walk_args, recording, out);
    RuleBase base = loadRuleBase(start);
    if (height > 0.0) {
      if (base.reference_height <= 0.0) {
        throw std::invalid_argument(start + " has no reference_height to scale from");
      }
      scaleForHeight(&base, height);
    }
    const std::vector<Walk> walks = readWalks(walk_args, recording);
    TuningReport r;
    RuleBase tuned = tuneRuleBase(base, walks, options, &r);
    if (height > 0.0) tuned.reference_height = height;
    std::printf("start base: %s; %d parameters, %d iterations\n", start.c_str(), r.parameters,
                r.iterations);
    printWalks(r.before, r.after);
    std::printf("RMS distance error: before %.3f m, after %.3f m; per-step model_std %.3f m\n",
                r.rms_before, r.rms_after, r.model_std);
    pdr_driver::createParentFolder(out);
    saveRuleBase(tuned, out);
    // Read back what was written, so a base that would not load is never left unnoticed.
    loadRuleBase(out);
    std::printf("wrote %s\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_tune_step_length: %s\n", e.what());
    return 1;
  }
  return 0;
}

#include "pdr_localization/offline/survey_pipeline.h"

#include <stdexcept>

namespace pdr_localization {
namespace offline {
namespace {

// The field of StepLengthConfig holding the model's constant; null for the fuzzy model.
double* constantField(pdr_fuzzy::StepLengthConfig* c) {
  if (c->model == "kim") return &c->kim_k;
  if (c->model == "weinberg") return &c->weinberg_k;
  if (c->model == "constant") return &c->constant_length;
  if (c->model == "height") return &c->walker_height;
  if (c->model == "fuzzy")
    throw std::invalid_argument(
        "step model 'fuzzy' has no single constant to scale (use kim, weinberg, constant or "
        "height)");
  throw std::invalid_argument("step model '" + c->model +
                              "' is not one of kim, weinberg, constant, height");
}

}  // namespace

double stepConstant(const pdr_fuzzy::StepLengthConfig& c) {
  pdr_fuzzy::StepLengthConfig copy = c;
  const double v = *constantField(&copy);
  return c.model == "height" && v <= 0.0 ? pdr_fuzzy::StepLengthConfig::kReferenceHeight : v;
}

void setStepConstant(pdr_fuzzy::StepLengthConfig* c, double constant) {
  *constantField(c) = constant;
}

void useMagneticStartHeading(OfflineConfig* config) {
  config->pipeline.heading.use_magnetometer = true;
  config->pipeline.heading.mag_initial_yaw = true;
  config->pipeline.heading.mag_gain = 0.0;
}

OfflineConfig surveyConfig(pdr_fusion::Placement placement, const std::string& model,
                           double constant) {
  OfflineConfig config;
  config.pipeline = pdr_fusion::pipelineDefaults(placement);
  config.step_length.model = model;
  // Kim, Weinberg and the constant length are scaled by walker_height / 1.70 m: exactly 1 here.
  config.step_length.walker_height = pdr_fuzzy::StepLengthConfig::kReferenceHeight;
  if (constant > 0.0) setStepConstant(&config.step_length, constant);
  stepConstant(config.step_length);  // refuses the fuzzy model and unknown ones
  useMagneticStartHeading(&config);
  return config;
}

std::vector<StepInput> surveySteps(const OfflineConfig& config,
                                   const std::vector<pdr_fusion::ImuSample>& samples,
                                   bool* mag_aligned) {
  OfflineRunner runner(config, nullptr);
  for (const pdr_fusion::ImuSample& s : samples) runner.addSample(s);
  if (mag_aligned) *mag_aligned = runner.attitudeStage().heading().magAligned();
  runner.finish();
  std::vector<StepInput> steps;
  for (const OfflineStep& st : runner.steps()) steps.push_back(st.filterInput());
  return steps;
}

HardIronPass::HardIronPass(const OfflineConfig& config) : runner_(config, nullptr) {
  // Called from addSample with the sample it was given, once the attitude is initialised.
  runner_.on_oriented = [this](const pdr_fusion::PipelineOutput& o) {
    if (current_ && current_->mag) fit_.add(o.orientation, *current_->mag);
  };
}

void HardIronPass::add(const pdr_fusion::ImuSample& sample) {
  current_ = &sample;
  runner_.addSample(sample);
  current_ = nullptr;
}

bool fitHardIron(const OfflineConfig& config, const std::vector<pdr_fusion::ImuSample>& samples,
                 Eigen::Vector3d* offset) {
  HardIronPass pass(config);
  for (const pdr_fusion::ImuSample& s : samples) pass.add(s);
  return pass.solve(offset);
}

std::vector<pdr_fusion::ImuSample> removeHardIron(std::vector<pdr_fusion::ImuSample> samples,
                                                  const Eigen::Vector3d& offset) {
  for (pdr_fusion::ImuSample& s : samples)
    if (s.mag) *s.mag -= offset;
  return samples;
}

}  // namespace offline
}  // namespace pdr_localization

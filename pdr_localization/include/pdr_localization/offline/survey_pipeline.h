// The pipeline a surveyed walk is run through to fit the building's constants
// (building_constants.h), and that pdr_offline --building then runs: the offline runner without a
// map, the placement's defaults, the heading started at the tilt-compensated magnetic heading of
// the first sample and carried on by the gyro alone (mag_gain 0), so that the steps' headings are
// magnetic and each step carries the field's direction (field_yaw). The step model's constant
// (Kim's or Weinberg's K, the constant length, the height model's walker height) is the one the
// fitted scale multiplies. ROS-free.
#pragma once

#include <string>
#include <vector>

#include "pdr_fusion/hard_iron.h"
#include "pdr_localization/motion_model.h"
#include "pdr_localization/offline/offline_runner.h"

namespace pdr_localization {
namespace offline {

// The step model's constant in `c` (kim_k, weinberg_k, constant_length [m], or for "height" the
// walker height [m], kReferenceHeight when not given). Throws std::invalid_argument for a model
// without one constant (fuzzy) or an unknown model, naming it.
double stepConstant(const pdr_fuzzy::StepLengthConfig& c);
void setStepConstant(pdr_fuzzy::StepLengthConfig* c, double constant);

// The survey configuration: placement defaults, `model` at the reference walker height (1.70 m:
// no height scaling), its constant `constant` (<= 0: the model's default), the magnetic start
// heading without field pull. Throws as stepConstant, or pdr_fusion::ConfigError.
OfflineConfig surveyConfig(pdr_fusion::Placement placement, const std::string& model,
                           double constant);

// The magnetic heading settings of the survey configuration, on `config`.
void useMagneticStartHeading(OfflineConfig* config);

// A recording reader's sample (pdr_driver::ImuSample: t, accel, has_gyro / gyro, has_mag / mag)
// as the pipeline takes it.
template <class Sample>
pdr_fusion::ImuSample pipelineSample(const Sample& x) {
  pdr_fusion::ImuSample s;
  s.t = x.t;
  s.accel = x.accel;
  if (x.has_gyro) s.gyro = x.gyro;
  if (x.has_mag) s.mag = x.mag;
  return s;
}

// The walk's samples through the runner (no map): the steps as the filter takes them.
// *mag_aligned (may be null): whether the heading was started from the field.
std::vector<StepInput> surveySteps(const OfflineConfig& config,
                                   const std::vector<pdr_fusion::ImuSample>& samples,
                                   bool* mag_aligned);

// The recording's own hard-iron offset (pdr_fusion::HardIronFit over every sample with a field,
// at the orientation `config`'s attitude stage gives it): an offline calibration of a phone's
// magnetometer from the walk itself, in one pass over the samples (pdr_offline --mag-hard-iron
// walk streams them; it needs the whole walk before the run that uses it).
class HardIronPass {
 public:
  explicit HardIronPass(const OfflineConfig& config);
  HardIronPass(const HardIronPass&) = delete;
  HardIronPass& operator=(const HardIronPass&) = delete;
  void add(const pdr_fusion::ImuSample& sample);
  // The samples with a field fitted so far (those after the attitude's initialisation).
  std::size_t fitted() const { return fit_.samples(); }
  // False with fewer than HardIronFit::kMinSamples fitted samples. *offset in the samples' field
  // unit, device frame.
  bool solve(Eigen::Vector3d* offset) const { return fit_.solve(offset, nullptr); }

 private:
  OfflineRunner runner_;  // no map: the attitude stage's orientation
  pdr_fusion::HardIronFit fit_;
  const pdr_fusion::ImuSample* current_ = nullptr;  // the sample being added
};

// HardIronPass over `samples`.
bool fitHardIron(const OfflineConfig& config, const std::vector<pdr_fusion::ImuSample>& samples,
                 Eigen::Vector3d* offset);
// The samples with `offset` taken from every field reading.
std::vector<pdr_fusion::ImuSample> removeHardIron(std::vector<pdr_fusion::ImuSample> samples,
                                                  const Eigen::Vector3d& offset);

}  // namespace offline
}  // namespace pdr_localization

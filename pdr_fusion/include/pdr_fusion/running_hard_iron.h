// A causal, running estimate of a magnetometer's hard-iron offset h (device frame), as phones
// calibrate themselves while they are carried: HardIronFit's model (R m = B + R h, hard_iron.h)
// over the samples seen so far, older ones forgotten, solved now and then. ROS-free; any field
// unit (the offset comes out in it), time [s].
//
// - Forgetting: every sample's weight decays as exp(-age / forgetting_time), so B (the field in
//   the orientation's world frame, which turns as the gyro's yaw drifts) and h may change slowly.
//   A known turn of that frame (a heading source moving its yaw, e.g. a magnetic start heading)
//   is given with turnWorld() and taken exactly.
// - Solving: at the first sample solve_interval after the last solve (0: every sample).
// - When the rotations determine h: after eliminating B, h's information per unit weight is
//   E = I - Rbar^T Rbar (HardIronEquations), Rbar the weighted mean orientation matrix; its
//   eigenvalues e (in [0, 1]) say how far each device direction v has been turned round in the
//   world: 1 - |Rbar v|^2, 0 for a direction that never moved (a phone held flat: its z axis),
//   0.5 for the horizontal axes of a flat phone that walked two equal legs at a right angle, 1
//   for a U-turn's two equal legs. A direction with e >= min_excitation (and a total weight of at
//   least HardIronFit::kMinSamples samples) is estimated; the others keep the component they had
//   (0 until estimated, as HardIronFit's ridge keeps them at 0). The estimate is known() from the
//   first solve that estimated a direction on; offset() is 0 before.
// - A known start (a prior: the phone's offset from an earlier walk, HeadingConfig::mag_offset):
//   known() and offset() = the prior from the first sample on. A solve then weighs it as
//   prior_time seconds of samples (at the rate seen so far) that excited every direction fully:
//   along an excited direction v the component is (v^T g + P v^T h0) / (lambda + P), P that
//   weight; an unexcited one keeps the prior's. prior_time 0 is the estimate without the prior
//   once a direction is excited; the prior is not forgotten (an offset is the phone's).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "pdr_fusion/config_error.h"
#include "pdr_fusion/hard_iron.h"

namespace pdr_fusion {

struct RunningHardIronConfig {
  double forgetting_time = 300.0;  // [s] (0, 1e6]: a sample's weight falls by e in this time
  double min_excitation = 0.3;     // [-] (0, 1): e a direction needs to be estimated
  double solve_interval = 1.0;     // [s] [0, 3600]: between solves (0 = every sample)
  double prior_time = 60.0;        // [s] [0, 1e6]: a known start's weight (see above)
};

class RunningHardIron {
 public:
  // prior: the offset known at the start (device frame, the field's unit), or none. Throws
  // ConfigError for a bad config or a non-finite prior.
  explicit RunningHardIron(const RunningHardIronConfig& config,
                           const std::optional<Eigen::Vector3d>& prior = std::nullopt);

  // One sample at time t [s] (non-decreasing; an earlier t is taken as no time passed): the
  // device's orientation (device to world) and the field it measured, the offset not removed.
  // Returns true when it solved (offset() and the rest may have changed).
  bool add(double t, const Eigen::Quaterniond& orientation, const Eigen::Vector3d& field);
  // The orientations' world frame turned by `yaw` [rad] about z from the next sample on.
  void turnWorld(double yaw) { equations_.turnWorld(yaw); }
  void reset();

  bool known() const { return known_; }
  const Eigen::Vector3d& offset() const { return offset_; }  // device frame; 0 until known
  // At the last solve: B in the world frame, the excitation of each direction (ascending) and
  // the directions (columns, same order), how many were estimated there.
  const Eigen::Vector3d& worldField() const { return world_field_; }
  const Eigen::Vector3d& excitation() const { return excitation_; }
  const Eigen::Matrix3d& directions() const { return directions_; }
  int estimatedDirections() const { return estimated_; }
  std::uint64_t solves() const { return solves_; }
  const RunningHardIronConfig& config() const { return config_; }
  const std::optional<Eigen::Vector3d>& prior() const { return prior_; }

 private:
  void solve();

  RunningHardIronConfig config_;
  std::optional<Eigen::Vector3d> prior_;
  HardIronEquations equations_;
  bool have_t_ = false;
  double first_t_ = 0.0, last_t_ = 0.0, last_solve_t_ = 0.0;
  bool known_ = false;
  int estimated_ = 0;
  std::uint64_t solves_ = 0;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d world_field_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d excitation_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d directions_ = Eigen::Matrix3d::Identity();
};

}  // namespace pdr_fusion

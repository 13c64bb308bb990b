// The walker's forward direction as a body-fixed axis, estimated from the walking motion itself
// (README "Forward axis from the walk"). ROS-free.
//
// Per sample: the specific force in body axes and the vertical (the unit "up" vector in body
// axes, from the attitude). Gravity removed, the acceleration is split into its vertical part and
// its horizontal part (still in body axes), both band-limited alike (first-order high-pass, then
// a leaky integral, corner `highpass_hz`): horizontal velocity v_h, vertical velocity v_z, and a
// leaky integral of v_z, the vertical displacement z.
// - Axis: walking is symmetric between the left and the right step, so the forward and vertical
//   motions repeat every step while the lateral one changes sign every step (it repeats every
//   stride). The part of v_h that correlates with the vertical motion (v_z and z: both step
//   periodic) is therefore the forward-backward motion alone; the lateral sway averages out.
//   Per window of `window` seconds of walking: c_v = corr(v_h, v_z), c_z = corr(v_h, z') with z'
//   the part of z uncorrelated with v_z over the window (vectors of normalised correlations);
//   the window's axis is the principal axis of c_z c_z' + c_v c_v'.
// - Sign: the inverted pendulum. The pelvis vaults over the stance foot: it is highest at
//   mid-stance, where the walker is slowest, and lowest at double support, where it is fastest,
//   so the forward velocity correlates negatively with the vertical displacement (the part in
//   phase with it, z'; the part in phase with v_z carries no sign): forward = -c_z along the
//   axis.
// - A window whose heading spans more than `turn_tolerance` is dropped: a turn's centripetal
//   acceleration and its asymmetric steps break the symmetry the axis rests on.
// - Over the windows: the axis is the principal axis of the windows' axes (unit vectors), its
//   standard error sigma = sqrt(sum sin^2(deviation) / ((N - 1) N)); the sign score is the
//   t-statistic of the windows' forward components of -c_z. Known once N >= min_windows,
//   sigma <= max_sigma and the sign score >= min_sign_score; until then (standing, too little
//   walking, a motion without a consistent horizontal axis or phase) it says "not yet known".
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

namespace pdr_fusion {

struct ForwardAxisConfig {
  double highpass_hz = 0.5;     // [Hz] (0, 5]: the step detector's velocity corner
  double window = 2.0;          // [s] [0.5, 20]: walking per window (a stride or more)
  int min_windows = 5;          // [2, 1000]
  double max_sigma = 0.05;      // [rad] (0, 1]: the axis' standard error to be known
  double min_sign_score = 3.0;  // (0, 100]: t-statistic of the pendulum sign
  // [rad] (0, 6.3]: a window whose heading (the integrated world-z rate) spans more is dropped
  // (a turn: its centripetal acceleration and asymmetric steps are no straight walk).
  double turn_tolerance = 0.3;
  double gravity = 9.80665;  // [m/s^2]
};

struct ForwardAxisEstimate {
  bool known = false;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // body axis, unit, horizontal (zero: none)
  double sigma = 0.0;                              // [rad] standard error of the axis
  double sign_score = 0.0;                         // t-statistic of the sign (>= 0)
  std::uint64_t windows = 0;                       // windows of walking used
  std::uint64_t turn_windows = 0;                  // windows dropped for a turn
  double walking_time = 0.0;                       // [s] in those windows
};

class ForwardAxisEstimator {
 public:
  explicit ForwardAxisEstimator(const ForwardAxisConfig& config = {});  // throws ConfigError
  // dt [s] since the previous sample (0 or a gap: the filters restart); accel [m/s^2] with
  // gravity, body axes; up: unit vertical in body axes; yaw_rate [rad/s] about the vertical (0
  // without a gyro: turns then go unnoticed); walking: the moving index says moving.
  void update(double dt, const Eigen::Vector3d& accel, const Eigen::Vector3d& up, double yaw_rate,
              bool walking);
  // The filters restart (a gap, time going back); the windows gathered stay.
  void restartFilters();
  void reset();  // everything
  const ForwardAxisEstimate& estimate() const { return estimate_; }
  // The axis once known, else nullopt ("not yet known").
  std::optional<Eigen::Vector3d> axis() const;
  // The mean vertical (body axes) over the windows used; zero before the first.
  Eigen::Vector3d meanUp() const;
  const ForwardAxisConfig& config() const { return config_; }

 private:
  void closeWindow();
  void clearWindow();
  void refresh();

  ForwardAxisConfig config_;
  double wc_;  // [rad/s]
  // Filter state.
  double since_restart_ = 0.0;
  Eigen::Vector3d prev_h_ = Eigen::Vector3d::Zero(), hp_h_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_h_ = Eigen::Vector3d::Zero();
  double prev_z_ = 0.0, hp_z_ = 0.0, vel_z_ = 0.0, disp_z_ = 0.0;
  bool have_prev_ = false;
  // The open window's sums (dt-weighted).
  double w_time_ = 0.0, w_zz_ = 0.0, w_vv_ = 0.0, w_hh_ = 0.0, w_zv_ = 0.0;
  Eigen::Vector3d w_hz_ = Eigen::Vector3d::Zero(), w_hv_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_up_ = Eigen::Vector3d::Zero();
  double w_yaw_ = 0.0, w_yaw_min_ = 0.0, w_yaw_max_ = 0.0;  // [rad] heading within the window
  std::uint64_t turn_windows_ = 0;
  // Over the closed windows.
  std::uint64_t n_ = 0;
  double time_ = 0.0;
  Eigen::Matrix3d axes_ = Eigen::Matrix3d::Zero();  // sum of a a' (unit window axes)
  Eigen::Vector3d cz_sum_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cz_outer_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d up_sum_ = Eigen::Vector3d::Zero();
  ForwardAxisEstimate estimate_;
};

// The angle [rad, 0..pi] between the horizontal projections (perpendicular to `up`) of two body
// axes; NaN when either is (nearly) vertical.
double horizontalAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& up);

}  // namespace pdr_fusion

// Internal: robust non-linear least squares shared by the calibration fits.
//
// Solver: Eigen's unsupported LevenbergMarquardt. It is header-only and Eigen is already the
// core's only dependency; the problems here have 6 or 9 parameters and at most a few hundred
// residuals, so Ceres (a large extra dependency with its own loss functions) buys nothing. The
// robust loss is done by iteratively reweighted least squares (IRLS) around it: each round solves
// the weighted problem with LM, then recomputes Huber or Cauchy weights from the residuals scaled
// by their median absolute deviation, until the weights settle.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "pdr_fusion/calibration/accel_calibration.h"

namespace pdr_fusion {
namespace calibration {
namespace detail {

struct LeastSquaresProblem {
  int num_params = 0;
  int num_groups = 0;  // observations; each has group_size residuals sharing one robust weight
  int group_size = 1;
  // Residuals at x (size num_groups * group_size); false when they cannot be computed.
  std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& r)> residuals;
  // Analytic Jacobian (optional; central differences with numeric_step otherwise).
  std::function<bool(const Eigen::VectorXd& x, Eigen::MatrixXd& jac)> jacobian;
  Eigen::VectorXd numeric_step;
};

struct LeastSquaresSolution {
  bool ok = false;
  std::string failure;
  Eigen::VectorXd x;
  Eigen::VectorXd group_weights;
  Eigen::MatrixXd covariance;  // of x
  double condition = 0.0;      // of the column-normalised weighted normal matrix
  int iterations = 0;
  int rounds = 0;
};

LeastSquaresSolution solveRobust(const LeastSquaresProblem& problem, const Eigen::VectorXd& x0,
                                 const RobustFitConfig& config);

// The model of parameters p = [kx ky kz, alpha_x alpha_y alpha_z, bx by bz].
SensorErrorModel modelFromParams(const Eigen::VectorXd& p);

// r_i = |correct(z_i)| - reference over the parameters p (9) or, with fixed_bias, over the first
// six (scale and angles). Analytic Jacobian.
LeastSquaresProblem normProblem(const std::vector<Eigen::Vector3d>& z, double reference,
                                const Eigen::Vector3d* fixed_bias);

}  // namespace detail
}  // namespace calibration
}  // namespace pdr_fusion

#include "robust_least_squares.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <vector>

namespace pdr_fusion {
namespace calibration {
namespace detail {
namespace {

bool evalJacobian(const LeastSquaresProblem& p, const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
  if (p.jacobian) return p.jacobian(x, jac);
  const int m = p.num_groups * p.group_size;
  jac.resize(m, p.num_params);
  Eigen::VectorXd rp(m), rm(m);
  for (int j = 0; j < p.num_params; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    const double h = p.numeric_step.size() == p.num_params ? p.numeric_step[j] : 1e-6;
    xp[j] += h;
    xm[j] -= h;
    if (!p.residuals(xp, rp) || !p.residuals(xm, rm)) return false;
    jac.col(j) = (rp - rm) / (2.0 * h);
  }
  return true;
}

// LM sees sqrt(w) r: the weighted problem of one IRLS round.
struct WeightedFunctor : Eigen::DenseFunctor<double> {
  WeightedFunctor(const LeastSquaresProblem& p, const Eigen::VectorXd& sqrt_w)
      : Eigen::DenseFunctor<double>(p.num_params, p.num_groups * p.group_size),
        problem(p),
        sqrt_weights(sqrt_w) {}
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    Eigen::VectorXd r(values());
    if (!problem.residuals(x, r) || !r.allFinite()) return -1;
    f = r.cwiseProduct(sqrt_weights);
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) const {
    if (!evalJacobian(problem, x, jac) || !jac.allFinite()) return -1;
    jac = sqrt_weights.asDiagonal() * jac;
    return 0;
  }
  const LeastSquaresProblem& problem;
  Eigen::VectorXd sqrt_weights;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

Eigen::VectorXd robustWeights(const Eigen::VectorXd& r, int group_size, const RobustFitConfig& c) {
  const int groups = static_cast<int>(r.size()) / group_size;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(groups);
  if (c.loss == RobustLoss::kNone) return w;
  std::vector<double> e(groups);
  for (int g = 0; g < groups; ++g) e[g] = r.segment(g * group_size, group_size).norm();
  const double sigma = 1.4826 * median(e);
  if (!(sigma > 0.0)) return w;  // exact fit: nothing to down-weight
  const double k = c.tuning * sigma;
  for (int g = 0; g < groups; ++g) {
    if (c.loss == RobustLoss::kHuber) {
      w[g] = e[g] <= k ? 1.0 : k / e[g];
    } else {
      const double q = e[g] / k;
      w[g] = 1.0 / (1.0 + q * q);
    }
  }
  return w;
}

Eigen::VectorXd expand(const Eigen::VectorXd& group_w, int group_size) {
  Eigen::VectorXd out(group_w.size() * group_size);
  for (int g = 0; g < group_w.size(); ++g)
    out.segment(g * group_size, group_size).setConstant(group_w[g]);
  return out;
}

}  // namespace

LeastSquaresSolution solveRobust(const LeastSquaresProblem& problem, const Eigen::VectorXd& x0,
                                 const RobustFitConfig& config) {
  LeastSquaresSolution sol;
  const int m = problem.num_groups * problem.group_size;
  const int n = problem.num_params;
  if (m < n) {
    sol.failure = "fewer residuals than parameters";
    return sol;
  }
  Eigen::VectorXd x = x0;
  Eigen::VectorXd gw = Eigen::VectorXd::Ones(problem.num_groups);
  const int rounds =
      config.loss == RobustLoss::kNone ? 1 : std::max(1, config.max_reweighting_rounds);
  for (int round = 1; round <= rounds; ++round) {
    WeightedFunctor f(problem, expand(gw, problem.group_size).cwiseSqrt());
    Eigen::LevenbergMarquardt<WeightedFunctor> lm(f);
    lm.setMaxfev(config.max_function_evaluations);
    lm.setXtol(1e-12);
    lm.setFtol(1e-12);
    Eigen::LevenbergMarquardtSpace::Status status = lm.minimizeInit(x);
    if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters ||
        status == Eigen::LevenbergMarquardtSpace::UserAsked) {
      sol.failure = "the residuals cannot be evaluated at the starting point";
      return sol;
    }
    int it = 0;
    do {
      status = lm.minimizeOneStep(x);
      ++it;
      if (config.progress) config.progress(FitProgress{round, it, 0.5 * lm.fvec().squaredNorm()});
    } while (status == Eigen::LevenbergMarquardtSpace::Running);
    sol.iterations += it;
    sol.rounds = round;
    if (status == Eigen::LevenbergMarquardtSpace::UserAsked || !x.allFinite()) {
      sol.failure = "the solver left the region where the model is defined";
      return sol;
    }
    Eigen::VectorXd r(m);
    if (!problem.residuals(x, r)) {
      sol.failure = "the residuals cannot be evaluated at the solution";
      return sol;
    }
    const Eigen::VectorXd new_w = robustWeights(r, problem.group_size, config);
    const double change = (new_w - gw).cwiseAbs().maxCoeff();
    gw = new_w;
    if (config.loss == RobustLoss::kNone || change < 1e-4) break;
  }

  Eigen::VectorXd r(m);
  Eigen::MatrixXd jac;
  if (!problem.residuals(x, r) || !evalJacobian(problem, x, jac)) {
    sol.failure = "the Jacobian cannot be evaluated at the solution";
    return sol;
  }
  const Eigen::VectorXd w = expand(gw, problem.group_size);
  const Eigen::MatrixXd jw = w.cwiseSqrt().asDiagonal() * jac;
  const Eigen::MatrixXd normal = jw.transpose() * jw;
  // Conditioning independent of the parameters' units: normalise the columns first.
  const Eigen::VectorXd col = normal.diagonal().cwiseSqrt().cwiseMax(1e-300);
  const Eigen::MatrixXd scaled =
      col.cwiseInverse().asDiagonal() * normal * col.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  const double lmin = eig.eigenvalues().minCoeff();
  sol.condition = lmin > 0.0 ? eig.eigenvalues().maxCoeff() / lmin : INFINITY;
  const double dof = std::max(1, m - n);
  const double s2 = r.cwiseAbs2().dot(w) / dof;
  sol.covariance = s2 * normal.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  sol.x = x;
  sol.group_weights = gw;
  sol.ok = true;
  return sol;
}

SensorErrorModel modelFromParams(const Eigen::VectorXd& p) {
  SensorErrorModel m;
  m.scale = p.segment<3>(0);
  m.nonorthogonality = p.segment<3>(3);
  if (p.size() >= 9) m.bias = p.segment<3>(6);
  return m;
}

LeastSquaresProblem normProblem(const std::vector<Eigen::Vector3d>& z, double reference,
                                const Eigen::Vector3d* fixed_bias) {
  LeastSquaresProblem p;
  p.num_params = fixed_bias ? 6 : 9;
  p.num_groups = static_cast<int>(z.size());
  p.group_size = 1;
  const bool has_fixed = fixed_bias != nullptr;
  const Eigen::Vector3d bias0 = has_fixed ? *fixed_bias : Eigen::Vector3d::Zero();
  auto model = [has_fixed, bias0](const Eigen::VectorXd& x) {
    SensorErrorModel m = modelFromParams(x);
    if (has_fixed) m.bias = bias0;
    return m;
  };
  p.residuals = [z, reference, model](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const SensorErrorModel m = model(x);
    if (!m.isValid()) return false;
    r.resize(static_cast<Eigen::Index>(z.size()));
    for (std::size_t i = 0; i < z.size(); ++i) r[i] = m.correct(z[i]).norm() - reference;
    return true;
  };
  p.jacobian = [z, model](const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
    const SensorErrorModel m = model(x);
    if (!m.isValid()) return false;
    const Eigen::Matrix3d mat = m.linearPart();
    const Eigen::Matrix3d minv = mat.inverse();
    const Eigen::Matrix3d t = m.misalignmentMatrix();
    const Eigen::Vector3d& k = m.scale;
    jac.resize(static_cast<Eigen::Index>(z.size()), x.size());
    for (std::size_t i = 0; i < z.size(); ++i) {
      const Eigen::Vector3d u = minv * (z[i] - m.bias);
      const double nu = u.norm();
      if (!(nu > 0.0)) return false;
      // dr/dp = u^T/|u| du/dp with du/dp = -M^-1 (dM/dp) u, M = K T.
      const Eigen::RowVector3d g = -(u.transpose() / nu) * minv;
      for (int j = 0; j < 3; ++j) {
        Eigen::Matrix3d dm = Eigen::Matrix3d::Zero();
        dm.row(j) = t.row(j);
        jac(i, j) = g * (dm * u);
      }
      jac(i, 3) = g(2) * k.z() * u.y();              // T(2,1) = alpha_x
      jac(i, 4) = -g(2) * k.z() * u.x();             // T(2,0) = -alpha_y
      jac(i, 5) = g(1) * k.y() * u.x();              // T(1,0) = alpha_z
      if (x.size() >= 9) jac.block<1, 3>(i, 6) = g;  // du/db = -M^-1
    }
    return true;
  };
  return p;
}

}  // namespace detail
}  // namespace calibration
}  // namespace pdr_fusion

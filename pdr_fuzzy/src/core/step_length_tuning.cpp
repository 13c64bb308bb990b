#include "pdr_fuzzy/step_length_tuning.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pdr_fuzzy/mamdani_engine.h"

namespace pdr_fuzzy {

namespace {

// The tunable parameters: one translation per selected term, or (variable == nullptr) a common
// map of every output term: term kScale the relative change of their scale, term kOffset their
// common translation (with the output universe, so the output moves by exactly that much).
struct Parameter {
  Variable RuleBase::*variable;
  size_t term;
};
constexpr size_t kScale = 0, kOffset = 1;

void translateOutput(RuleBase* b, double dx) {
  b->length.min += dx;
  b->length.max += dx;
  for (Term& t : b->length.terms) {
    auto& p = t.mf.mutableParameters();
    const int n = t.mf.shape() == Shape::kGaussian ? 1 : t.mf.parameterCount();
    for (int i = 0; i < n; ++i) p[i] += dx;
  }
}

void shiftTerm(const Variable& v, Term* t, double dx, bool keep_bounds) {
  auto& p = t->mf.mutableParameters();
  const int n = t->mf.shape() == Shape::kGaussian ? 1 : t->mf.parameterCount();
  for (int i = 0; i < n; ++i) {
    if (keep_bounds && (p[i] == v.min || p[i] == v.max)) continue;
    p[i] += dx;
  }
}

RuleBase applyShifts(const RuleBase& base, const std::vector<Parameter>& params,
                     const Eigen::VectorXd& x) {
  RuleBase b = base;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].variable == nullptr && params[i].term == kScale) scaleOutput(&b, 1.0 + x[i]);
  }
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].variable == nullptr && params[i].term == kOffset) translateOutput(&b, x[i]);
  }
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].variable == nullptr) continue;
    Variable& v = b.*(params[i].variable);
    const bool input = params[i].variable != &RuleBase::length;
    shiftTerm(base.*(params[i].variable), &v.terms[params[i].term], x[i], input);
  }
  return b;
}

// Distance residuals (estimated - true) of the walks, then the prior residuals. Returns false
// when the shifted base is invalid (e.g. a coverage hole).
bool residuals(const RuleBase& base, const std::vector<Parameter>& params,
               const std::vector<Walk>& walks, double prior, const Eigen::VectorXd& x,
               Eigen::VectorXd* r) {
  r->resize(walks.size() + params.size());
  try {
    MamdaniEngine e(applyShifts(base, params, x));
    for (size_t w = 0; w < walks.size(); ++w) {
      double sum = 0.0;
      for (const StepFeatures& s : walks[w].steps) {
        const FuzzyOutput o = e.evaluate(s.frequency, s.strength);
        if (o.fired) sum += o.value;
      }
      (*r)[w] = sum - walks[w].distance;
    }
  } catch (const std::invalid_argument&) {
    return false;
  }
  // The common scale has no prior: it is what the walks determine best. The common offset and
  // the term shifts are translations, held near 0 by the prior.
  for (size_t i = 0; i < params.size(); ++i) {
    const bool scale = params[i].variable == nullptr && params[i].term == kScale;
    (*r)[walks.size() + i] = scale ? 0.0 : prior * x[i];
  }
  return true;
}

// Distance of each walk under `est` (invalid steps count 0).
std::vector<WalkResult> walkDistances(StepLengthEstimator& est, const std::vector<Walk>& walks) {
  std::vector<WalkResult> out;
  for (const Walk& w : walks) {
    WalkResult r;
    r.name = w.name;
    r.steps = w.steps.size();
    r.distance = w.distance;
    for (const StepFeatures& s : w.steps) {
      const StepLengthEstimate e = est.estimate(s);
      if (e.valid) r.estimated += e.length;
    }
    out.push_back(r);
  }
  return out;
}

double rms(const std::vector<WalkResult>& w) {
  double s = 0.0;
  for (const WalkResult& x : w) s += x.error() * x.error();
  return w.empty() ? 0.0 : std::sqrt(s / w.size());
}

}  // namespace

RuleBase splitCells(const RuleBase& base) {
  RuleBase b = base;
  b.length.terms.clear();
  for (size_t i = 0; i < base.rules.size(); ++i) {
    for (size_t j = 0; j < base.rules[i].size(); ++j) {
      const int k = base.rules[i][j];
      if (k == RuleBase::kNoRule) continue;
      b.length.terms.push_back({base.frequency.terms[i].name + "_" + base.strength.terms[j].name,
                                base.length.terms[k].mf});
      b.rules[i][j] = static_cast<int>(b.length.terms.size()) - 1;
    }
  }
  return b;
}

std::vector<WalkResult> evaluateWalks(const RuleBase& base, const std::vector<Walk>& walks) {
  FuzzyStepLength est(base);
  return walkDistances(est, walks);
}

RuleBase tuneRuleBase(const RuleBase& start, const std::vector<Walk>& walks,
                      const TuningOptions& opt, TuningReport* report) {
  if (walks.empty()) throw std::invalid_argument("tuning needs at least one walk");
  for (const Walk& w : walks) {
    if (w.steps.empty()) throw std::invalid_argument("walk '" + w.name + "' has no steps");
    if (!(w.distance > 0.0) || !std::isfinite(w.distance)) {
      throw std::invalid_argument("walk '" + w.name + "': distance must be > 0 m");
    }
  }
  if (!(opt.prior_weight >= 0.0) || opt.max_iterations < 1) {
    throw std::invalid_argument("tuning: prior_weight must be >= 0 and max_iterations >= 1");
  }
  if (!opt.fit_output_centres && !opt.fit_input_centres && !opt.fit_output_scale &&
      !opt.fit_output_offset) {
    throw std::invalid_argument(
        "tuning: nothing to fit (output scale and offset, output and input centres all off)");
  }
  MamdaniEngine check(start);  // validates the starting base
  const RuleBase initial = opt.split_cells ? splitCells(start) : start;

  std::vector<Parameter> params;
  if (opt.fit_output_scale) params.push_back({nullptr, kScale});
  if (opt.fit_output_offset) params.push_back({nullptr, kOffset});
  if (opt.fit_output_centres) {
    for (size_t k = 0; k < initial.length.terms.size(); ++k)
      params.push_back({&RuleBase::length, k});
  }
  if (opt.fit_input_centres) {
    for (size_t k = 0; k < initial.frequency.terms.size(); ++k) {
      params.push_back({&RuleBase::frequency, k});
    }
    for (size_t k = 0; k < initial.strength.terms.size(); ++k) {
      params.push_back({&RuleBase::strength, k});
    }
  }
  const int n = static_cast<int>(params.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), r, r_try, r_h;
  residuals(initial, params, walks, opt.prior_weight, x, &r);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  int it = 0;
  bool converged = false;
  for (; it < opt.max_iterations && !converged; ++it) {
    // Forward-difference Jacobian; a step that breaks the base is taken backwards instead.
    Eigen::MatrixXd J(r.size(), n);
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd xh = x;
      xh[j] += h;
      double sign = 1.0;
      if (!residuals(initial, params, walks, opt.prior_weight, xh, &r_h)) {
        xh[j] = x[j] - h;
        sign = -1.0;
        if (!residuals(initial, params, walks, opt.prior_weight, xh, &r_h)) {
          r_h = r;
        }
      }
      J.col(j) = sign * (r_h - r) / h;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal().array() += lambda * (JtJ.diagonal().array() + 1e-9);
      const Eigen::VectorXd dx = A.ldlt().solve(-g);
      const Eigen::VectorXd xt = x + dx;
      if (residuals(initial, params, walks, opt.prior_weight, xt, &r_try) &&
          r_try.squaredNorm() < cost) {
        const double gain = cost - r_try.squaredNorm();
        x = xt;
        r = r_try;
        cost = r.squaredNorm();
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
        converged = gain < 1e-12 * (1.0 + cost);
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) break;
  }

  RuleBase tuned = applyShifts(initial, params, x);
  tuned.name = start.name + "_tuned";
  std::ostringstream d;
  d << "Tuned from '" << start.name << "'" << (opt.split_cells ? " (one term per cell)" : "")
    << " on " << walks.size() << " walk(s) of known distance";
  tuned.description = d.str();

  TuningReport rep;
  rep.before = evaluateWalks(start, walks);
  rep.after = evaluateWalks(tuned, walks);
  rep.rms_before = rms(rep.before);
  rep.rms_after = rms(rep.after);
  rep.iterations = it;
  rep.parameters = n;
  // Per-step error if the walks' distance errors came from independent step errors.
  double v = 0.0;
  for (const WalkResult& w : rep.after) v += w.error() * w.error() / w.steps;
  tuned.model_std = std::max(opt.min_model_std, std::sqrt(v / rep.after.size()));
  rep.model_std = tuned.model_std;
  if (report) *report = rep;
  return tuned;
}

namespace {

std::vector<WalkResult> evaluateWith(const StepLengthConfig& c, const std::vector<Walk>& walks) {
  return walkDistances(*makeStepLengthEstimator(c), walks);
}

}  // namespace

BaselineFit fitBaseline(const StepLengthConfig& start, const std::vector<Walk>& walks) {
  if (start.model == "fuzzy") {
    throw std::invalid_argument("fitBaseline: the fuzzy model is tuned with tuneRuleBase");
  }
  if (walks.empty()) throw std::invalid_argument("fitting needs at least one walk");
  for (const Walk& w : walks) {
    if (w.steps.empty()) throw std::invalid_argument("walk '" + w.name + "' has no steps");
    if (!(w.distance > 0.0)) throw std::invalid_argument("walk '" + w.name + "': distance <= 0");
  }
  BaselineFit fit;
  fit.before = evaluateWith(start, walks);
  double gd = 0.0, gg = 0.0;
  for (const WalkResult& r : fit.before) {
    gd += r.estimated * r.distance;
    gg += r.estimated * r.estimated;
  }
  if (!(gg > 0.0)) throw std::invalid_argument("fitBaseline: the model gives zero distance");
  const double ratio = gd / gg;
  fit.fitted = start;
  const double height_scale = start.walker_height > 0.0 && start.model != "height"
                                  ? start.walker_height / StepLengthConfig::kReferenceHeight
                                  : 1.0;
  if (start.model == "weinberg") {
    fit.value = fit.fitted.weinberg_k = start.weinberg_k * height_scale * ratio;
  } else if (start.model == "kim") {
    fit.value = fit.fitted.kim_k = start.kim_k * height_scale * ratio;
  } else if (start.model == "constant") {
    fit.value = fit.fitted.constant_length = start.constant_length * height_scale * ratio;
  } else if (start.model == "height") {
    fit.value = fit.fitted.walker_height = start.walker_height * ratio;
  }
  if (start.model != "height") fit.fitted.walker_height = 0.0;
  fit.after = evaluateWith(fit.fitted, walks);
  fit.rms_before = rms(fit.before);
  fit.rms_after = rms(fit.after);
  return fit;
}

}  // namespace pdr_fuzzy

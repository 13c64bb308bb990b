#include "pdr_fuzzy/mamdani_engine.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace pdr_fuzzy {

namespace {

// One piece of a universe for the coverage check: a single point (lo == hi) or an open interval.
struct Piece {
  double lo, hi;
  std::uint64_t active;  // bit i: term i covers the piece
};

std::vector<Piece> coveragePieces(const Variable& v) {
  std::vector<double> points{v.min, v.max};
  for (const Term& t : v.terms) {
    for (double x : {t.mf.supportLow(), t.mf.supportHigh()}) {
      if (x > v.min && x < v.max) points.push_back(x);
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  auto mask = [&v](double x) {
    std::uint64_t m = 0;
    for (size_t i = 0; i < v.terms.size(); ++i) {
      if (v.terms[i].mf.covers(x)) m |= std::uint64_t{1} << i;
    }
    return m;
  };
  std::vector<Piece> pieces;
  for (size_t i = 0; i < points.size(); ++i) {
    pieces.push_back({points[i], points[i], mask(points[i])});
    if (i + 1 < points.size()) {
      pieces.push_back({points[i], points[i + 1], mask(0.5 * (points[i] + points[i + 1]))});
    }
  }
  return pieces;
}

std::string describePiece(const Variable& v, const Piece& p) {
  std::ostringstream s;
  s.precision(6);
  s << v.name;
  if (p.lo == p.hi) {
    s << " = " << p.lo;
  } else {
    s << " in (" << p.lo << ", " << p.hi << ")";
  }
  if (!v.unit.empty()) s << ' ' << v.unit;
  return s.str();
}

}  // namespace

MamdaniEngine::MamdaniEngine(RuleBase base) : base_(std::move(base)) {
  validateRuleBase(base_);
  for (const Term& t : base_.length.terms) {
    if (!t.mf.isPiecewiseLinear()) exact_ = false;
    if (t.mf.supportLow() >= base_.length.max || t.mf.supportHigh() <= base_.length.min) {
      throw std::invalid_argument("output '" + base_.length.name + "': term '" + t.name + "' (" +
                                  t.mf.describe() + ") has no area inside the universe");
    }
  }
  checkCoverage();
  const size_t n_out = base_.length.terms.size();
  mu_frequency_.assign(base_.frequency.terms.size(), 0.0);
  mu_strength_.assign(base_.strength.terms.size(), 0.0);
  activation_.assign(n_out, 0.0);
  active_.assign(n_out, 0);
  breakpoints_.assign(2 + 6 * n_out, 0.0);
  line_value_.assign(n_out + 1, 0.0);
  line_slope_.assign(n_out + 1, 0.0);
}

void MamdaniEngine::checkCoverage() const {
  const std::vector<Piece> f = coveragePieces(base_.frequency);
  const std::vector<Piece> s = coveragePieces(base_.strength);
  int holes = 0;
  std::string first;
  for (const Piece& pf : f) {
    for (const Piece& ps : s) {
      bool covered = false;
      for (size_t i = 0; i < base_.rules.size() && !covered; ++i) {
        if (!(pf.active >> i & 1u)) continue;
        for (size_t j = 0; j < base_.rules[i].size(); ++j) {
          if ((ps.active >> j & 1u) && base_.rules[i][j] != RuleBase::kNoRule) {
            covered = true;
            break;
          }
        }
      }
      if (!covered) {
        if (holes == 0)
          first = describePiece(base_.frequency, pf) + " and " + describePiece(base_.strength, ps);
        ++holes;
      }
    }
  }
  if (holes > 0) {
    throw std::invalid_argument(
        "rule base '" + base_.name + "' does not cover its inputs: " + "no rule fires for " +
        first +
        (holes > 1 ? " (and " + std::to_string(holes - 1) + " more uncovered regions)"
                   : std::string()));
  }
}

FuzzyOutput MamdaniEngine::evaluate(double frequency, double strength) {
  FuzzyOutput out;
  ++counters_.evaluations;
  if (std::isnan(frequency) || std::isnan(strength)) {
    ++counters_.no_rule_fired;
    out.value = std::nan("");
    return out;
  }
  const Variable& fv = base_.frequency;
  const Variable& sv = base_.strength;
  if (frequency < fv.min || frequency > fv.max) {
    frequency = std::min(std::max(frequency, fv.min), fv.max);
    out.frequency_clamped = true;
    ++counters_.frequency_clamped;
  }
  if (strength < sv.min || strength > sv.max) {
    strength = std::min(std::max(strength, sv.min), sv.max);
    out.strength_clamped = true;
    ++counters_.strength_clamped;
  }
  for (size_t i = 0; i < fv.terms.size(); ++i) mu_frequency_[i] = fv.terms[i].mf(frequency);
  for (size_t j = 0; j < sv.terms.size(); ++j) mu_strength_[j] = sv.terms[j].mf(strength);
  std::fill(activation_.begin(), activation_.end(), 0.0);
  for (size_t i = 0; i < base_.rules.size(); ++i) {
    if (mu_frequency_[i] <= 0.0) continue;
    const std::vector<int>& row = base_.rules[i];
    for (size_t j = 0; j < row.size(); ++j) {
      if (row[j] == RuleBase::kNoRule) continue;
      const double w = std::min(mu_frequency_[i], mu_strength_[j]);
      if (w > activation_[row[j]]) activation_[row[j]] = w;
    }
  }
  bool nonzero = false;
  out.value = exact_ ? centroidExact(&nonzero) : centroidSampled(&nonzero);
  out.fired = nonzero;
  if (!nonzero) {
    ++counters_.no_rule_fired;
    out.value = std::nan("");
  }
  return out;
}

double MamdaniEngine::centroidExact(bool* nonzero) {
  const Variable& ov = base_.length;
  const double lo = ov.min, hi = ov.max;
  const size_t n_out = ov.terms.size();
  // Breakpoints of the output set: universe ends, vertices and clip crossings of active terms.
  size_t nb = 0;
  breakpoints_[nb++] = lo;
  breakpoints_[nb++] = hi;
  // The active terms once (with Ruspini inputs at most four of them), not every term per piece.
  size_t na = 0;
  for (size_t k = 0; k < n_out; ++k) {
    if (activation_[k] > 0.0) active_[na++] = static_cast<int>(k);
  }
  double tmp[6];
  for (size_t a = 0; a < na; ++a) {
    const size_t k = static_cast<size_t>(active_[a]);
    const int n = ov.terms[k].mf.clippedBreakpoints(activation_[k], tmp);
    for (int i = 0; i < n; ++i) {
      if (tmp[i] > lo && tmp[i] < hi) breakpoints_[nb++] = tmp[i];
    }
  }
  std::sort(breakpoints_.begin(), breakpoints_.begin() + nb);

  double area = 0.0, moment = 0.0;
  // Integrates the line y(x) = value + slope (x - xm) from u0 to u1 into area and moment.
  auto integrate = [&area, &moment](double u0, double u1, double y0, double y1) {
    const double h = u1 - u0;
    area += 0.5 * (y0 + y1) * h;
    moment += h * (u0 * (2.0 * y0 + y1) + u1 * (y0 + 2.0 * y1)) / 6.0;
  };
  for (size_t b = 0; b + 1 < nb; ++b) {
    const double x0 = breakpoints_[b], x1 = breakpoints_[b + 1];
    if (!(x1 > x0)) continue;
    const double xm = 0.5 * (x0 + x1);
    // On (x0, x1) every clipped term is one line; line 0 is the zero baseline.
    size_t nl = 0;
    line_value_[nl] = 0.0;
    line_slope_[nl] = 0.0;
    ++nl;
    for (size_t a = 0; a < na; ++a) {
      const size_t k = static_cast<size_t>(active_[a]);
      double v, s;
      ov.terms[k].mf.clippedPiece(xm, activation_[k], &v, &s);
      if (v <= 0.0 && s == 0.0) continue;
      line_value_[nl] = v;
      line_slope_[nl] = s;
      ++nl;
    }
    auto at = [this, xm](size_t l, double x) { return line_value_[l] + line_slope_[l] * (x - xm); };
    // Upper envelope: start with the highest line at x0 (steepest on ties), then hand over to a
    // steeper line at each crossing; slopes increase strictly, so at most nl hand-overs.
    size_t cur = 0;
    for (size_t l = 1; l < nl; ++l) {
      const double d = at(l, x0) - at(cur, x0);
      if (d > 0.0 || (d == 0.0 && line_slope_[l] > line_slope_[cur])) cur = l;
    }
    double x = x0;
    while (true) {
      double next_x = x1;
      size_t next = nl;
      for (size_t l = 0; l < nl; ++l) {
        const double ds = line_slope_[l] - line_slope_[cur];
        if (ds <= 0.0) continue;
        const double xc = x + std::max(0.0, at(cur, x) - at(l, x)) / ds;
        if (xc < next_x || (xc == next_x && next < nl && line_slope_[l] > line_slope_[next])) {
          next_x = xc;
          next = l;
        }
      }
      integrate(x, next_x, at(cur, x), at(cur, next_x));
      if (next == nl) break;
      cur = next;
      x = next_x;
    }
  }
  *nonzero = area > 0.0;
  return moment / area;
}

double MamdaniEngine::centroidSampled(bool* nonzero) {
  const Variable& ov = base_.length;
  const int n = base_.centroid_resolution;
  const double dx = (ov.max - ov.min) / n;
  double area = 0.0, moment = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = ov.min + (i + 0.5) * dx;
    double mu = 0.0;
    for (size_t k = 0; k < ov.terms.size(); ++k) {
      if (activation_[k] <= 0.0) continue;
      mu = std::max(mu, std::min(activation_[k], ov.terms[k].mf(x)));
    }
    area += mu;
    moment += mu * x;
  }
  *nonzero = area > 0.0;
  return moment / area;
}

}  // namespace pdr_fuzzy

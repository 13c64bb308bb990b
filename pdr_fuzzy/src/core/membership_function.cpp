#include "pdr_fuzzy/membership_function.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pdr_fuzzy {

MembershipFunction MembershipFunction::triangle(double a, double b, double c) {
  return MembershipFunction(Shape::kTriangle, {a, b, c, 0.0});
}
MembershipFunction MembershipFunction::trapezoid(double a, double b, double c, double d) {
  return MembershipFunction(Shape::kTrapezoid, {a, b, c, d});
}
MembershipFunction MembershipFunction::gaussian(double mean, double sigma) {
  return MembershipFunction(Shape::kGaussian, {mean, sigma, 0.0, 0.0});
}

int MembershipFunction::parameterCount() const {
  switch (shape_) {
    case Shape::kTriangle:
      return 3;
    case Shape::kTrapezoid:
      return 4;
    case Shape::kGaussian:
      return 2;
  }
  return 0;
}

const char* MembershipFunction::shapeName(Shape shape) {
  switch (shape) {
    case Shape::kTriangle:
      return "triangle";
    case Shape::kTrapezoid:
      return "trapezoid";
    case Shape::kGaussian:
      return "gaussian";
  }
  return "?";
}

std::string MembershipFunction::describe() const {
  std::ostringstream s;
  s.precision(10);
  s << shapeName(shape_);
  for (int i = 0; i < parameterCount(); ++i) s << ' ' << p_[i];
  return s.str();
}

void MembershipFunction::validate() const {
  for (int i = 0; i < parameterCount(); ++i) {
    if (!std::isfinite(p_[i])) {
      throw std::invalid_argument(describe() +
                                  ": parameters must be finite (put shoulders at the universe "
                                  "bounds instead of infinity)");
    }
  }
  switch (shape_) {
    case Shape::kTriangle:
      if (!(p_[0] <= p_[1] && p_[1] <= p_[2] && p_[0] < p_[2])) {
        throw std::invalid_argument(describe() + ": a triangle needs a <= b <= c and a < c");
      }
      break;
    case Shape::kTrapezoid:
      if (!(p_[0] <= p_[1] && p_[1] <= p_[2] && p_[2] <= p_[3] && p_[0] < p_[3])) {
        throw std::invalid_argument(describe() + ": a trapezoid needs a <= b <= c <= d and a < d");
      }
      break;
    case Shape::kGaussian:
      if (!(p_[1] > 0.0)) throw std::invalid_argument(describe() + ": sigma must be > 0");
      break;
  }
}

double MembershipFunction::operator()(double x) const {
  const double a = p_[0], b = p_[1], c = p_[2];
  switch (shape_) {
    case Shape::kTriangle:
      if (x < a || x > c) return 0.0;
      if (x == b) return 1.0;
      if (x < b) return (x - a) / (b - a);
      return (c - x) / (c - b);
    case Shape::kTrapezoid: {
      const double d = p_[3];
      if (x < a || x > d) return 0.0;
      if (x < b) return (x - a) / (b - a);
      if (x <= c) return 1.0;
      if (x < d) return (d - x) / (d - c);
      return 0.0;
    }
    case Shape::kGaussian: {
      const double z = (x - a) / b;
      return std::exp(-0.5 * z * z);
    }
  }
  return 0.0;
}

void MembershipFunction::clippedPiece(double x, double level, double* value, double* slope) const {
  // Piecewise-linear shapes only: a triangle is a trapezoid with b == c.
  const double a = p_[0], b = p_[1];
  const double c = shape_ == Shape::kTriangle ? p_[1] : p_[2];
  const double d = shape_ == Shape::kTriangle ? p_[2] : p_[3];
  double v = 0.0, s = 0.0;
  if (x <= a || x >= d) {
    v = 0.0;
  } else if (x < b) {
    s = 1.0 / (b - a);
    v = (x - a) * s;
  } else if (x <= c) {
    v = 1.0;
  } else {
    s = -1.0 / (d - c);
    v = (d - x) / (d - c);
  }
  if (v >= level) {
    v = level;
    s = 0.0;
  }
  *value = v;
  *slope = s;
}

int MembershipFunction::clippedBreakpoints(double level, double* out) const {
  const double a = p_[0], b = p_[1];
  const double c = shape_ == Shape::kTriangle ? p_[1] : p_[2];
  const double d = shape_ == Shape::kTriangle ? p_[2] : p_[3];
  int n = 0;
  out[n++] = a;
  out[n++] = b;
  if (c != b) out[n++] = c;
  out[n++] = d;
  if (level < 1.0) {
    if (b > a) out[n++] = a + level * (b - a);
    if (d > c) out[n++] = d - level * (d - c);
  }
  return n;
}

namespace {
// Half-width, in sigmas, of the interval where a gaussian is >= kGaussianCoverageLevel.
double gaussianHalfWidth() {
  return std::sqrt(-2.0 * std::log(MembershipFunction::kGaussianCoverageLevel));
}
}  // namespace

double MembershipFunction::supportLow() const {
  return shape_ == Shape::kGaussian ? p_[0] - gaussianHalfWidth() * p_[1] : p_[0];
}
double MembershipFunction::supportHigh() const {
  switch (shape_) {
    case Shape::kTriangle:
      return p_[2];
    case Shape::kTrapezoid:
      return p_[3];
    case Shape::kGaussian:
      return p_[0] + gaussianHalfWidth() * p_[1];
  }
  return 0.0;
}

bool MembershipFunction::covers(double x) const {
  const double v = (*this)(x);
  return shape_ == Shape::kGaussian ? v >= kGaussianCoverageLevel : v > 0.0;
}

void MembershipFunction::translate(double dx) {
  const int n = shape_ == Shape::kGaussian ? 1 : parameterCount();
  for (int i = 0; i < n; ++i) p_[i] += dx;
}

double MembershipFunction::centre() const {
  switch (shape_) {
    case Shape::kTriangle:
      return p_[1];
    case Shape::kTrapezoid:
      return 0.5 * (p_[1] + p_[2]);
    case Shape::kGaussian:
      return p_[0];
  }
  return 0.0;
}

}  // namespace pdr_fuzzy

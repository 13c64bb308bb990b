// Membership functions of the Mamdani engine: triangle, trapezoid and gaussian.
// Units are those of the variable the term belongs to.
#pragma once

#include <array>
#include <string>

namespace pdr_fuzzy {

enum class Shape { kTriangle, kTrapezoid, kGaussian };

// Semantics (the same as fuzzylite's terms, so FLL bases mean the same here):
//   triangle a b c (a <= b <= c, a < c): 0 outside [a, c], 1 at b, linear in between; a == b or
//     b == c give a shoulder (value 1 at that vertex).
//   trapezoid a b c d (a <= b <= c <= d, a < d): 0 outside [a, d], 1 on [b, c], linear in between.
//   gaussian mean sigma (sigma > 0): exp(-(x - mean)^2 / (2 sigma^2)).
class MembershipFunction {
 public:
  static MembershipFunction triangle(double a, double b, double c);
  static MembershipFunction trapezoid(double a, double b, double c, double d);
  static MembershipFunction gaussian(double mean, double sigma);

  // Throws std::invalid_argument (message: what is wrong) unless the parameters are finite and
  // ordered as above.
  void validate() const;

  double operator()(double x) const;

  // Value and slope of the function on the linear piece containing x, with the function clipped
  // at `level` (min implication). Only for piecewise-linear shapes; x must not be a vertex or a
  // clip crossing (the engine evaluates at interval midpoints).
  void clippedPiece(double x, double level, double* value, double* slope) const;

  // Breakpoints where the clipped function changes slope: the vertices and the points where the
  // function crosses `level`. Writes at most 6 values to out; returns how many.
  int clippedBreakpoints(double level, double* out) const;

  // The interval outside which covers() is false: [a, c] or [a, d] for the piecewise-linear
  // shapes; for gaussians the interval where the value is >= kGaussianCoverageLevel.
  double supportLow() const;
  double supportHigh() const;

  // True where the term counts as firing at x for the coverage check: value > 0 for the
  // piecewise-linear shapes, value >= kGaussianCoverageLevel for gaussians.
  bool covers(double x) const;

  // Moves the whole function by dx (tuning of term centres).
  void translate(double dx);
  // The term's centre: b, (b + c) / 2 or the mean.
  double centre() const;

  Shape shape() const { return shape_; }
  bool isPiecewiseLinear() const { return shape_ != Shape::kGaussian; }
  const std::array<double, 4>& parameters() const { return p_; }
  int parameterCount() const;
  std::array<double, 4>& mutableParameters() { return p_; }
  // "triangle 0.1 0.2 0.3" (used in messages and the YAML writer).
  std::string describe() const;
  static const char* shapeName(Shape shape);

  static constexpr double kGaussianCoverageLevel = 1e-6;

 private:
  MembershipFunction(Shape shape, std::array<double, 4> p) : shape_(shape), p_(p) {}
  Shape shape_;
  std::array<double, 4> p_;
};

}  // namespace pdr_fuzzy

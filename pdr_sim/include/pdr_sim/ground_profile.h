// The height of the floor a walker treads along a route section, as a function of the arc
// length s [m]: piecewise linear between knots (the waypoints; a staircase is a leg whose end
// knot is higher than its start), with parabolic blends at the interior knots so that the
// vertical velocity stays continuous (its change is spread over up to kBlendHalfWidth either
// side of the knot). ROS-free.
#pragma once

#include <vector>

namespace pdr_sim {

class GroundProfile {
 public:
  // Half-width [m] of the blend at an interior knot (at most half of either neighbouring
  // segment): at 0.5 m/s along the path and a slope change of 0.7, the walker's pelvis
  // accelerates vertically by v^2 dm / (2 r) = 0.18 m/s^2 at the foot and the top of a flight.
  static constexpr double kBlendHalfWidth = 0.5;

  // Appends a knot; s must exceed the previous knot's (throws std::invalid_argument).
  void addKnot(double s, double z);
  bool empty() const { return knots_.empty(); }
  // Floor height [m] at arc length s, clamped to the knots' span.
  double height(double s) const;
  double endHeight() const { return knots_.empty() ? 0.0 : knots_.back().z; }

 private:
  struct Knot {
    double s, z;
  };
  double blendHalfWidth(std::size_t k) const;  // interior knots only
  std::vector<Knot> knots_;
};

}  // namespace pdr_sim

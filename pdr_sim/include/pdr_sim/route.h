// A planar walking route: a chain of straight lines and circular arcs (corner fillets), walked
// by arc length s [m]. Map frame (REP-103: x east, y north), heading = ENU yaw [rad]. ROS-free.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace pdr_sim {

class Route {
 public:
  // Appends a straight line from the route's current end (or `from` for the first element).
  void addLine(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
  // Appends an arc tangent to the current end direction, turning by `sweep` [rad] (positive =
  // left, counter-clockwise) on a circle of `radius` [m].
  void addArc(double radius, double sweep);

  double length() const { return total_length_; }
  bool empty() const { return elements_.empty(); }
  Eigen::Vector2d start() const;
  Eigen::Vector2d end() const;
  double startHeading() const;
  double endHeading() const;

  // Position and tangent heading at arc length s, clamped to [0, length()].
  Eigen::Vector2d position(double s) const;
  double heading(double s) const;

 private:
  struct Element {
    bool is_arc;
    double s0;               // arc length at the element's start [m]
    double length;           // [m]
    Eigen::Vector2d origin;  // line: start point; arc: circle centre
    double angle;            // line: heading; arc: start heading
    double radius;           // arc only
    double turn;             // arc only: +1 left, -1 right
  };
  const Element& elementAt(double s) const;

  std::vector<Element> elements_;
  double total_length_ = 0.0;
};

// Smallest signed difference a - b wrapped to (-pi, pi].
double angleDiff(double a, double b);

}  // namespace pdr_sim

#include "pdr_sim/route.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdr_sim {

double angleDiff(double a, double b) {
  double d = std::remainder(a - b, 2.0 * M_PI);
  if (d <= -M_PI) d += 2.0 * M_PI;
  return d;
}

void Route::addLine(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d start = elements_.empty() ? from : end();
  const Eigen::Vector2d d = to - start;
  const double len = d.norm();
  if (len <= 0.0) return;
  elements_.push_back({false, total_length_, len, start, std::atan2(d.y(), d.x()), 0.0, 0.0});
  total_length_ += len;
}

void Route::addArc(double radius, double sweep) {
  if (elements_.empty()) throw std::logic_error("Route::addArc: the route needs a start first");
  if (radius <= 0.0 || sweep == 0.0) return;
  const double h0 = endHeading();
  const double turn = sweep > 0.0 ? 1.0 : -1.0;
  // The centre lies to the left (turn = +1) or right of the current direction.
  const Eigen::Vector2d normal(-std::sin(h0) * turn, std::cos(h0) * turn);
  const Eigen::Vector2d centre = end() + radius * normal;
  const double len = radius * std::abs(sweep);
  elements_.push_back({true, total_length_, len, centre, h0, radius, turn});
  total_length_ += len;
}

const Route::Element& Route::elementAt(double s) const {
  if (elements_.empty()) throw std::logic_error("Route: empty route");
  // Routes have tens of elements: a linear scan is clearer than a search and fast enough.
  for (const Element& e : elements_) {
    if (s < e.s0 + e.length) return e;
  }
  return elements_.back();
}

Eigen::Vector2d Route::position(double s) const {
  const Element& e = elementAt(s);
  const double u = std::clamp(s - e.s0, 0.0, e.length);
  if (!e.is_arc) return e.origin + u * Eigen::Vector2d(std::cos(e.angle), std::sin(e.angle));
  // Point on the circle: centre minus the normal at the current heading.
  const double h = e.angle + e.turn * u / e.radius;
  return e.origin - e.radius * e.turn * Eigen::Vector2d(-std::sin(h), std::cos(h));
}

double Route::heading(double s) const {
  const Element& e = elementAt(s);
  if (!e.is_arc) return e.angle;
  const double u = std::clamp(s - e.s0, 0.0, e.length);
  return std::remainder(e.angle + e.turn * u / e.radius, 2.0 * M_PI);
}

Eigen::Vector2d Route::start() const { return position(0.0); }
Eigen::Vector2d Route::end() const { return position(total_length_); }
double Route::startHeading() const { return heading(0.0); }
double Route::endHeading() const { return heading(total_length_); }

}  // namespace pdr_sim

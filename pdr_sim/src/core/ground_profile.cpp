#include "pdr_sim/ground_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdr_sim {

void GroundProfile::addKnot(double s, double z) {
  if (!knots_.empty() && !(s > knots_.back().s)) {
    throw std::invalid_argument("GroundProfile: knot at s = " + std::to_string(s) +
                                " m does not follow the previous one");
  }
  knots_.push_back({s, z});
}

double GroundProfile::blendHalfWidth(std::size_t k) const {
  return std::min({kBlendHalfWidth, 0.5 * (knots_[k].s - knots_[k - 1].s),
                   0.5 * (knots_[k + 1].s - knots_[k].s)});
}

double GroundProfile::height(double s) const {
  if (knots_.empty()) return 0.0;
  if (s <= knots_.front().s) return knots_.front().z;
  if (s >= knots_.back().s) return knots_.back().z;
  std::size_t k = 1;
  while (k + 1 < knots_.size() && s >= knots_[k].s) ++k;
  // s lies in [knots_[k-1].s, knots_[k].s).
  const Knot& a = knots_[k - 1];
  const Knot& b = knots_[k];
  const double slope = (b.z - a.z) / (b.s - a.s);
  double z = a.z + slope * (s - a.s);
  // The blend of the knot at either end of the segment, when s is within its half-width:
  // z_k + m0 u + (m1 - m0) (u + r)^2 / (4 r), u = s - s_k, replaces the two lines there.
  auto blend = [&](std::size_t j) {
    if (j == 0 || j + 1 >= knots_.size()) return;
    const double r = blendHalfWidth(j);
    const double u = s - knots_[j].s;
    if (!(r > 0.0) || std::abs(u) >= r) return;
    const double m0 = (knots_[j].z - knots_[j - 1].z) / (knots_[j].s - knots_[j - 1].s);
    const double m1 = (knots_[j + 1].z - knots_[j].z) / (knots_[j + 1].s - knots_[j].s);
    z = knots_[j].z + m0 * u + (m1 - m0) * (u + r) * (u + r) / (4.0 * r);
  };
  blend(k - 1);
  blend(k);
  return z;
}

}  // namespace pdr_sim

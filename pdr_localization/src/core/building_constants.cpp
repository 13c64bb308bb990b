#include "pdr_localization/building_constants.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdr_localization {
namespace {

// Sum of unit vectors of angles, for circular means.
struct CircularSum {
  double x = 0.0, y = 0.0;
  std::size_t n = 0;
  void add(double a) {
    x += std::cos(a);
    y += std::sin(a);
    ++n;
  }
  double mean() const { return std::atan2(y, x); }
  // sqrt(-2 ln R), R the mean resultant length; pi when the angles cancel. R is clamped to 1:
  // equal angles can sum to R = 1 + 2e-16, whose NaN std::min would turn into pi.
  double deviation() const {
    const double r = std::min(1.0, std::hypot(x, y) / static_cast<double>(n));
    // max: -2 ln 1 is -0, whose root -0 a file would show as "-0".
    return std::min(M_PI, std::sqrt(std::max(0.0, -2.0 * std::log(r))));
  }
};

}  // namespace

WalkFit fitWalk(const SurveyedWalk& walk) {
  const std::vector<Waypoint>& wps = walk.waypoints;
  if (wps.size() < 2)
    throw std::invalid_argument("fitWalk: " + std::to_string(wps.size()) +
                                " surveyed points, at least 2 needed");
  WalkFit fit;
  oracleDeadReckoningErrors(walk.steps, wps, &fit.rotation);
  fit.scale = trackScale(walk.steps, wps);
  CircularSum field;
  for (const StepInput& s : walk.steps)
    if (std::isfinite(s.mag_yaw) && s.t >= wps.front().t && s.t <= wps.back().t)
      field.add(s.mag_yaw + fit.rotation);
  fit.field_yaw = field.mean();
  fit.field_steps = field.n;
  return fit;
}

BuildingConstants fitBuilding(const std::vector<WalkFit>& walks, long leave_out) {
  CircularSum rotation, field;
  std::vector<double> scales;
  for (std::size_t j = 0; j < walks.size(); ++j) {
    if (static_cast<long>(j) == leave_out) continue;
    rotation.add(walks[j].rotation);
    if (walks[j].field_steps > 0) field.add(walks[j].field_yaw);
    if (std::isfinite(walks[j].scale)) scales.push_back(walks[j].scale);
  }
  if (rotation.n < 2)
    throw std::invalid_argument("fitBuilding: " + std::to_string(rotation.n) +
                                " walks, at least 2 needed");
  if (scales.empty()) throw std::invalid_argument("fitBuilding: no walk's track moved");
  BuildingConstants c;
  c.walks = rotation.n;
  c.heading_offset_mean = rotation.mean();
  // The rotations lie on the oracle's grid, so a spread below its rounding (step / sqrt(12), a
  // uniform rounding error's standard deviation) is not resolved; walks that agree to the grid
  // would give sigma 0, a prior the particle filter and the building file's readers refuse
  // (heading_offset_sigma in (0, pi]).
  c.heading_offset_sigma = std::max(rotation.deviation(), kOracleRotationStep / std::sqrt(12.0));
  std::vector<double> deviation;
  for (std::size_t j = 0; j < walks.size(); ++j)
    if (static_cast<long>(j) != leave_out)
      deviation.push_back(std::abs(wrapAngle(walks[j].rotation - c.heading_offset_mean)));
  c.rotation_deviation_median = percentile(deviation, 0.5);
  c.field_walks = field.n;
  c.mag_north_yaw = field.n > 0 ? field.mean() : NAN;
  c.mag_north_spread = field.n > 0 ? field.deviation() : NAN;
  c.scale_walks = scales.size();
  c.step_scale = percentile(scales, 0.5);
  c.step_scale_p10 = percentile(scales, 0.1);
  c.step_scale_p90 = percentile(scales, 0.9);
  return c;
}

}  // namespace pdr_localization

// A simulated walk along surveyed waypoints: steps along the straight lines between them, with a
// heading-frame rotation the filter is not told, a slowly drifting heading bias and step noise.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {
namespace testing {

struct WalkNoise {
  double step_length = 0.7;       // [m] true step length
  double length_sigma = 0.05;     // [m] per-step error of the reported length
  double heading_sigma = 0.05;    // [rad] per-step white heading error
  double bias_walk_sigma = 0.01;  // [rad/step] random walk of the heading bias
  double rotation = 0.0;          // [rad] heading source frame vs map
};

inline std::vector<StepInput> walkAlong(const std::vector<Waypoint>& wps, const WalkNoise& n,
                                        std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<StepInput> steps;
  double bias = 0.0, carry = 0.0;
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const double dx = wps[k].x - wps[k - 1].x, dy = wps[k].y - wps[k - 1].y;
    const double d = std::hypot(dx, dy), h = std::atan2(dy, dx);
    // Steps of step_length along the leg (the last one of a leg shortened to end on the waypoint).
    double s = 0.0;
    while (s < d - 1e-9) {
      const double len = std::fmin(n.step_length - carry, d - s);
      s += len;
      carry = 0.0;
      StepInput st;
      st.t = wps[k - 1].t + (wps[k].t - wps[k - 1].t) * s / d;
      st.length = len + n.length_sigma * n01(rng);
      bias += n.bias_walk_sigma * n01(rng);
      st.heading = wrapAngle(h - n.rotation + bias + n.heading_sigma * n01(rng));
      st.length_variance = n.length_sigma * n.length_sigma;
      st.heading_variance = n.heading_sigma * n.heading_sigma;
      steps.push_back(st);
    }
  }
  return steps;
}

}  // namespace testing
}  // namespace pdr_localization

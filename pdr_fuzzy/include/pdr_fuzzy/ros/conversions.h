// pdr_msgs <-> core conversions of the step-length estimator.
#pragma once

#include <pdr_msgs/Step.h>
#include <pdr_msgs/StepEvent.h>

#include "pdr_fuzzy/step_length_estimator.h"

namespace pdr_fuzzy {

inline StepFeatures fromMsg(const pdr_msgs::StepEvent& e) {
  StepFeatures f;
  f.frequency = e.frequency;
  f.strength = e.strength;
  f.vertical_p2p = e.vertical_p2p;
  f.period = e.period;
  f.frequency_variance = e.frequency_variance;
  f.strength_variance = e.strength_variance;
  return f;
}

inline pdr_msgs::Step toMsg(const pdr_msgs::StepEvent& event, const StepLengthEstimate& est) {
  pdr_msgs::Step s;
  s.event = event;
  s.length = est.length;
  s.length_variance = est.variance;
  return s;
}

}  // namespace pdr_fuzzy

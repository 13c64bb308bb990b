#include "pdr_fuzzy/ros/step_length_ros.h"

#include <pdr_msgs/Step.h>
#include <ros/package.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <sstream>

#include "pdr_driver/ros/params.h"
#include "pdr_fusion/ros/building_overrides.h"
#include "pdr_fuzzy/ros/conversions.h"

namespace pdr_fuzzy {

StepLengthConfig readStepLengthConfig(const ros::NodeHandle& pnh) {
  StepLengthConfig c;
  using pdr_driver::param;
  c.model = param(pnh, "model", c.model);
  const std::string default_base =
      ros::package::getPath("pdr_fuzzy") + "/config/default_adult.yaml";
  c.rule_base = param(pnh, "rule_base", default_base);
  c.walker_height = param(pnh, "walker_height", c.walker_height);
  c.weinberg_k = param(pnh, "weinberg_k", c.weinberg_k);
  c.kim_k = param(pnh, "kim_k", c.kim_k);
  c.constant_length = param(pnh, "constant_length", c.constant_length);
  c.model_std = param(pnh, "model_std", c.model_std);
  // ~building_file's step model and constant (an explicit parameter that says otherwise is
  // refused there).
  pdr_fusion::ros_layer::BuildingOverrides building(pnh,
                                                    pdr_fusion::building::Component::StepLength);
  building.apply("model", c.model);
  building.apply("walker_height", c.walker_height);
  building.apply("weinberg_k", c.weinberg_k);
  building.apply("kim_k", c.kim_k);
  building.apply("constant_length", c.constant_length);
  building.checkAllApplied();
  return c;
}

StepLengthRos::StepLengthRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : config_(readStepLengthConfig(pnh)), updater_(nh, pnh, pnh.getNamespace()) {
  // Diagnostics go out on their own timer (steps come too seldom to drive Updater::update()),
  // every ~diagnostic_period as the other nodes' updaters publish theirs.
  const double diagnostic_period = pdr_driver::paramInRange(pnh, "diagnostic_period", 1.0, 0.0,
                                                            60.0, pdr_driver::Interval::LowOpen);
  try {
    estimator_ = makeStepLengthEstimator(config_);
  } catch (const RuleBaseError& e) {
    throw RuleBaseError("parameter ~rule_base: " + std::string(e.what()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("parameter ~" + std::string(e.what()));
  }
  pub_ = nh.advertise<pdr_msgs::Step>("pdr/steps", 50);
  sub_ = nh.subscribe("pdr/step_events", 50, &StepLengthRos::onStepEvent, this);
  updater_.setHardwareID("none");
  updater_.add("step length", this, &StepLengthRos::diagnose);
  diag_timer_ = nh.createTimer(ros::Duration(diagnostic_period),
                               [this](const ros::TimerEvent&) { updater_.force_update(); });
  wait_timer_ = nh.createTimer(ros::Duration(10.0), &StepLengthRos::onWaitTimer, this);
  ROS_INFO("step_length: model %s%s%s", config_.model.c_str(),
           config_.model == "fuzzy" ? (", rule base " + config_.rule_base).c_str() : "",
           config_.walker_height > 0.0
               ? (", walker height " + std::to_string(config_.walker_height) + " m").c_str()
               : "");
}

void StepLengthRos::onWaitTimer(const ros::TimerEvent&) {
  if (received_ == 0) {
    ROS_WARN("step_length: still waiting for data on %s", sub_.getTopic().c_str());
  }
}

void StepLengthRos::onStepEvent(const pdr_msgs::StepEvent::ConstPtr& msg) {
  ++received_;
  const StepLengthEstimate est = estimator_->estimate(fromMsg(*msg));
  if (!est.valid) {
    ROS_WARN_THROTTLE(5.0,
                      "step_length: step %u not estimated (frequency %g Hz, strength %g m/s, "
                      "p2p %g m/s^2): invalid features or no rule fired; counted in diagnostics",
                      msg->index, msg->frequency, msg->strength, msg->vertical_p2p);
    return;
  }
  if (est.out_of_range) {
    ROS_WARN_THROTTLE(10.0,
                      "step_length: step %u outside the model's input range (frequency %g Hz, "
                      "strength %g m/s), clamped",
                      msg->index, msg->frequency, msg->strength);
  }
  pub_.publish(boost::make_shared<pdr_msgs::Step>(toMsg(*msg, est)));  // shared, not copied
  ++published_;
}

void StepLengthRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const EstimatorCounters& c = estimator_->counters();
  if (c.invalid_inputs > 0 || c.no_rule_fired > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 "steps dropped: invalid features or no rule fired");
  } else if (c.out_of_range > 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 "inputs outside the model's range were clamped");
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "ok");
  }
  stat.add("model", config_.model);
  if (config_.model == "fuzzy") stat.add("rule_base", config_.rule_base);
  stat.add("walker_height [m]", config_.walker_height);
  stat.add("steps", c.steps);
  stat.add("published", published_);
  stat.add("out_of_universe", c.out_of_range);
  stat.add("no_rule_fired", c.no_rule_fired);
  stat.add("invalid_inputs", c.invalid_inputs);
}

}  // namespace pdr_fuzzy

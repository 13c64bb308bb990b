// StepRateTask (step_node's step rate diagnostics): standing is OK where diagnostic_updater's
// FrequencyStatus says ERROR, a rate above the limit is WARN, the window spans the last
// kWindow reports and restarts with clear_window(). Simulated ROS time, no master.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "pdr_fusion/ros/step_rate_task.h"

namespace pdr_fusion {
namespace ros_layer {
namespace {

struct Report {
  int level = -1;
  double window = -1.0, rate = -1.0;
  long events = -1;
};

Report report(StepRateTask& task) {
  diagnostic_updater::DiagnosticStatusWrapper stat;
  task.run(stat);
  Report r;
  r.level = stat.level;
  for (const auto& kv : stat.values) {
    if (kv.key == "Duration of window (s)") r.window = std::atof(kv.value.c_str());
    if (kv.key == "Actual frequency (Hz)") r.rate = std::atof(kv.value.c_str());
    if (kv.key == "Events in window") r.events = std::atol(kv.value.c_str());
  }
  return r;
}

// `steps` ticks spread over one second of sim time from t, then a report at t + 1.
Report secondOfSteps(StepRateTask& task, double t, int steps) {
  for (int k = 0; k < steps; ++k) {
    ros::Time::setNow(ros::Time(t + (k + 0.5) / steps));
    task.tick();
  }
  ros::Time::setNow(ros::Time(t + 1.0));
  return report(task);
}

TEST(StepRateTask, StandingIsOkWalkingIsMeasuredTooFastWarns) {
  ros::Time::init();
  ros::Time::setNow(ros::Time(1000.0));
  StepRateTask task("steps", 5.0);
  // Standing for the whole window: no steps, no fault.
  Report r;
  for (int s = 0; s < 12; ++s) r = secondOfSteps(task, 1000.0 + s, 0);
  EXPECT_EQ(r.level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(r.events, 0);
  EXPECT_NEAR(r.window, StepRateTask::kWindow, 1e-9);  // the last 10 reports, 1 s apart
  // Walking at 2 steps/s: once the window holds only walking, 2 Hz.
  for (int s = 12; s < 24; ++s) r = secondOfSteps(task, 1000.0 + s, 2);
  EXPECT_EQ(r.level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(r.events, 20);
  EXPECT_NEAR(r.rate, 2.0, 1e-9);
  // 8 per second is faster than anybody walks.
  for (int s = 24; s < 36; ++s) r = secondOfSteps(task, 1000.0 + s, 8);
  EXPECT_EQ(r.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NEAR(r.rate, 8.0, 1e-9);
}

TEST(StepRateTask, ClearWindowStartsTheWindowNow) {
  ros::Time::init();
  ros::Time::setNow(ros::Time(0.0));
  StepRateTask task("steps", 5.0);  // constructed before the clock: t = 0
  ros::Time::setNow(ros::Time(1000.0));
  task.clear_window();
  const Report r = secondOfSteps(task, 1000.0, 2);
  EXPECT_NEAR(r.window, 1.0, 1e-9);
  EXPECT_NEAR(r.rate, 2.0, 1e-9);
  // Without the restart the first window spans the 1000 s since construction.
  ros::Time::setNow(ros::Time(0.0));
  StepRateTask from_zero("steps", 5.0);
  const Report z = secondOfSteps(from_zero, 1000.0, 2);
  EXPECT_NEAR(z.window, 1001.0, 1e-9);
}

}  // namespace
}  // namespace ros_layer
}  // namespace pdr_fusion

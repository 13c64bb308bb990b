// rostest (forward_axis_auto.test): forward_axis auto through attitude_node + step_node on a
// simulated walk whose sensor is turned 90 deg about the vertical (its forward axis is not the
// default +x), and the guard's WARN through the nodes. The walk: 5 s still, 30 m straight
// (long enough for the estimate, first known 10-19 s into the simulator's walks), a 6 s stop,
// 20 m on, 3 s still. The samples are corrected with the simulated error model (the paper's
// calibrated module, as test_fusion_on_simulation) and published with their stamps while the
// test drives /clock, so the diagnostics are timed in the walk's time base.
// Expectations, all from the simulator's truth: the forward axis is the body's x axis seen in the
// sensor frame (sensor pose against body pose), the steps are its footsteps, the stop is the
// longest pause between them.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <pdr_msgs/StepEvent.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pdr_fusion/forward_axis_estimator.h"
#include "pdr_sim/simulation.h"

namespace {

using diagnostic_msgs::DiagnosticStatus;

constexpr double kDeg = 180.0 / M_PI;
// Stated before the run. The estimate: within 5 deg of the truth (the simulator's own figures
// through the pipeline are 0.04-0.50 deg; 5 deg is the core tests' bound). Steps: within one
// step of the truth on each leg (so none lost or doubled at the switch of detectors at the stop).
constexpr double kAxisToleranceDeg = 5.0;
constexpr int kStepTolerancePerLeg = 1;
constexpr double kMinStepInterval = 0.25;  // steps/min_step_interval, the nodes' default
constexpr double kMaxStepInterval = 2.0;   // steps/max_step_interval, the nodes' default
constexpr double kDiagnosticPeriod = 0.5;  // as the launch file sets it

struct Report {
  double stamp;  // the DiagnosticArray's stamp: simulated time (/clock)
  DiagnosticStatus status;
};

std::string value(const DiagnosticStatus& s, const std::string& key) {
  for (const auto& kv : s.values) {
    if (kv.key == key) return kv.value;
  }
  return "";
}

// "(x, y, z), standard error ..." -> the axis; nullopt for "not yet known ...".
std::optional<Eigen::Vector3d> parseAxis(const std::string& v) {
  Eigen::Vector3d a;
  if (std::sscanf(v.c_str(), "(%lf, %lf, %lf)", &a.x(), &a.y(), &a.z()) != 3) return std::nullopt;
  return a;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDeg;
}

void setVector(geometry_msgs::Vector3& out, const Eigen::Vector3d& v) {
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
}

rosgraph_msgs::Clock clockAt(const ros::Time& t) {
  rosgraph_msgs::Clock c;
  c.clock = t;
  return c;
}

pdr_sim::Scenario walkWithAStop() {
  pdr_sim::Scenario sc;  // waist, 10 deg of forward tilt, the paper's sensor errors
  sc.name = "forward_axis_auto";
  sc.mounting.yaw = M_PI / 2.0;  // turned 90 deg about the vertical: forward is the sensor's -y
  sc.start = Eigen::Vector2d(0.0, 0.0);
  pdr_sim::Waypoint first, second;
  first.to = Eigen::Vector2d(30.0, 0.0);
  first.stop = 6.0;
  second.to = Eigen::Vector2d(50.0, 0.0);
  sc.route = {first, second};
  return sc;
}

class ForwardAxisAutoNodes : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = walkWithAStop();
    ASSERT_EQ(pdr_sim::validate(sc_), "");
    sim_ = pdr_sim::simulate(sc_, 3);
    ASSERT_FALSE(sim_.steps.empty());
    // Truth: the body's forward axis in the sensor frame, and the sensor's up at rest.
    const Eigen::Quaterniond body_in_sensor =
        sim_.sensor_truth.front().orientation.inverse() * sim_.body_truth.front().orientation;
    true_axis_ = body_in_sensor * Eigen::Vector3d::UnitX();
    up_ = sim_.sensor_truth.front().orientation.inverse() * Eigen::Vector3d::UnitZ();
    // The stop: the longest pause between two footsteps.
    std::size_t k = 0;
    for (std::size_t i = 1; i + 1 < sim_.steps.size(); ++i) {
      const double gap = sim_.steps[i + 1].t - sim_.steps[i + 1].duration - sim_.steps[i].t;
      const double best = sim_.steps[k + 1].t - sim_.steps[k + 1].duration - sim_.steps[k].t;
      if (gap > best) k = i;
    }
    const double t0 = sc_.start_time;
    stop_begin_ = t0 + sim_.steps[k].t;
    stop_end_ = t0 + sim_.steps[k + 1].t - sim_.steps[k + 1].duration;
    true_leg1_ = static_cast<int>(k) + 1;
    true_leg2_ = static_cast<int>(sim_.steps.size()) - true_leg1_;
    walk_begin_ = t0 + sim_.steps.front().t - sim_.steps.front().duration;
    ASSERT_GT(stop_end_ - stop_begin_, 5.0) << "the scenario's stop";
    std::printf("[ TRUTH ] forward axis (%.3f, %.3f, %.3f); %d + %d steps, stop %.1f-%.1f s\n",
                true_axis_.x(), true_axis_.y(), true_axis_.z(), true_leg1_, true_leg2_,
                stop_begin_ - t0, stop_end_ - t0);
  }

  void play() {
    ros::NodeHandle nh;
    auto clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    std::vector<ros::Publisher> pubs;
    for (const char* ns : {"/auto", "/fixed"})
      pubs.push_back(nh.advertise<sensor_msgs::Imu>(std::string(ns) + "/imu/data_raw", 5000));
    std::vector<ros::Subscriber> subs;
    for (const char* ns : {"auto", "fixed", "near"}) {
      subs.push_back(nh.subscribe<pdr_msgs::StepEvent>(
          std::string("/") + ns + "/pdr/step_events", 1000,
          [this, ns](const pdr_msgs::StepEvent::ConstPtr& m) { steps_[ns].push_back(*m); }));
    }
    auto diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 1000, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          for (const auto& st : m->status)
            reports_[st.name].push_back({m->header.stamp.toSec(), st});
        });
    // Every node connected: two attitude nodes on imu/data_raw, three step nodes publishing.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    const auto connected = [&] {
      for (const auto& p : pubs)
        if (p.getNumSubscribers() == 0) return false;
      for (const auto& s : subs)
        if (s.getNumPublishers() == 0) return false;
      return clock.getNumSubscribers() > 0;
    };
    while (!connected() && ros::WallTime::now() < deadline) {
      ros::WallDuration(0.1).sleep();
      ros::spinOnce();
    }
    ASSERT_TRUE(connected()) << "the nodes did not connect";

    for (const pdr_sim::ImuSample& s : sim_.samples) {
      const ros::Time stamp(sc_.start_time + s.t);
      clock.publish(clockAt(stamp));
      sensor_msgs::Imu m;
      m.header.stamp = stamp;
      m.header.frame_id = "imu_link";
      m.orientation_covariance[0] = -1.0;
      // The calibrated module's output: the simulated errors removed with the true model.
      setVector(m.linear_acceleration, sc_.sensor.accel.model.correct(s.accel));
      setVector(m.angular_velocity, sc_.sensor.gyro.model.correct(s.gyro));
      for (auto& p : pubs) p.publish(m);
      ros::WallDuration(0.0015).sleep();  // ~6x real time
      ros::spinOnce();
    }
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(3.0);
    while (ros::WallTime::now() < end) {
      ros::WallDuration(0.05).sleep();
      ros::spinOnce();
    }
  }

  // The reports of one node's task ("auto/step_node: steps").
  const std::vector<Report>& reportsOf(const std::string& name) {
    EXPECT_FALSE(reports_[name].empty()) << "no diagnostics from " << name;
    return reports_[name];
  }

  // The first report whose "forward axis from the walk" says the estimate is in use.
  const Report* firstLocked(const std::vector<Report>& r) {
    for (const Report& x : r) {
      if (contains(value(x.status, "forward axis from the walk"), "(in use: forward_axis auto)"))
        return &x;
    }
    return nullptr;
  }

  pdr_sim::Scenario sc_;
  pdr_sim::SimulationResult sim_;
  Eigen::Vector3d true_axis_, up_;
  double stop_begin_ = 0.0, stop_end_ = 0.0, walk_begin_ = 0.0;
  int true_leg1_ = 0, true_leg2_ = 0;
  std::map<std::string, std::vector<pdr_msgs::StepEvent>> steps_;
  std::map<std::string, std::vector<Report>> reports_;
};

TEST_F(ForwardAxisAutoNodes, LocksOnTheTurnedAxisSwitchesAtTheStopAndWarnsWhenConfiguredWrong) {
  play();
  if (HasFatalFailure()) return;

  // --- auto: both nodes lock, on the true axis, during the first leg.
  for (const std::string name : {"auto/attitude_node: attitude", "auto/step_node: steps"}) {
    const std::vector<Report>& r = reportsOf(name);
    if (r.empty()) continue;
    const Report* lock = firstLocked(r);
    ASSERT_NE(lock, nullptr) << name << " never reported the lock; last: "
                             << value(r.back().status, "forward axis from the walk");
    std::printf("[ FIGURE ] %s: locked (reported) %.1f s after the walk began: %s\n", name.c_str(),
                lock->stamp - walk_begin_,
                value(lock->status, "forward axis from the walk").c_str());
    EXPECT_LT(lock->stamp, stop_begin_ + kDiagnosticPeriod + 0.1) << name;
    // Reports before the lock say "not yet known"; from it on the estimate stays in use.
    for (const Report& x : r) {
      const std::string v = value(x.status, "forward axis from the walk");
      if (x.stamp < lock->stamp) {
        EXPECT_TRUE(contains(v, "not yet known")) << name << " at " << x.stamp << ": " << v;
      } else {
        EXPECT_TRUE(contains(v, "(in use: forward_axis auto)")) << name << ": " << v;
      }
    }
    const std::string final_axis = value(r.back().status, "forward axis from the walk");
    const auto axis = parseAxis(final_axis);
    ASSERT_TRUE(axis) << name << ": " << final_axis;
    const double err = angleDeg(axis->normalized(), true_axis_);
    std::printf("[ FIGURE ] %s: axis error %.2f deg\n", name.c_str(), err);
    EXPECT_LT(err, kAxisToleranceDeg) << name << ": " << final_axis;
    // The axis in use is the estimate: no WARN about the mounting.
    for (const Report& x : r) {
      EXPECT_FALSE(contains(x.status.message, "is the sensor mounted"))
          << name << ": " << x.status.message;
    }
    EXPECT_EQ(r.back().status.level, DiagnosticStatus::OK)
        << name << ": " << r.back().status.message;
  }

  // The detector: vertical acceleration until the rest after the lock, forward velocity from
  // that stop on (step_node's "method in use").
  {
    const std::vector<Report>& r = reportsOf("auto/step_node: steps");
    double first_forward = NAN;
    for (const Report& x : r) {
      const std::string m = value(x.status, "method in use");
      if (std::isnan(first_forward) && m == "forward_velocity") first_forward = x.stamp;
      if (std::isnan(first_forward)) {
        EXPECT_EQ(m, "vertical_acceleration") << "at " << x.stamp;
      } else {
        EXPECT_EQ(m, "forward_velocity") << "at " << x.stamp;
      }
    }
    ASSERT_FALSE(std::isnan(first_forward)) << "the forward-velocity detector never took over";
    std::printf("[ FIGURE ] detector switched (reported) %.1f s into the %.1f s stop\n",
                first_forward - stop_begin_, stop_end_ - stop_begin_);
    // At rest: no step for max_step_interval (2 s) after the detector's last step of the first
    // leg (a report is stamped at or after the switch), and before the walk goes on (reported
    // within a diagnostic period).
    double last_leg1 = NAN;
    for (const auto& e : steps_["auto"]) {
      if (e.header.stamp.toSec() < 0.5 * (stop_begin_ + stop_end_))
        last_leg1 = e.header.stamp.toSec();
    }
    ASSERT_FALSE(std::isnan(last_leg1));
    EXPECT_GE(first_forward, last_leg1 + kMaxStepInterval);
    EXPECT_LT(first_forward, stop_end_ + kDiagnosticPeriod + 0.1);
  }

  // The steps: each leg's count within one of the truth, indices consecutive, stamps increasing
  // (no duplicate, none lost at the switch); heading invalid before the lock, valid after it.
  {
    const std::vector<pdr_msgs::StepEvent>& s = steps_["auto"];
    ASSERT_FALSE(s.empty());
    const double boundary = 0.5 * (stop_begin_ + stop_end_);
    int leg1 = 0, leg2 = 0;
    bool seen_valid = false, valid_in_leg1 = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double t = s[i].header.stamp.toSec();
      (t < boundary ? leg1 : leg2)++;
      if (i > 0) {
        EXPECT_EQ(s[i].index, s[i - 1].index + 1) << "step " << i << " at " << t;
        EXPECT_GE(t - s[i - 1].header.stamp.toSec(), kMinStepInterval) << "step " << i;
      }
      if (s[i].heading_valid) {
        seen_valid = true;
        valid_in_leg1 = valid_in_leg1 || t < boundary;
      } else {
        EXPECT_FALSE(seen_valid) << "step " << i << ": heading invalid again after the lock";
      }
    }
    std::printf("[ FIGURE ] auto: steps %d + %d, truth %d + %d\n", leg1, leg2, true_leg1_,
                true_leg2_);
    EXPECT_NEAR(leg1, true_leg1_, kStepTolerancePerLeg);
    EXPECT_NEAR(leg2, true_leg2_, kStepTolerancePerLeg);
    EXPECT_TRUE(valid_in_leg1) << "locked only after the first leg: the switch is not exercised";
    EXPECT_TRUE(s.back().heading_valid);
  }

  // --- The guard through the nodes: the configured axis against the truth decides.
  // fixed: +x, 90 deg from the truth: WARN on both nodes once the estimate is known, naming the
  // angle. near: an axis ~10 deg from the truth: never WARN.
  ros::NodeHandle nh;
  std::vector<double> near_axis;
  ASSERT_TRUE(nh.getParam("/near/step_node/forward_axis", near_axis));
  ASSERT_EQ(near_axis.size(), 3u);
  const double tolerance_deg = 0.35 * kDeg;  // forward_axis_tolerance, the default
  const std::vector<std::pair<std::string, Eigen::Vector3d>> guarded = {
      {"fixed/attitude_node: attitude", Eigen::Vector3d::UnitX()},
      {"fixed/step_node: steps", Eigen::Vector3d::UnitX()},
      {"near/step_node: steps", Eigen::Vector3d(near_axis[0], near_axis[1], near_axis[2])}};
  for (const auto& [name, configured] : guarded) {
    const double expected = pdr_fusion::horizontalAngle(configured, true_axis_, up_) * kDeg;
    const bool should_warn = expected > tolerance_deg + kAxisToleranceDeg;
    ASSERT_TRUE(should_warn || expected < tolerance_deg - kAxisToleranceDeg)
        << name << ": the configured axis is too close to the tolerance for a clear case";
    const std::vector<Report>& r = reportsOf(name);
    if (r.empty()) continue;
    bool known = false, warned = false;
    for (const Report& x : r) {
      const bool now_known = !contains(value(x.status, "forward axis from the walk"), "not yet");
      const bool warn = x.status.level == DiagnosticStatus::WARN &&
                        contains(x.status.message, "is the sensor mounted as configured?");
      // Never before the estimate is known.
      if (!now_known) {
        EXPECT_FALSE(warn) << name << " at " << x.stamp << ": " << x.status.message;
      }
      known = known || now_known;
      if (!warn) continue;
      warned = true;
      double angle = NAN;
      const std::size_t at = x.status.message.find(" is ");
      ASSERT_NE(at, std::string::npos) << x.status.message;
      std::sscanf(x.status.message.c_str() + at, " is %lf deg", &angle);
      EXPECT_NEAR(angle, expected, kAxisToleranceDeg) << name << ": " << x.status.message;
    }
    std::printf("[ FIGURE ] %s: configured %.1f deg from the truth, %s; last: \"%s\"\n",
                name.c_str(), expected, warned ? "warned" : "not warned",
                r.back().status.message.c_str());
    EXPECT_TRUE(known) << name << ": the estimate never known";
    EXPECT_EQ(warned, should_warn) << name;
    if (should_warn) {
      EXPECT_EQ(r.back().status.level, DiagnosticStatus::WARN) << name;
    } else {
      EXPECT_EQ(r.back().status.level, DiagnosticStatus::OK)
          << name << ": " << r.back().status.message;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_forward_axis_auto_nodes");
  return RUN_ALL_TESTS();
}

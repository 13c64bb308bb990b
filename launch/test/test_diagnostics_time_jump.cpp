// rostest: with use_sim_time, each node's diagnostics when the clock goes back (a bag that
// loops). diagnostic_updater::Updater::update() waits for ros::Time::now() to pass the time it
// planned for its next publication; after a jump back that lies a whole pass ahead. The test
// plays the clock (and still IMU samples at 100 Hz for the sample-driven nodes) for 4 s from
// t = 1000 s, then again from t = 100 s, and expects every node's diagnostics stamped in the
// second pass.
// The rate tasks (diagnostic_updater's FrequencyStatus, a window over the last 10 publications)
// of attitude_node (imu/data) and step_node (pdr/step_events) are checked against the messages
// the test itself received on those topics: each report of the second pass has a window inside
// the second pass holding as many messages as the test saw in it (a still IMU: imu/data from the
// new pass's initialisation on, no steps). A window reaching back into the first pass would have
// a negative duration and a negative rate ("Frequency too low"). The first pass's reports are
// checked in the same way: a window from the nodes' construction (sim time 0) would span 1000 s.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <pdr_msgs/StepEvent.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace {

const char* const kNodes[] = {"attitude_node", "step_node", "step_length_node", "dead_reckoning",
                              "particle_filter"};

struct RateReport {
  double stamp = 0.0;   // [s] of the diagnostics
  int level = 0;        // DiagnosticStatus level
  double window = 0.0;  // [s] "Duration of window (s)"
  int events = 0;       // "Events in window"
};

// The rate tasks: diagnostic status name -> the topic the test counts.
const std::map<std::string, std::string> kRateTasks = {
    {"attitude_node: /imu/data topic status", "imu/data"},
    {"step_node: pdr/step_events topic status", "pdr/step_events"}};

class DiagnosticsTimeJump : public ::testing::Test {
 protected:
  void SetUp() override {
    diag_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex_);
          for (const auto& s : m->status) {
            for (const char* node : kNodes) {
              if (s.name.rfind(std::string(node) + ":", 0) == 0) latest_[node] = m->header.stamp;
            }
            if (kRateTasks.count(s.name)) {
              RateReport r;
              r.stamp = m->header.stamp.toSec();
              r.level = s.level;
              for (const auto& kv : s.values) {
                if (kv.key == "Duration of window (s)") r.window = std::atof(kv.value.c_str());
                if (kv.key == "Events in window") r.events = std::atoi(kv.value.c_str());
              }
              reports_[s.name].push_back(r);
            }
          }
        });
    imu_out_sub_ = nh_.subscribe<sensor_msgs::Imu>(
        "imu/data", 2000, [this](const sensor_msgs::Imu::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex_);
          received_["imu/data"].push_back(m->header.stamp.toSec());
        });
    step_sub_ = nh_.subscribe<pdr_msgs::StepEvent>(
        "pdr/step_events", 100, [this](const pdr_msgs::StepEvent::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex_);
          received_["pdr/step_events"].push_back(m->header.stamp.toSec());
        });
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu/data_raw", 200);
    spinner_.start();
  }

  // Plays `seconds` of sim time from `start` at about real time: the clock and a still IMU
  // sample every 10 ms.
  void play(double start, double seconds) {
    for (int k = 0; k * 0.01 < seconds; ++k) {
      const ros::Time t(start + 0.01 * k);
      rosgraph_msgs::Clock c;
      c.clock = t;
      clock_pub_.publish(c);
      sensor_msgs::Imu imu;
      imu.header.stamp = t;
      imu.header.frame_id = "imu_link";
      imu.linear_acceleration.z = 9.80665;
      imu.orientation_covariance[0] = -1.0;
      imu_pub_.publish(imu);
      ros::WallDuration(0.01).sleep();
    }
  }

  // The stamp of each node's newest diagnostics (zero: none yet).
  ros::Time latest(const std::string& node) {
    std::lock_guard<std::mutex> l(mutex_);
    return latest_[node];
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  // The rate reports of the pass that began at `pass_start` (stamped up to `pass_end`), against
  // the messages seen: the windows lie inside the pass. For the first pass, the nodes were
  // constructed at t = 0 (no /clock yet): a window from construction would span 1000 s.
  void checkRateReports(double pass_start, double pass_end) {
    std::lock_guard<std::mutex> l(mutex_);
    for (const auto& task : kRateTasks) {
      const std::vector<double>& got = received_[task.second];
      std::size_t after = 0;
      for (const RateReport& r : reports_[task.first]) {
        if (r.stamp < pass_start || r.stamp > pass_end) continue;  // the other pass
        ++after;
        // Messages stamped inside the report's window (the node's clock and the samples' stamps
        // are the same numbers here, give or take a sample in flight).
        const auto in_window = std::count_if(got.begin(), got.end(), [&](double t) {
          return t > r.stamp - r.window && t <= r.stamp;
        });
        std::printf(
            "[ FIGURE ] %s, report at %.2f s: window %.2f s, %d events (%.1f Hz), level %d; "
            "%s in it: %ld\n",
            task.first.c_str(), r.stamp, r.window, r.events,
            r.window != 0.0 ? r.events / r.window : 0.0, r.level, task.second.c_str(),
            static_cast<long>(in_window));
        EXPECT_GT(r.window, 0.0) << task.first << ", report at " << r.stamp << " s";
        EXPECT_GE(r.stamp - r.window, pass_start - 0.05)
            << task.first << ", report at " << r.stamp
            << " s: its window reaches before the pass began";
        EXPECT_NEAR(r.events, in_window, 3) << task.first << ", report at " << r.stamp << " s";
        // The IMU lies still: standing is no fault of step_node's (no "No events recorded").
        if (task.second == "pdr/step_events") {
          EXPECT_EQ(r.level, diagnostic_msgs::DiagnosticStatus::OK)
              << task.first << ", report at " << r.stamp << " s";
        }
      }
      EXPECT_GE(after, 4u) << task.first << ": too few rate reports in the pass from " << pass_start
                           << " s";
    }
  }

  ros::Subscriber diag_sub_, imu_out_sub_, step_sub_;
  ros::Publisher clock_pub_, imu_pub_;
  std::mutex mutex_;
  std::map<std::string, ros::Time> latest_;
  std::map<std::string, std::vector<RateReport>> reports_;  // by status name
  std::map<std::string, std::vector<double>> received_;     // [s] stamps by topic
};

TEST_F(DiagnosticsTimeJump, EveryNodeGoesOnPublishingAfterTheClockWentBack) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(30.0);
  // Both directions connected before the clock starts: the nodes hear /clock and the samples,
  // and the test hears what they publish from the first message on (a subscription connected
  // late on a loaded machine would miss messages the nodes' rate windows count).
  const auto connected = [this] {
    return clock_pub_.getNumSubscribers() >= 5 && imu_pub_.getNumSubscribers() >= 1 &&
           diag_sub_.getNumPublishers() >= 5 && imu_out_sub_.getNumPublishers() >= 1 &&
           step_sub_.getNumPublishers() >= 1;
  };
  while (ros::WallTime::now() < until && !connected()) ros::WallDuration(0.1).sleep();
  ASSERT_TRUE(connected()) << "the nodes did not come up: /clock has "
                           << clock_pub_.getNumSubscribers() << " of 5 subscribers, /diagnostics "
                           << diag_sub_.getNumPublishers() << " of 5 publishers";
  // Messages still in flight when a pass ends (the clock stands still meanwhile).
  const auto settle = [] { ros::WallDuration(1.0).sleep(); };
  play(1000.0, 4.0);
  settle();
  for (const char* node : kNodes) {
    EXPECT_GE(latest(node).toSec(), 1000.0) << node << ": no diagnostics in the first pass";
  }
  play(100.0, 4.0);
  settle();
  for (const char* node : kNodes) {
    const double t = latest(node).toSec();
    EXPECT_TRUE(t >= 100.0 && t < 105.0)
        << node << ": newest diagnostics stamped " << t << " s, none after the clock went back";
  }
  checkRateReports(1000.0, 1005.0);
  checkRateReports(100.0, 105.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_diagnostics_time_jump");
  return RUN_ALL_TESTS();
}

// rostest: publishes StepEvents to step_length_node and checks the Steps and diagnostics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <pdr_msgs/Step.h>
#include <pdr_msgs/StepEvent.h>
#include <ros/ros.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

std::string g_model = "fuzzy";

class StepLengthNode : public ::testing::Test {
 protected:
  void SetUp() override {
    pub_ = nh_.advertise<pdr_msgs::StepEvent>("pdr/step_events", 10);
    sub_ = nh_.subscribe("pdr/steps", 10, &StepLengthNode::onStep, this);
    diag_ = nh_.subscribe("/diagnostics", 10, &StepLengthNode::onDiagnostics, this);
    ASSERT_TRUE(waitFor([this] {
      return pub_.getNumSubscribers() > 0 && sub_.getNumPublishers() > 0;
    })) << "step_length_node did not connect";
  }

  template <class Pred>
  bool waitFor(Pred done, double seconds = 10.0) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (done()) return true;
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  void onStep(const pdr_msgs::Step::ConstPtr& s) { steps_.push_back(*s); }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
    for (const auto& st : a->status) {
      if (st.name.find("step length") == std::string::npos) continue;
      for (const auto& kv : st.values) last_diag_[kv.key] = kv.value;
      diag_level_ = st.level;
    }
  }

  static pdr_msgs::StepEvent event(uint32_t index, double f, double s, double p2p) {
    pdr_msgs::StepEvent e;
    e.header.stamp = ros::Time(100.0 + index * 0.5);
    e.header.frame_id = "imu_link";
    e.index = index;
    e.frequency = f;
    e.period = 1.0 / f;
    e.strength = s;
    e.vertical_p2p = p2p;
    e.heading = 0.3;
    e.heading_valid = true;
    return e;
  }

  ros::NodeHandle nh_;
  ros::Publisher pub_;
  ros::Subscriber sub_, diag_;
  std::vector<pdr_msgs::Step> steps_;
  std::map<std::string, std::string> last_diag_;
  int diag_level_ = -1;
};

TEST_F(StepLengthNode, EstimatesStepsAndCountsBadOnes) {
  // Launched with walker_height 1.87 = 1.1 x the default base's 1.70 m: the base's inputs are
  // rescaled by dynamic similarity (frequency / sqrt(1.1), strength x sqrt(1.1)); these events sit
  // on the rescaled term centres, where a single cell fires.
  const double r = std::sqrt(1.1);
  pub_.publish(event(0, 1.9 / r, 1.05 * r, 16.0));  // NORMAL x MEDIUM
  pub_.publish(event(1, 1.9 / r, 9.0, 16.0));       // strength outside the fuzzy universe: clamped
  pub_.publish(event(2, NAN, 0.9, 16.0));           // invalid: no Step
  pub_.publish(event(3, 2.2 / r, 1.4 * r, 81.0));   // FAST x RATHER_STRONG
  ASSERT_TRUE(waitFor([this] { return steps_.size() >= 3; })) << steps_.size() << " steps";
  ASSERT_TRUE(waitFor([this] { return last_diag_["steps"] == "4"; })) << last_diag_["steps"];
  EXPECT_EQ(steps_.size(), 3u);
  EXPECT_EQ(steps_[0].event.index, 0u);
  EXPECT_EQ(steps_[1].event.index, 1u);
  EXPECT_EQ(steps_[2].event.index, 3u);
  EXPECT_EQ(steps_[0].event.header.frame_id, "imu_link");
  EXPECT_DOUBLE_EQ(steps_[0].event.heading, 0.3);
  if (g_model == "fuzzy") {
    // NORMAL x MEDIUM -> L0550 (0.55 m) x 1.1; FAST x RATHER_STRONG -> L0600 (0.60 m) x 1.1.
    EXPECT_NEAR(steps_[0].length, 0.605, 1e-9);
    EXPECT_NEAR(steps_[0].length_variance, 0.055 * 0.055, 1e-12);
    EXPECT_NEAR(steps_[2].length, 0.66, 1e-9);
    // Clamped to strength 5 sqrt(1.1) m/s: NORMAL x EXTREME -> L0950 (0.95 m) x 1.1.
    EXPECT_NEAR(steps_[1].length, 1.045, 1e-9);
    EXPECT_EQ(last_diag_["out_of_universe"], "1");
  } else {
    // Weinberg with the default K = 0.4718: 0.4718 * 16^(1/4) and 0.4718 * 81^(1/4).
    EXPECT_NEAR(steps_[0].length, 0.9436, 1e-9);
    EXPECT_NEAR(steps_[2].length, 1.4154, 1e-9);
    EXPECT_NEAR(steps_[0].length_variance, 0.0025, 1e-12);
  }
  EXPECT_EQ(last_diag_["invalid_inputs"], "1");
  EXPECT_EQ(last_diag_["no_rule_fired"], "0");
  EXPECT_EQ(last_diag_["published"], "3");
  EXPECT_EQ(last_diag_["model"], g_model);
  EXPECT_EQ(diag_level_, 1);  // WARN: a step was dropped
}

// Invalid parameters stop the node with a message naming the parameter, value and range.
TEST(StepLengthNodeParameters, InvalidParametersStopTheNode) {
  // Run in the fuzzy variant only (the weinberg launch filters it out).
  int run_count = 0;
  // A fresh node name per run: private parameters given as _x:=v stay on the server.
  auto run = [&run_count](const std::string& args, std::string* out) {
    const std::string cmd = std::string(STEP_LENGTH_NODE) + " __name:=bad_step_length_" +
                            std::to_string(run_count++) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[512];
    out->clear();
    while (fgets(buf, sizeof buf, p)) *out += buf;
    const int status = pclose(p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  std::string out;
  EXPECT_EQ(run("_walker_height:=4.0", &out), 1);
  EXPECT_NE(out.find("parameter ~walker_height [m] = 4"), std::string::npos) << out;
  EXPECT_NE(out.find("= 4 is outside [0.5, 2.5]"), std::string::npos) << out;
  // A value of the wrong type is an error too, not the default (roscpp's NodeHandle::param).
  EXPECT_EQ(run("_walker_height:=tall", &out), 1);
  EXPECT_NE(out.find("walker_height has the wrong type"), std::string::npos) << out;
  EXPECT_EQ(run("_diagnostic_period:=0", &out), 1);
  EXPECT_NE(out.find("diagnostic_period = 0 is outside (0, 60]"), std::string::npos) << out;
  EXPECT_EQ(run("_diagnostic_period:=often", &out), 1);
  EXPECT_NE(out.find("diagnostic_period has the wrong type"), std::string::npos) << out;
  EXPECT_EQ(run("_model:=linear", &out), 1);
  EXPECT_NE(out.find("parameter ~model = 'linear' is not one of"), std::string::npos) << out;
  EXPECT_EQ(run("_rule_base:=/nonexistent.yaml", &out), 1);
  EXPECT_NE(out.find("parameter ~rule_base: /nonexistent.yaml: cannot open"), std::string::npos)
      << out;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--model=", 0) == 0) g_model = a.substr(8);
  }
  ros::init(argc, argv, "test_step_length_node");
  return RUN_ALL_TESTS();
}

// The nodelet and node variants of the pipeline give identical outputs: nodelet_equivalence.test
// runs pipeline.launch twice, as separate processes in namespace /node and as nodelets in one
// manager in /nodelet (driver off in both), and this test streams one simulated bag (made by
// pdr_simulate: 40 s of the loop walk) into both imu/data_raw topics with flow control (nothing
// dropped), then compares every pdr/steps message and the final pdr/pose field by field. The
// same classes on the same inputs in the same order must agree bit for bit; and so that two
// empty outputs cannot pass, both must have detected about the simulator's true step count.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace {

// What one variant of the pipeline put out.
struct Variant {
  explicit Variant(const std::string& ns) : ns(ns) {}
  std::string ns;
  std::mutex mutex;
  std::vector<pdr_msgs::Step> steps;
  geometry_msgs::PoseWithCovarianceStamped last_pose;
  std::atomic<int> poses{0};
  std::atomic<double> last_imu_stamp{-1.0};  // of imu/data: how far attitude has got
  ros::Publisher imu_pub, mag_pub;
  ros::Subscriber step_sub, pose_sub, imu_sub;

  void connect(ros::NodeHandle& nh) {
    imu_pub = nh.advertise<sensor_msgs::Imu>(ns + "/imu/data_raw", 1000);
    mag_pub = nh.advertise<sensor_msgs::MagneticField>(ns + "/imu/mag", 1000);
    step_sub = nh.subscribe<pdr_msgs::Step>(ns + "/pdr/steps", 1000,
                                            [this](const pdr_msgs::Step::ConstPtr& m) {
                                              std::lock_guard<std::mutex> lock(mutex);
                                              steps.push_back(*m);
                                            });
    pose_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
        ns + "/pdr/pose", 100, [this](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          last_pose = *m;
          ++poses;
        });
    imu_sub = nh.subscribe<sensor_msgs::Imu>(
        ns + "/imu/data", 1000,
        [this](const sensor_msgs::Imu::ConstPtr& m) { last_imu_stamp = m->header.stamp.toSec(); });
  }
  std::size_t stepCount() {
    std::lock_guard<std::mutex> lock(mutex);
    return steps.size();
  }
};

bool waitFor(const std::function<bool()>& done, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (done()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return done();
}

TEST(NodeletEquivalence, SameStepsAndFinalPoseAsSeparateNodes) {
  const std::string bag_path = "/tmp/pdr_nodelet_equivalence_" + std::to_string(getpid()) + ".bag";
  const std::string cmd = std::string(PDR_SIMULATE_EXE) +
                          " --scenario loop --duration 40 --seed 5 --out " + bag_path +
                          " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Variant node("/node"), nodelet("/nodelet");
  node.connect(nh);
  nodelet.connect(nh);
  Variant* both[] = {&node, &nodelet};

  // Ready: each particle filter has its map and initial pose (it publishes it, latched) and
  // each attitude listens.
  for (Variant* v : both) {
    ASSERT_TRUE(waitFor([v] { return v->poses > 0 && v->imu_pub.getNumSubscribers() > 0; }, 90.0))
        << v->ns << ": pipeline not ready (no initial pdr/pose or nobody on imu/data_raw)";
  }
  const int initial_poses[2] = {node.poses.load(), nodelet.poses.load()};

  rosbag::Bag bag;
  bag.open(bag_path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery({"imu/data_raw", "imu/mag", "truth/steps"}));
  std::size_t samples = 0, true_steps = 0;
  double last_stamp = 0.0;
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() == "truth/steps") {
      ++true_steps;
    } else if (const auto mag = m.instantiate<sensor_msgs::MagneticField>()) {
      for (Variant* v : both) v->mag_pub.publish(mag);
    } else if (const auto imu = m.instantiate<sensor_msgs::Imu>()) {
      last_stamp = imu->header.stamp.toSec();
      for (Variant* v : both) v->imu_pub.publish(imu);
      ++samples;
      // Flow control: never more than 0.5 s of samples ahead of either attitude (once it
      // publishes: it stays silent until its tilt is initialised), at most 500 samples/s.
      for (Variant* v : both) {
        ASSERT_TRUE(waitFor(
            [v, last_stamp] {
              return v->last_imu_stamp < 0.0 || last_stamp - v->last_imu_stamp <= 0.5;
            },
            20.0))
            << v->ns << " stopped consuming imu/data_raw";
      }
      ros::WallDuration(0.002).sleep();
    }
  }
  bag.close();
  std::remove(bag_path.c_str());
  ASSERT_GT(samples, 3000u);

  // Drained: both attitudes reached the last sample, and the steps stopped coming.
  for (Variant* v : both) {
    ASSERT_TRUE(waitFor([v, last_stamp] { return v->last_imu_stamp >= last_stamp; }, 30.0))
        << v->ns << " never processed the last sample";
  }
  std::size_t previous[2] = {0, 0};
  ASSERT_TRUE(waitFor(
      [&] {
        const std::size_t now[2] = {node.stepCount(), nodelet.stepCount()};
        const bool stable = now[0] == previous[0] && now[1] == previous[1];
        previous[0] = now[0];
        previous[1] = now[1];
        ros::WallDuration(1.0).sleep();
        return stable && now[0] == now[1];
      },
      30.0))
      << "step counts differ: " << node.stepCount() << " (node) vs " << nodelet.stepCount()
      << " (nodelet)";

  std::lock_guard<std::mutex> l1(node.mutex), l2(nodelet.mutex);
  std::printf(
      "[ FIGURE ] nodelet equivalence (40 s of the loop, seed 5): %zu steps each (%zu true)\n",
      node.steps.size(), true_steps);
  EXPECT_NEAR(static_cast<double>(node.steps.size()), static_cast<double>(true_steps), 5.0);
  ASSERT_EQ(node.steps.size(), nodelet.steps.size());
  for (std::size_t k = 0; k < node.steps.size(); ++k) {
    const pdr_msgs::Step& a = node.steps[k];
    const pdr_msgs::Step& b = nodelet.steps[k];
    SCOPED_TRACE("step " + std::to_string(k));
    EXPECT_EQ(a.event.header.stamp, b.event.header.stamp);
    EXPECT_EQ(a.event.index, b.event.index);
    EXPECT_EQ(a.event.period, b.event.period);
    EXPECT_EQ(a.event.frequency, b.event.frequency);
    EXPECT_EQ(a.event.strength, b.event.strength);
    EXPECT_EQ(a.event.vertical_p2p, b.event.vertical_p2p);
    EXPECT_EQ(a.event.heading, b.event.heading);
    EXPECT_EQ(a.event.heading_variance, b.event.heading_variance);
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.length_variance, b.length_variance);
  }
  // One pose per step after the initial one(s), the last ones equal.
  EXPECT_EQ(node.poses - initial_poses[0], static_cast<int>(node.steps.size()));
  EXPECT_EQ(nodelet.poses - initial_poses[1], static_cast<int>(nodelet.steps.size()));
  const auto& pa = node.last_pose.pose;
  const auto& pb = nodelet.last_pose.pose;
  std::printf("[ FIGURE ] nodelet equivalence: final pose (%.3f, %.3f) m in both\n",
              pa.pose.position.x, pa.pose.position.y);
  EXPECT_EQ(node.last_pose.header.stamp, nodelet.last_pose.header.stamp);
  EXPECT_EQ(pa.pose.position.x, pb.pose.position.x);
  EXPECT_EQ(pa.pose.position.y, pb.pose.position.y);
  EXPECT_EQ(pa.pose.orientation.z, pb.pose.orientation.z);
  EXPECT_EQ(pa.pose.orientation.w, pb.pose.orientation.w);
  for (std::size_t i = 0; i < pa.covariance.size(); ++i) {
    EXPECT_EQ(pa.covariance[i], pb.covariance[i]) << "covariance " << i;
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_nodelet_equivalence");
  return RUN_ALL_TESTS();
}

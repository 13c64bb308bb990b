// rostest: attitude_node applies ~calibration_file to every sample and publishes it latched.
// The test distorts true samples with the model written here by hand (the same numbers as
// data/attitude_calibration.yaml), so only a node that applies the file gives them back.
#include <gtest/gtest.h>
#include <pdr_msgs/ImuCalibration.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "pdr_fusion/sensor_error_model.h"

namespace {

constexpr double kG = 9.80665;
constexpr double kRate = 0.5;  // [rad/s] about body z in the second phase
constexpr double kRoll = 10.0 * M_PI / 180.0, kPitch = -5.0 * M_PI / 180.0;

pdr_fusion::SensorErrorModel accelModel() {
  pdr_fusion::SensorErrorModel m;
  m.scale = {1000.0, 1020.0, 980.0};
  m.bias = {50.0, -30.0, 20.0};
  m.nonorthogonality = {0.010, -0.020, 0.015};
  return m;
}
pdr_fusion::SensorErrorModel gyroModel() {
  pdr_fusion::SensorErrorModel m;
  m.scale = {57.3, 58.0, 56.5};
  m.bias = {0.5, -0.3, 0.2};
  m.nonorthogonality = {0.005, 0.010, -0.008};
  return m;
}
const Eigen::Vector3d kFrameRotation(0.010, -0.020, 0.030);

struct TrueSample {
  double t;
  Eigen::Vector3d accel, gyro;  // SI, accelerometer (body) frame
};

// 3 s still at roll 10 deg, pitch -5 deg, then 3 s turning about body z at kRate.
std::vector<TrueSample> truth() {
  const Eigen::Matrix3d r0 = (Eigen::AngleAxisd(kPitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(kRoll, Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
  const Eigen::Vector3d g_body0 = r0.transpose() * Eigen::Vector3d(0, 0, kG);
  std::vector<TrueSample> out;
  for (int i = 0; i < 600; ++i) {
    const double t = 0.01 * i;
    const double turned = t < 3.0 ? 0.0 : kRate * (t - 3.0);
    const Eigen::Vector3d w = t < 3.0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0, 0, kRate);
    out.push_back({t, Eigen::AngleAxisd(-turned, Eigen::Vector3d::UnitZ()) * g_body0, w});
  }
  return out;
}

void expectArray(const boost::array<double, 3>& got, const Eigen::Vector3d& want,
                 const char* field) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << field << "[" << k << "]";
}

TEST(AttitudeCalibration, AppliesTheFileAndPublishesIt) {
  ros::NodeHandle nh;
  std::vector<sensor_msgs::Imu> out;
  std::vector<pdr_msgs::ImuCalibration> calib;
  auto s1 = nh.subscribe<sensor_msgs::Imu>(
      "imu/data", 1000, [&](const sensor_msgs::Imu::ConstPtr& m) { out.push_back(*m); });
  auto s2 = nh.subscribe<pdr_msgs::ImuCalibration>(
      "imu/calibration", 5,
      [&](const pdr_msgs::ImuCalibration::ConstPtr& m) { calib.push_back(*m); });
  ros::Publisher pub = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 1000);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while ((pub.getNumSubscribers() == 0 || calib.empty()) && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
    ros::spinOnce();
  }
  ASSERT_GT(pub.getNumSubscribers(), 0u);
  ASSERT_EQ(calib.size(), 1u) << "imu/calibration is not latched";
  const pdr_msgs::ImuCalibration& c = calib.front();
  EXPECT_NE(c.source.find("attitude_calibration.yaml"), std::string::npos) << c.source;
  expectArray(c.accel_scale, accelModel().scale, "accel_scale");
  expectArray(c.accel_bias, accelModel().bias, "accel_bias");
  expectArray(c.accel_nonorthogonality, accelModel().nonorthogonality, "accel_nonorthogonality");
  expectArray(c.gyro_scale, gyroModel().scale, "gyro_scale");
  expectArray(c.gyro_bias, gyroModel().bias, "gyro_bias");
  expectArray(c.gyro_nonorthogonality, gyroModel().nonorthogonality, "gyro_nonorthogonality");
  expectArray(c.gyro_frame_rotation, kFrameRotation, "gyro_frame_rotation");

  // The gyro chip is rotated by C against the accelerometer: it measures C w.
  const Eigen::Matrix3d chip =
      Eigen::AngleAxisd(kFrameRotation.norm(), kFrameRotation.normalized()).toRotationMatrix();
  const std::vector<TrueSample> samples = truth();
  const double t0 = 500.0;
  for (const TrueSample& x : samples) {
    const Eigen::Vector3d ya = accelModel().distort(x.accel);
    const Eigen::Vector3d yg = gyroModel().distort(chip * x.gyro);
    sensor_msgs::Imu m;
    m.header.stamp = ros::Time(t0 + x.t);
    m.header.frame_id = "imu_link";
    m.orientation_covariance[0] = -1.0;
    m.linear_acceleration.x = ya.x();
    m.linear_acceleration.y = ya.y();
    m.linear_acceleration.z = ya.z();
    m.angular_velocity.x = yg.x();
    m.angular_velocity.y = yg.y();
    m.angular_velocity.z = yg.z();
    pub.publish(m);
    ros::WallDuration(0.002).sleep();
    ros::spinOnce();
  }
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(3.0);
  while (out.size() < samples.size() - 60 && ros::WallTime::now() < end) {
    ros::WallDuration(0.05).sleep();
    ros::spinOnce();
  }
  ASSERT_GT(out.size(), samples.size() * 8 / 10);

  double max_accel_err = 0.0, max_tilt_err = 0.0, max_rate_err = 0.0;
  int still_checked = 0, turning_checked = 0;
  for (const sensor_msgs::Imu& m : out) {
    const double t = m.header.stamp.toSec() - t0;
    const int i = static_cast<int>(std::lround(t / 0.01));
    ASSERT_GE(i, 0);
    ASSERT_LT(i, static_cast<int>(samples.size()));
    const TrueSample& x = samples[i];
    const Eigen::Vector3d a(m.linear_acceleration.x, m.linear_acceleration.y,
                            m.linear_acceleration.z);
    max_accel_err = std::max(max_accel_err, (a - x.accel).norm());
    if (t > 1.0 && t < 3.0) {
      // Roll and pitch of the body in ENU from the orientation quaternion (body -> world).
      const Eigen::Quaterniond q(m.orientation.w, m.orientation.x, m.orientation.y,
                                 m.orientation.z);
      const Eigen::Vector3d up_in_body = q.conjugate() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d want = x.accel.normalized();
      max_tilt_err = std::max(max_tilt_err, std::acos(std::min(1.0, up_in_body.dot(want))));
      ++still_checked;
    }
    if (t > 3.5) {
      const Eigen::Vector3d w(m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z);
      max_rate_err = std::max(max_rate_err, (w - x.gyro).norm());
      ++turning_checked;
    }
  }
  EXPECT_GT(still_checked, 100);
  EXPECT_GT(turning_checked, 150);
  // Exact arithmetic on both sides: only rounding remains.
  EXPECT_LT(max_accel_err, 1e-9);
  // The calibrated accelerometer gives the true tilt; uncalibrated counts would not be near it.
  EXPECT_LT(max_tilt_err * 180.0 / M_PI, 0.05);
  // Calibrated rate in the accelerometer's frame; the bias learnt while still is zero here, so
  // the node's bias correction must not move it either.
  EXPECT_LT(max_rate_err, 1e-3);
  std::printf(
      "[ FIGURE ] attitude_node with calibration_file: accel error %.2e m/s^2, tilt %.4f "
      "deg, rate error %.2e rad/s over %zu samples\n",
      max_accel_err, max_tilt_err * 180.0 / M_PI, max_rate_err, out.size());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_attitude_calibration");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}

#include "pdr_sim/ros/bag_writer.h"

#include <geometry_msgs/PoseStamped.h>
#include <pdr_msgs/Step.h>
#include <rosbag/bag.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <stdexcept>

#include "pdr_sim/truth_csv.h"

namespace pdr_sim {
namespace {

void setVector(geometry_msgs::Vector3& out, const Eigen::Vector3d& v) {
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
}

void setDiagonal(boost::array<double, 9>& cov, double variance) {
  cov.fill(0.0);
  cov[0] = cov[4] = cov[8] = variance;
}

}  // namespace

void writeSimulationBag(const std::string& path, const SimulationResult& sim,
                        const BagTopics& topics) {
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": cannot write the bag: " + e.what());
  }
  const Scenario& sc = sim.scenario;
  const ros::Time t0(sc.start_time);

  std_msgs::String model;
  model.data = sensorParamsYaml(sc.sensor);
  bag.write(topics.truth_sensor, t0, model);

  sensor_msgs::Imu imu;
  imu.header.frame_id = topics.imu_frame;
  imu.orientation_covariance[0] = -1.0;  // REP-145: no orientation in data_raw
  const double accel_sd = std::max(sc.sensor.accel.noise_sd, 1e-6);
  const double gyro_sd = std::max(sc.sensor.gyro.noise_sd, 1e-6);
  setDiagonal(imu.linear_acceleration_covariance, accel_sd * accel_sd);
  setDiagonal(imu.angular_velocity_covariance, gyro_sd * gyro_sd);
  sensor_msgs::MagneticField mag;
  mag.header.frame_id = topics.imu_frame;
  const double mag_sd = std::max(sc.sensor.mag_noise_sd, 1e-9);
  setDiagonal(mag.magnetic_field_covariance, mag_sd * mag_sd);
  geometry_msgs::PoseStamped pose;
  pose.header.frame_id = topics.map_frame;
  sensor_msgs::FluidPressure pressure;
  pressure.header.frame_id = topics.imu_frame;  // the barometer sits on the module
  pressure.variance = sc.sensor.barometer.noise_sd * sc.sensor.barometer.noise_sd;

  size_t next_step = 0, next_pressure = 0;
  for (size_t i = 0; i < sim.samples.size(); ++i) {
    const ImuSample& s = sim.samples[i];
    const ros::Time stamp(sc.start_time + s.t);
    imu.header.stamp = stamp;
    imu.header.seq = static_cast<uint32_t>(i);
    setVector(imu.linear_acceleration, s.accel);
    setVector(imu.angular_velocity, s.gyro);
    bag.write(topics.imu, stamp, imu);
    if (sc.sensor.magnetometer) {
      mag.header.stamp = stamp;
      setVector(mag.magnetic_field, s.mag);
      bag.write(topics.mag, stamp, mag);
    }
    const Pose& body = sim.body_truth[i];
    pose.header.stamp = stamp;
    pose.pose.position.x = body.position.x();
    pose.pose.position.y = body.position.y();
    pose.pose.position.z = body.position.z();
    pose.pose.orientation.w = body.orientation.w();
    pose.pose.orientation.x = body.orientation.x();
    pose.pose.orientation.y = body.orientation.y();
    pose.pose.orientation.z = body.orientation.z();
    bag.write(topics.truth_pose, stamp, pose);
    // Pressures in time order with the IMU samples: those up to this sample (all after the last).
    const bool last = i + 1 == sim.samples.size();
    while (next_pressure < sim.pressures.size() &&
           (last || sim.pressures[next_pressure].t <= s.t + 1e-9)) {
      const PressureSample& ps = sim.pressures[next_pressure];
      pressure.header.stamp = ros::Time(sc.start_time + ps.t);
      pressure.header.seq = static_cast<uint32_t>(next_pressure++);
      pressure.fluid_pressure = ps.pressure;
      bag.write(topics.pressure, pressure.header.stamp, pressure);
    }
    // A true step goes in at the first sample at or after its end.
    while (next_step < sim.steps.size() && sim.steps[next_step].t <= s.t + 1e-9) {
      const TruthStep& ts = sim.steps[next_step++];
      pdr_msgs::Step step;
      step.event.header.stamp = ros::Time(sc.start_time + ts.t);
      step.event.header.frame_id = topics.map_frame;
      step.event.index = static_cast<uint32_t>(ts.index);
      step.event.period = ts.duration;
      step.event.frequency = 1.0 / ts.duration;
      step.event.heading = ts.heading;
      step.event.heading_valid = true;
      step.length = ts.length;
      bag.write(topics.truth_steps, step.event.header.stamp, step);
    }
  }
  bag.close();
}

}  // namespace pdr_sim

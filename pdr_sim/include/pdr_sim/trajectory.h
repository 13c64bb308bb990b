// A continuous motion with known truth: the pose of the walker's body and of the sensor at any
// time t [s] since the start of the simulation. ROS-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pdr_sim {

// Position [m] in the map frame (ENU) and orientation rotating the frame's axes into the world.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual double duration() const = 0;  // [s]
  // The walker's body (x forward, y left, z up) and the sensor, at t in [0, duration()].
  virtual Pose bodyPose(double t) const = 0;
  virtual Pose sensorPose(double t) const = 0;
};

// Rotation from yaw-pitch-roll (Z-Y-X, intrinsic) angles [rad].
Eigen::Quaterniond fromYawPitchRoll(double yaw, double pitch, double roll);

// Quintic smoothstep on [0, 1]: 0 -> 0, 1 -> 1, zero slope and curvature at both ends.
double smootherStep(double u);

}  // namespace pdr_sim

// Pairing IMU samples with magnetometer messages by stamp: each sample takes the newest field
// stamped at or before it and at most `max_age` older. Matching by stamp, not by arrival, gives
// the same pairing whatever order the two topics arrive in (imu/data comes through
// attitude_node, later than imu/mag; a bag may store a stamp's field before or after its IMU
// message), so the nodes and the offline runner pair the same samples.
//   MagBuffer    the field messages and the pairing rule (pdr_offline reads a bag's ahead);
//   ImuMagSync   a node's subscriptions: holds an IMU sample until its field is in (a field
//                stamped at or after it), or until the IMU stream is max_age past it, or at once
//                while no field was ever received (no magnetometer: no latency).
// Used by attitude_node, step_node and pdr_offline.
#pragma once

#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <optional>
#include <utility>

namespace pdr_fusion {
namespace ros_layer {

class MagBuffer {
 public:
  // `capacity`: messages kept while no sample asks (0: unbounded, a recording read ahead).
  explicit MagBuffer(double max_age = 0.1, std::size_t capacity = 4096)
      : max_age_(max_age), capacity_(capacity) {}

  void add(const sensor_msgs::MagneticField::ConstPtr& msg) {
    // A stamp going backwards (a bag looping) starts afresh.
    if (!mags_.empty() && msg->header.stamp < mags_.back()->header.stamp) mags_.clear();
    mags_.push_back(msg);
    if (capacity_ > 0 && mags_.size() > capacity_) mags_.pop_front();
  }
  bool empty() const { return mags_.empty(); }
  const ros::Time& newestStamp() const { return mags_.back()->header.stamp; }  // !empty()

  // The field for a sample at `stamp` (body frame, the message's unit); nullopt when none
  // qualifies. Samples are asked for in stamp order: older entries are dropped as they go by.
  std::optional<Eigen::Vector3d> at(const ros::Time& stamp) {
    while (mags_.size() > 1 && mags_[1]->header.stamp <= stamp) mags_.pop_front();
    if (mags_.empty() || mags_.front()->header.stamp > stamp) return std::nullopt;
    if ((stamp - mags_.front()->header.stamp).toSec() > max_age_) return std::nullopt;
    const auto& f = mags_.front()->magnetic_field;
    return Eigen::Vector3d(f.x, f.y, f.z);
  }

 private:
  double max_age_;  // [s]
  std::size_t capacity_;
  std::deque<sensor_msgs::MagneticField::ConstPtr> mags_;
};

class ImuMagSync {
 public:
  using Callback = std::function<void(const sensor_msgs::Imu::ConstPtr&,
                                      const std::optional<Eigen::Vector3d>& mag)>;
  explicit ImuMagSync(Callback callback, double max_age = 0.1)
      : callback_(std::move(callback)), max_age_(max_age), mags_(max_age) {}

  void addImu(const sensor_msgs::Imu::ConstPtr& msg) {
    // Time going backwards (a bag looping): what is held belongs to the old time line.
    if (!pending_.empty() && msg->header.stamp < pending_.back()->header.stamp) drain(true);
    pending_.push_back(msg);
    drain(false);
  }
  void addMag(const sensor_msgs::MagneticField::ConstPtr& msg) {
    mags_.add(msg);
    drain(false);
  }
  std::size_t held() const { return pending_.size(); }

 private:
  void drain(bool all) {
    while (!pending_.empty()) {
      const ros::Time& t = pending_.front()->header.stamp;
      const bool ready = all || mags_.empty() || mags_.newestStamp() >= t ||
                         (pending_.back()->header.stamp - t).toSec() > max_age_;
      if (!ready) return;
      const sensor_msgs::Imu::ConstPtr msg = pending_.front();
      pending_.pop_front();
      callback_(msg, mags_.at(msg->header.stamp));
    }
  }

  Callback callback_;
  double max_age_;  // [s]
  MagBuffer mags_;
  std::deque<sensor_msgs::Imu::ConstPtr> pending_;
};

}  // namespace ros_layer
}  // namespace pdr_fusion

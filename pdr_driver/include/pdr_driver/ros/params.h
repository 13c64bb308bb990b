// Reading node parameters, shared by every package's ROS layer. roscpp's NodeHandle::param falls
// back to the default when a value has the wrong type (_rate:=fast reads as the default rate);
// these throw ParamError naming the parameter instead ("parameter /node/rate has the wrong
// type"), and paramInRange also names its value and the allowed range ("parameter /node/rate =
// -1 is outside (0, 1000]"; the node then stops). ROS-free cores word their range errors the same
// way ("<field> = <value> is outside <range>") so a node's message reads alike wherever the check
// is made.
#pragma once

#include <ros/ros.h>

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pdr_driver {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which ends of [lo, hi] belong to the range: Closed [lo, hi], LowOpen (lo, hi], HighOpen
// [lo, hi), Open (lo, hi).
enum class Interval { Closed, LowOpen, HighOpen, Open };

template <typename T>
T param(const ros::NodeHandle& nh, const std::string& name, T fallback) {
  T v = fallback;
  if (nh.hasParam(name) && !nh.getParam(name, v)) {
    throw ParamError("parameter " + nh.resolveName(name) + " has the wrong type");
  }
  return v;
}

template <typename T>
T paramInRange(const ros::NodeHandle& nh, const std::string& name, T fallback, T lo, T hi,
               Interval interval = Interval::Closed) {
  const T v = param(nh, name, fallback);
  const bool lo_open = interval == Interval::LowOpen || interval == Interval::Open;
  const bool hi_open = interval == Interval::HighOpen || interval == Interval::Open;
  if (!((lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi))) {
    std::ostringstream msg;
    msg << "parameter " << nh.resolveName(name) << " = " << v << " is outside "
        << (lo_open ? '(' : '[') << lo << ", " << hi << (hi_open ? ')' : ']');
    throw ParamError(msg.str());
  }
  return v;
}

// A tf frame name: a string, not empty (an empty frame is sent and every tf listener refuses it,
// message after message, naming no parameter).
inline std::string frameParam(const ros::NodeHandle& nh, const std::string& name,
                              const std::string& fallback) {
  std::string v = param<std::string>(nh, name, fallback);
  if (v.empty()) {
    throw ParamError("parameter " + nh.resolveName(name) +
                     " is empty (allowed: a non-empty tf frame name)");
  }
  return v;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace pdr_driver

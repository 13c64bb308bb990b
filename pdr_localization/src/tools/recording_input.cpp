#include "recording_input.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/MagneticField.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "pdr_driver/recording_formats.h"
#include "pdr_driver/recording_options.h"
#include "pdr_driver/ros/bag_input.h"
#include "pdr_fusion/ros/imu_mag_sync.h"
#include "pdr_fusion/ros/imu_sample_msg.h"
#include "pdr_localization/offline/survey_pipeline.h"

namespace pdr_localization {
namespace offline_tool {
namespace {

// The pressures (--barometer) of a whole recording, handed out in stamp order among the
// samples: every pressure stamped at or before a sample goes before it.
class PressureFeed {
 public:
  PressureFeed(std::vector<std::pair<double, double>> pressures,
               const std::function<void(double, double)>& pressure)
      : pressures_(std::move(pressures)), pressure_(pressure) {
    std::stable_sort(pressures_.begin(), pressures_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  void upTo(double t) {
    while (next_ < pressures_.size() && pressures_[next_].first <= t) {
      pressure_(pressures_[next_].first, pressures_[next_].second);
      ++next_;
    }
  }

 private:
  std::vector<std::pair<double, double>> pressures_;
  std::function<void(double, double)> pressure_;
  std::size_t next_ = 0;
};

// --magnetometer (and --building's magnetic start heading) and --mag-observation read the
// field: an input without one ran on the gyro alone, without a word.
bool needsField(const Options& o) { return o.use_mag || !o.mag_observation.empty(); }

std::string fieldUsers(const Options& o) {
  return o.use_mag ? (o.building.empty() ? "--magnetometer" : "--building's magnetic heading")
                   : "--mag-observation";
}

// Messages of another type on a topic the run reads are skipped and counted, not lost silently.
void reportSkipped(const Options& o, std::size_t count, const std::string& topic, const char* type,
                   bool report) {
  if (report && count > 0)
    std::fprintf(stderr, "pdr_offline: %s: %zu messages on %s are not %s, skipped\n",
                 o.input.c_str(), count, topic.c_str(), type);
}

}  // namespace

std::size_t readInput(
    const Options& o, const std::function<void(double, double)>& span,
    const std::function<void(const pdr_fusion::ImuSample&, const sensor_msgs::Imu*)>& feed,
    const std::function<void(double)>& progress,
    const std::function<void(double, double)>& pressure,
    std::vector<pdr_driver::Waypoint>* waypoints, bool report) {
  std::size_t n = 0;
  if (o.format != "bag") {
    pdr_driver::RecordingReadOptions read = o.reading.options();
    read.waypoints = waypoints;
    const pdr_driver::ReadResult r = pdr_driver::readRecording(o.format, o.input, read);
    if (!r.ok)
      throw std::runtime_error(
          pdr_driver::RecordingCommandLine::errorOf(r, o.format) +
          (r.setting == pdr_driver::ReadResult::Setting::kWaypoints
               ? " (the run scores the recording's waypoints: --no-waypoints runs without them)"
               : ""));
    if (needsField(o) && !r.has_mag)
      throw std::runtime_error(o.input + ": no magnetometer (" + fieldUsers(o) +
                               " needs the field)");
    if (report && !o.recognised.empty())
      std::fprintf(stderr, "pdr_offline: %s\n", o.recognised.c_str());
    for (const auto& note : r.notes)
      if (report) std::fprintf(stderr, "pdr_offline: %s\n", note.c_str());
    // --time-offset: the recording's clock moved as ./pdr import moves its stamps (0: its own).
    const double offset = o.reading.timeOffset(0.0);
    if (!r.samples.empty()) span(r.samples.front().t + offset, r.samples.back().t + offset);
    std::vector<std::pair<double, double>> pressures;
    if (o.barometer && pressure) {
      for (const pdr_driver::PressureSample& p : r.pressures)
        pressures.emplace_back(p.t + offset, p.pressure);
      if (pressures.empty()) {
        const pdr_driver::RecordingFormat* f = pdr_driver::findRecordingFormat(o.format);
        throw std::runtime_error(
            o.input + ": no pressure (--barometer needs " +
            (f != nullptr && f->pressure != nullptr ? f->pressure : "a pressure") + ")");
      }
    }
    PressureFeed pressures_in_order(std::move(pressures), pressure);
    for (const pdr_driver::ImuSample& x : r.samples) {
      // The field aids only with --magnetometer.
      pdr_fusion::ImuSample s = offline::pipelineSample(x);
      s.t += offset;
      pressures_in_order.upTo(s.t);
      feed(s, nullptr);
      if (++n % 1000 == 0) progress(static_cast<double>(n) / r.samples.size());
    }
  } else {
    // A damaged bag throws naming the bag, the topic and the last good message's time.
    rosbag::Bag in;
    pdr_driver::openBagForReading(in, o.input);
    // The field read ahead and paired with the IMU samples by stamp, as the nodes pair them.
    pdr_fusion::ros_layer::MagBuffer mags(0.1, 0);
    std::size_t fields = 0, not_field = 0;
    pdr_driver::BagMessageReader field_reader(o.input);
    for (const rosbag::MessageInstance& m : rosbag::View(in, rosbag::TopicQuery(o.mag_topic))) {
      if (auto mag = field_reader.as<sensor_msgs::MagneticField>(m)) {
        mags.add(mag);
        ++fields;
      } else {
        ++not_field;
      }
    }
    reportSkipped(o, not_field, o.mag_topic, "sensor_msgs/MagneticField", report);
    if (needsField(o) && fields == 0)
      throw std::runtime_error(o.input + ": no sensor_msgs/MagneticField on " + o.mag_topic + " (" +
                               fieldUsers(o) + " needs the field)");
    // The pressures (--barometer), read ahead and fed in stamp order among the samples.
    std::vector<std::pair<double, double>> pressures;
    if (o.barometer && pressure) {
      std::size_t not_pressure = 0;
      pdr_driver::BagMessageReader pressure_reader(o.input);
      for (const rosbag::MessageInstance& m :
           rosbag::View(in, rosbag::TopicQuery(o.pressure_topic))) {
        if (auto p = pressure_reader.as<sensor_msgs::FluidPressure>(m)) {
          pressures.emplace_back(p->header.stamp.toSec(), p->fluid_pressure);
        } else {
          ++not_pressure;
        }
      }
      reportSkipped(o, not_pressure, o.pressure_topic, "sensor_msgs/FluidPressure", report);
      if (pressures.empty()) {
        throw std::runtime_error(o.input + ": no sensor_msgs/FluidPressure on " + o.pressure_topic +
                                 " (--barometer needs the static pressure)");
      }
    }
    PressureFeed pressures_in_order(std::move(pressures), pressure);
    rosbag::View view(in, rosbag::TopicQuery(o.imu_topic));
    const double t_begin = view.getBeginTime().toSec(), t_end = view.getEndTime().toSec();
    span(t_begin, t_end);
    const double duration = std::max(1e-9, t_end - t_begin);
    std::size_t not_imu = 0;
    pdr_driver::BagMessageReader imu_reader(o.input);
    for (const rosbag::MessageInstance& m : view) {
      auto imu = imu_reader.as<sensor_msgs::Imu>(m);
      if (!imu) {
        ++not_imu;
        continue;
      }
      // As attitude_node takes it.
      pdr_fusion::ImuSample s = pdr_fusion::ros_layer::toImuSample(*imu);
      s.mag = mags.at(imu->header.stamp);  // heading aiding only with --magnetometer
      pressures_in_order.upTo(s.t);
      feed(s, imu.get());
      if (++n % 1000 == 0) progress((m.getTime().toSec() - t_begin) / duration);
    }
    reportSkipped(o, not_imu, o.imu_topic, "sensor_msgs/Imu", report);
    if (n == 0) throw std::runtime_error(o.input + ": no sensor_msgs/Imu on " + o.imu_topic);
  }
  return n;
}

}  // namespace offline_tool
}  // namespace pdr_localization

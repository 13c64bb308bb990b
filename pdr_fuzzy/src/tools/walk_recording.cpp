#include "walk_recording.h"

#include <pdr_msgs/StepEvent.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "pdr_driver/printable_text.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/ros/bag_input.h"
#include "pdr_driver/text_table.h"
#include "pdr_fusion/ros/imu_sample_msg.h"
#include "pdr_fuzzy/io/steps_csv.h"

namespace pdr_fuzzy {
namespace tools {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

StepFeatures featuresOf(const pdr_fusion::StepEvent& e) {
  StepFeatures f;
  f.frequency = e.frequency;
  f.strength = e.strength;
  f.vertical_p2p = e.vertical_p2p;
  f.period = e.period;
  return f;
}

// Feeds raw samples through the fusion pipeline and collects the steps.
class StepCollector {
 public:
  explicit StepCollector(const pdr_fusion::PipelineConfig& config) : pipeline_(config) {}
  void add(const pdr_fusion::ImuSample& s) {
    const auto out = pipeline_.process(s);
    if (!out) return;
    for (const pdr_fusion::StepEvent& e : out->steps) steps_.push_back(featuresOf(e));
  }
  // End of the recording: the steps the pipeline still holds (a bout that began just before it).
  void finish() {
    for (const pdr_fusion::StepEvent& e : pipeline_.finish()) steps_.push_back(featuresOf(e));
  }
  std::vector<StepFeatures>& steps() { return steps_; }
  const pdr_fusion::PipelineCounters& counters() const { return pipeline_.counters(); }

 private:
  pdr_fusion::FusionPipeline pipeline_;
  std::vector<StepFeatures> steps_;
};

std::string pipelineSummary(const StepCollector& c) {
  std::ostringstream m;
  m << c.counters().samples << " IMU samples";
  if (c.counters().non_finite) m << " (" << c.counters().non_finite << " non-finite skipped)";
  m << " through the step detector: " << c.counters().steps << " steps";
  return m.str();
}

// A raw IMU CSV through the importers' reader (./pdr import's csv format: SI units, t in s).
Recording readImuCsv(const std::string& path, double distance, const RecordingOptions& options) {
  const pdr_driver::ReadResult read = pdr_driver::readImuCsv(path);
  if (!read.ok) throw std::runtime_error(read.error);
  StepCollector collector(options.pipeline);
  for (const pdr_driver::ImuSample& x : read.samples) {
    pdr_fusion::ImuSample s;
    s.t = x.t;
    s.accel = x.accel;
    if (x.has_gyro) s.gyro = x.gyro;
    collector.add(s);
  }
  Recording r;
  r.walk.name = path;
  r.walk.distance = distance;
  collector.finish();
  r.walk.steps = std::move(collector.steps());
  r.source = "CSV of raw IMU samples, " + pipelineSummary(collector);
  for (const std::string& note : read.notes) r.source += "; " + note;
  return r;
}

Recording readCsv(const std::string& path, double distance, const RecordingOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string header;
  if (!std::getline(in, header)) throw std::runtime_error(path + ":1: empty file (no header)");
  if (header.rfind("\xEF\xBB\xBF", 0) == 0) header.erase(0, 3);  // a "CSV UTF-8" export's mark
  std::map<std::string, size_t> column;
  const std::vector<std::string> names = pdr_driver::splitCells(
      header, pdr_driver::TableFormat::plainCsv(pdr_driver::TableFormat::Wording::kSteps));
  for (size_t i = 0; i < names.size(); ++i) column[names[i]] = i;
  if (column.count("frequency") && column.count("strength")) {
    Recording r;
    r.walk = readStepsCsv(path, distance);
    r.source = "CSV of " + std::to_string(r.walk.steps.size()) + " steps";
    return r;
  }
  if (column.count("t") && column.count("ax") && column.count("ay") && column.count("az")) {
    return readImuCsv(path, distance, options);
  }
  throw std::runtime_error(path + ":1: header '" +
                           pdr_driver::printable(header, pdr_driver::kQuotedBytes) +
                           "' names neither steps (t,frequency,strength) nor IMU samples "
                           "(t,ax,ay,az[,gx,gy,gz])");
}

Recording readBag(const std::string& path, double distance, const RecordingOptions& options) {
  rosbag::Bag bag;  // a bag that cannot be read, or a damaged message: BagReadError naming it
  pdr_driver::openBagForReading(bag, path);
  Recording r;
  r.walk.name = path;
  r.walk.distance = distance;
  size_t events = 0, other = 0;
  {
    rosbag::View view(bag, rosbag::TopicQuery(options.steps_topic));
    pdr_driver::BagMessageReader reader(path);
    for (const rosbag::MessageInstance& m : view) {
      const pdr_msgs::StepEvent::ConstPtr e = reader.as<pdr_msgs::StepEvent>(m);
      if (!e) {
        ++other;
        continue;
      }
      ++events;
      StepFeatures f;
      f.frequency = e->frequency;
      f.strength = e->strength;
      f.vertical_p2p = e->vertical_p2p;
      f.period = e->period;
      f.frequency_variance = e->frequency_variance;
      f.strength_variance = e->strength_variance;
      r.walk.steps.push_back(f);
    }
  }
  if (other > 0) {
    throw std::runtime_error(path + ": topic " + options.steps_topic + " has " +
                             std::to_string(other) + " messages that are not pdr_msgs/StepEvent");
  }
  if (events > 0) {
    r.source = "bag, " + std::to_string(events) + " step events on " + options.steps_topic;
    return r;
  }
  StepCollector collector(options.pipeline);
  size_t imu = 0;
  rosbag::View view(bag, rosbag::TopicQuery(options.imu_topic));
  pdr_driver::BagMessageReader reader(path);
  for (const rosbag::MessageInstance& m : view) {
    const sensor_msgs::Imu::ConstPtr msg = reader.as<sensor_msgs::Imu>(m);
    if (!msg) {
      throw std::runtime_error(path + ": topic " + options.imu_topic +
                               " has a message that is not sensor_msgs/Imu (" + m.getDataType() +
                               ")");
    }
    ++imu;
    collector.add(pdr_fusion::ros_layer::toImuSample(*msg));
  }
  if (imu == 0) {
    throw std::runtime_error(path + ": no messages on " + options.steps_topic + " nor on " +
                             options.imu_topic);
  }
  collector.finish();
  r.walk.steps = std::move(collector.steps());
  r.source = "bag, " + options.imu_topic + ": " + pipelineSummary(collector);
  return r;
}

}  // namespace

Recording readWalkRecording(const std::string& path, double distance,
                            const RecordingOptions& options) {
  std::error_code ec;  // a folder opens as an empty stream ("empty file") or a broken bag
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a folder, not a recording");
  Recording r =
      endsWith(path, ".bag") ? readBag(path, distance, options) : readCsv(path, distance, options);
  if (r.walk.steps.empty()) throw std::runtime_error(path + ": no steps (" + r.source + ")");
  return r;
}

}  // namespace tools
}  // namespace pdr_fuzzy

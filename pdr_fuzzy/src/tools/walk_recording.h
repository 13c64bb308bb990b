// Walk recordings for pdr_tune_step_length: the step features of one walk of known distance, from
//   * a CSV of steps (header t,frequency,strength[,vertical_p2p], as the offline runner's
//     steps.csv), or a CSV of raw IMU samples (header t,ax,ay,az[,gx,gy,gz], SI units: s, m/s^2,
//     rad/s; any column order), whose steps are detected by pdr_fusion's pipeline;
//   * a ROS bag: the pdr_msgs/StepEvent messages on the steps topic (default pdr/step_events,
//     what record.launch records: exactly the features the step_length_node saw) or, when the bag
//     has none, the sensor_msgs/Imu messages on the IMU topic (default imu/data_raw) through the
//     pipeline.
// Errors (std::runtime_error) name the file, and for CSV the line and column.
#pragma once

#include <string>

#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fuzzy/step_length_tuning.h"

namespace pdr_fuzzy {
namespace tools {

struct RecordingOptions {
  std::string steps_topic = "pdr/step_events";
  std::string imu_topic = "imu/data_raw";
  pdr_fusion::PipelineConfig pipeline;  // used for raw IMU recordings
};

struct Recording {
  Walk walk;
  std::string source;  // what was read, for the tool's report ("40 step events on ...")
};

Recording readWalkRecording(const std::string& path, double distance,
                            const RecordingOptions& options);

}  // namespace tools
}  // namespace pdr_fuzzy

// pdr_offline's input: the recording (a bag, or a file in a format of recording_formats.h) read and
// fed to the runner sample by sample, as the nodes would receive it.
#pragma once

#include <sensor_msgs/Imu.h>

#include <cstddef>
#include <functional>
#include <vector>

#include "offline_options.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_localization {
namespace offline_tool {

// Feeds the recording's samples in order to feed(sample, its bag message or null), after one
// call of span(first, last stamp); progress(fraction done). With o.barometer the static
// pressures (a bag's on o.pressure_topic; a recording's ReadResult::pressures) go to
// pressure(stamp, Pa) in stamp order among the samples (each before the first sample stamped
// after it). A recording (not a bag) read with `waypoints` gives its surveyed positions there
// (RecordingReadOptions::waypoints), on the recording's own clock (before --time-offset). With
// `report` the reader's notes, what recognised the format and the messages skipped go to
// stderr; a second pass over the input (after --forward-axis auto's) passes false, so that each
// is said once. Returns the samples fed; throws std::runtime_error naming the input (and the
// topic when it holds no pressure).
std::size_t readInput(
    const Options& o, const std::function<void(double, double)>& span,
    const std::function<void(const pdr_fusion::ImuSample&, const sensor_msgs::Imu*)>& feed,
    const std::function<void(double)>& progress,
    const std::function<void(double, double)>& pressure = nullptr,
    std::vector<pdr_driver::Waypoint>* waypoints = nullptr, bool report = true);

}  // namespace offline_tool
}  // namespace pdr_localization

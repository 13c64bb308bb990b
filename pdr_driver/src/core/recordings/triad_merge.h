// Merging a separately sampled triad (a phone's gyro or magnetometer file) onto the main
// samples' stamps (private to pdr_driver_core).
#pragma once

#include <string>

#include "pdr_driver/recording_readers.h"

namespace pdr_driver {

// Puts the triad `field` of a separately sampled file onto the main samples' stamps by linear
// interpolation between the two samples around each stamp. A stamp outside the file's span, or
// between two of its samples further apart than 5 median intervals (a gap, not a rate), gets
// none: `drop` removes such main samples (the gyro: the rows would be accelerometer-only in the
// middle of a recording), otherwise the triad is marked absent there. Both are counted in notes.
void mergeTriad(ReadResult& main, const ReadResult& other, const std::string& other_path,
                Eigen::Vector3d ImuSample::*field, bool ImuSample::*present, bool drop);

// Adds the triad `field` of a separately sampled file, interpolated as mergeTriad does, to the
// main samples' `field` (gravity onto a linear acceleration); main samples with none around them
// are dropped (counted in notes).
void addTriad(ReadResult& main, const ReadResult& other, const std::string& other_path,
              Eigen::Vector3d ImuSample::*field);

}  // namespace pdr_driver

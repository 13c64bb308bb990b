// A core configuration's FieldRange table (field_ranges.h) read from a node's private parameters:
// each field from its parameter with pdr_driver's paramInRange, so a value outside the range
// stops the node naming the parameter, the value and the range.
#pragma once

#include <ros/ros.h>

#include <vector>

#include "pdr_driver/ros/params.h"
#include "pdr_localization/field_ranges.h"

namespace pdr_localization {

template <typename Config>
void readFieldRanges(const ros::NodeHandle& pnh, const std::vector<FieldRange<Config>>& ranges,
                     Config& c) {
  using pdr_driver::Interval;
  for (const FieldRange<Config>& r : ranges) {
    const Interval interval = r.lo_open ? (r.hi_open ? Interval::Open : Interval::LowOpen)
                                        : (r.hi_open ? Interval::HighOpen : Interval::Closed);
    c.*r.field = pdr_driver::paramInRange(pnh, r.param, c.*r.field, r.lo, r.hi, interval);
  }
}

}  // namespace pdr_localization

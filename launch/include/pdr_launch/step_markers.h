// The pdr/step_markers messages of rviz_markers, built from the kept steps (StepTrail). The topic
// is latched, so the last message alone must show a late subscriber the whole trail, yet each
// message should stay small. So every message carries
//   - the dots: one SPHERE_LIST per frame of the kept steps (ns "steps", one colour, ids 0, 1, ..;
//     in practice one list in map), replacing the previous lists: 24 bytes a step;
//   - the lengths ("0.72 m", ns "step_lengths", id = the step's id) of the steps not sent yet
//     and of the newest `latched_labels` steps (so that a late subscriber reads those);
//   - a DELETE for each label whose step left the trail (past ~max_markers) and for each dot list
//     no longer used.
// A subscriber that has every message (rviz from the start) shows a label at every kept step; one
// that has the last only shows the dots and the newest latched_labels labels. The first message
// (of the node, or after clear()) starts with a DELETEALL: an rviz that outlived an earlier run
// of the node drops that run's markers.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <cstddef>
#include <deque>
#include <string>

#include "pdr_launch/step_trail.h"

namespace pdr_launch {

class StepMarkers {
 public:
  // latched_labels: how many of the newest steps' labels every message repeats.
  explicit StepMarkers(std::size_t latched_labels) : latched_labels_(latched_labels) {}

  // The message for the trail now (`marks` oldest first, their ids increasing).
  visualization_msgs::MarkerArray update(const std::deque<StepMark>& marks);

  // A DELETEALL alone (the steps' time went back: the trail restarts), forgetting what was sent.
  visualization_msgs::MarkerArray clear();

 private:
  std::size_t latched_labels_;
  bool cleared_ = false;       // a DELETEALL was sent (the next message needs none)
  bool labels_sent_ = false;   // the two ids below are valid
  long first_live_label_ = 0;  // the oldest label sent and not deleted
  long next_label_ = 0;        // one past the newest label sent
  std::size_t dot_lists_ = 0;  // SPHERE_LISTs in the last message
};

}  // namespace pdr_launch

// A simulated phone walk for the hard-iron tests (test_survey_hard_iron,
// test_running_hard_iron_walk): pdr_sim, handheld, ideal sensors but the earth's field, round a
// 12 x 8 m loop `laps` times (four turns a lap: the heading covers the circle, as a walk through
// a building does), the magnetometer reading the field plus `offset` [T] (the phone's own).
#pragma once

#include <vector>

#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_sim/simulation.h"

namespace pdr_localization {

inline std::vector<pdr_fusion::ImuSample> simulatedPhoneWalk(const Eigen::Vector3d& offset,
                                                             int laps = 1) {
  pdr_sim::Scenario sc;
  sc.mounting = pdr_sim::Mounting::handheld();
  sc.sensor = pdr_sim::SensorParams::ideal();
  for (int lap = 0; lap < laps; ++lap) {
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(12, 0), Eigen::Vector2d(12, 8),
                                     Eigen::Vector2d(0, 8), Eigen::Vector2d(0, 0)}) {
      pdr_sim::Waypoint w;
      w.to = p;
      sc.route.push_back(w);
    }
  }
  const pdr_sim::SimulationResult sim = pdr_sim::simulate(sc, 5);
  std::vector<pdr_fusion::ImuSample> out;
  for (const auto& s : sim.samples) {
    pdr_fusion::ImuSample x;
    x.t = s.t;
    x.accel = s.accel;
    x.gyro = s.gyro;
    x.mag = s.mag + offset;
    out.push_back(x);
  }
  return out;
}

}  // namespace pdr_localization

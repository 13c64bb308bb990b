// The walking motion of a pedestrian along a route: footsteps planned from the scenario, the
// pelvis moving as an inverted pendulum between them. ROS-free.
//
// Model (per step k, phase tau in [0, 1) from one heel strike to the next):
// - forward progress along the route: a cubic Hermite from 0 to L_k whose end speeds are the
//   boundary speeds, plus an oscillation (c L_k / 2 pi) sin(2 pi tau): the speed peaks at double
//   support and dips at mid-stance, by +-c of its mean (WalkerParams::speed_oscillation);
// - vertical: the inverted pendulum's drop D = g_v (l - sqrt(l^2 - (L/2)^2)) at double support
//   (l = leg length, g_v = vertical_gain), highest at mid-stance;
// - lateral sway and pelvis yaw and roll at stride frequency (half the step frequency), pelvis
//   pitch at step frequency, faded in over the first step and out over the last;
// - a heel-strike impact at the end of every step (WalkerParams::heel_strike_*): displacements
//   -A w^2 exp(-u^2/2) vertically and +B w^2 exp(-u^2/2) along the walking direction,
//   u = (t - t_contact) / w, i.e. accelerations A (1 - u^2) exp(-u^2/2) upwards and the same
//   shape braking: a push of peak A at contact with zero net change of velocity and position.
// Boundary speeds and drops are shared by neighbouring steps, so position and velocity are
// continuous; standing still, speed and drop are zero. The first and last steps of a walk take
// the speed from or to rest without oscillation (a quartic in the phase: zero speed and
// acceleration at rest, zero acceleration at the other end), and so take 2 / (1 + c) of the time.
#pragma once

#include <random>
#include <vector>

#include "pdr_sim/ground_profile.h"
#include "pdr_sim/route.h"
#include "pdr_sim/scenario.h"
#include "pdr_sim/trajectory.h"

namespace pdr_sim {

struct PlannedStep {
  int index = 0;                      // step number from 0 over the whole walk
  int section = 0;                    // the route section walked
  int in_section = 0;                 // step number within its section
  double t0 = 0.0;                    // [s] start (heel strike)
  double duration = 0.0;              // [s]
  double s0 = 0.0;                    // [m] arc length at the start, within the section
  double length = 0.0;                // [m] along the route
  double v0 = 0.0, v1 = 0.0;          // [m/s] forward speed at the start and end boundaries
  double depth0 = 0.0, depth1 = 0.0;  // [m] pendulum drop at the start and end boundaries
  bool first = false, last = false;   // first / last step of its section
  double impact = 0.0;                // [m/s^2] heel-strike peak at the end of the step
  double impact_heading = 0.0;        // [rad] walking direction at that contact
};

struct Phase {
  enum class Kind { kStill, kTurn, kWalk };
  Kind kind = Kind::kStill;
  double t0 = 0.0, t1 = 0.0;                           // [s]
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // still and turn
  double heading0 = 0.0, heading1 = 0.0;               // [rad] still and turn
  int section = -1;                                    // walk
  int first_step = 0, step_count = 0;                  // walk: range into steps
  double ground = 0.0;                                 // [m] floor height (still and turn)
};

// A true step: where and when the walker's pelvis was at the end of each step.
struct TruthStep {
  int index = 0;
  double t = 0.0;         // [s] end of the step (since the simulation start)
  double duration = 0.0;  // [s]
  double length = 0.0;    // [m] straight-line distance from the previous step end
  double heading = 0.0;   // [rad] ENU yaw of that displacement
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m] at the step end
  double z = 0.0;  // [m] height of the floor at the step end (Waypoint::z; stairs)
};

class WalkTrajectory : public Trajectory {
 public:
  // Plans the walk. The generator draws the step-to-step variability.
  WalkTrajectory(const Scenario& scenario, std::mt19937_64& rng);

  double duration() const override { return duration_; }
  Pose bodyPose(double t) const override;
  Pose sensorPose(double t) const override;

  const std::vector<Route>& sections() const { return sections_; }
  // The floor's height along each section (same index as sections()).
  const std::vector<GroundProfile>& grounds() const { return grounds_; }
  // The floor's height [m] under the walker at time t (no gait motion).
  double groundHeight(double t) const;
  const std::vector<Phase>& phases() const { return phases_; }
  const std::vector<PlannedStep>& steps() const { return steps_; }
  std::vector<TruthStep> truthSteps() const;

 private:
  struct GaitZone {
    double s_end;        // [m] zone ends at this arc length within its section
    double step_length;  // [m]
    double cadence;      // [steps/s]
  };
  struct Section {
    Route route;
    std::vector<GaitZone> zones;
    GroundProfile ground;
  };
  // Body state without the mounting: 2D position, height offset, heading, roll, pitch, and the
  // floor's height.
  struct BodyState {
    Eigen::Vector2d xy;
    double dz, yaw, roll, pitch;
    double ground = 0.0;
  };

  // A section of the route walked without stopping, and what follows it.
  struct SectionPlan {
    Section section;
    double stop = 0.0;  // [s] standing still after it
    double turn = 0.0;  // [rad] turning on the spot after it
  };

  std::vector<SectionPlan> buildSections(const Scenario& scenario) const;
  double planSection(const Section& section, double t_start, std::mt19937_64& rng);
  void truncateAt(double t_end);
  BodyState bodyState(double t) const;
  BodyState walkState(const PlannedStep& step, double t) const;
  // Heel-strike displacements at t (vertical, and along the walking direction), summed over the
  // contacts within 6 widths.
  void addImpacts(double t, BodyState& b) const;

  WalkerParams walker_;
  Mounting mounting_;
  double hip_height_ = 0.0;
  std::vector<Route> sections_;
  std::vector<GroundProfile> grounds_;
  std::vector<Phase> phases_;
  std::vector<PlannedStep> steps_;
  double duration_ = 0.0;
};

}  // namespace pdr_sim

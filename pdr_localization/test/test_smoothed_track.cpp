// StepStamps (the smoothed track dated by the steps) and SmoothingSchedule (when the live node
// recomputes it).
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "pdr_localization/map_switch.h"
#include "pdr_localization/smoothed_track.h"
#include "synthetic_maps.h"

namespace pdr_localization {
namespace {

StepInput step(double t, double heading) {
  StepInput s;
  s.t = t;
  s.length = 0.7;
  s.heading = heading;
  s.length_variance = 0.05 * 0.05;
  s.heading_variance = 0.05 * 0.05;
  return s;
}

TEST(StepStamps, DatesEachSmoothedPointByItsStepAcrossAReinitialisation) {
  const OccupancyGrid g = testing::rectangles(40.0, 4.0, 0.1, {{0.0, 0.0, 40.0, 2.0}});
  ParticleFilterConfig c;
  c.keep_lineage = true;
  c.max_particles = 500;
  c.min_particles = 100;
  ParticleFilter pf(c, std::make_shared<StepMotionModel>(StepMotionConfig()),
                    std::make_shared<WallConstraint>(testing::wallMap(g)), RandomEngine(2));
  StepStamps stamps;
  pf.initKnownPosition({2.0, 1.0}, Eigen::Matrix2d::Identity() * 0.1, 0.0);
  stamps.start(pf.stats().steps, 100.0);
  for (int k = 1; k <= 5; ++k) {
    pf.update(step(100.0 + 0.5 * k, 0.0));
    stamps.add(100.0 + 0.5 * k);
  }
  std::vector<StampedPose2d> dated = stamps.date(pf.smoothedTrack());
  ASSERT_EQ(dated.size(), 6u);
  for (int k = 0; k <= 5; ++k) EXPECT_DOUBLE_EQ(dated[k].t, 100.0 + 0.5 * k) << k;

  // A re-initialisation keeps FilterStats::steps counting (5): the new track's points are steps
  // 5, 6, 7, dated from the new start.
  pf.initGaussian({10.0, 1.0, 0.0}, Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal(), 0.0);
  ASSERT_EQ(pf.stats().steps, 5);
  stamps.start(pf.stats().steps, 200.0);
  pf.update(step(201.0, 0.0));
  stamps.add(201.0);
  pf.update(step(202.0, 0.0));
  stamps.add(202.0);
  const std::vector<SmoothedPoint> track = pf.smoothedTrack();
  dated = stamps.date(track);
  ASSERT_EQ(dated.size(), 3u);
  EXPECT_EQ(track.front().step, 5);
  EXPECT_DOUBLE_EQ(dated[0].t, 200.0);
  EXPECT_DOUBLE_EQ(dated[1].t, 201.0);
  EXPECT_DOUBLE_EQ(dated[2].t, 202.0);
  for (std::size_t k = 0; k < track.size(); ++k) {
    EXPECT_EQ(dated[k].x, track[k].x);
    EXPECT_EQ(dated[k].y, track[k].y);
    EXPECT_EQ(dated[k].yaw, track[k].yaw);
  }
  // Walking east from (10, 1) two 0.7 m steps: the last smoothed point about 1.4 m on.
  EXPECT_NEAR(dated[2].x, 11.4, 0.3);
  // Only the newest points (pdr/smoothed_path's ~max_path_length): the tail of the whole.
  const std::vector<StampedPose2d> newest = stamps.date(track, 2);
  ASSERT_EQ(newest.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(newest[k].t, dated[k + 1].t) << k;
    EXPECT_EQ(newest[k].x, dated[k + 1].x) << k;
    EXPECT_EQ(newest[k].yaw, dated[k + 1].yaw) << k;
  }
  EXPECT_EQ(stamps.date(track, 3).size(), 3u);
  EXPECT_EQ(stamps.date(track, 10).size(), 3u);
  // The older points are not dated: one outside the record is no error there.
  SmoothedPoint before_start;
  before_start.step = 1;
  std::vector<SmoothedPoint> with_old = track;
  with_old.insert(with_old.begin(), before_start);
  EXPECT_EQ(stamps.date(with_old, 3).front().t, 200.0);
  EXPECT_THROW(stamps.date(with_old, 4), std::logic_error);

  // A point outside what was recorded is an error, not a guess.
  SmoothedPoint late;
  late.step = 8;
  try {
    stamps.date({late});
    ADD_FAILURE() << "step 8 was dated";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("step 8 outside the steps recorded (5 to 7)"),
              std::string::npos)
        << e.what();
  }
  SmoothedPoint early;
  early.step = 4;
  EXPECT_THROW(stamps.date({early}), std::logic_error);
  StepStamps none;
  EXPECT_THROW(none.add(1.0), std::logic_error);
}

// A floor change with map_switch redraw (switchMap: a new filter, its steps counted from 0): the
// walk's dated track is the old filter's smoothed up to the switch, then the new filter's, one
// point per step with its stamp and floor; the new initialisation stands for the last step's pose.
TEST(StepStamps, ARedrawKeepsTheTrackBeforeItOnePointPerStep) {
  const OccupancyGrid g = testing::rectangles(40.0, 4.0, 0.1, {{0.0, 0.0, 40.0, 2.0}});
  const auto walls = testing::wallMap(g);
  ParticleFilterConfig c;
  c.keep_lineage = true;
  c.max_particles = 500;
  c.min_particles = 100;
  const auto motion = std::make_shared<StepMotionModel>(StepMotionConfig());
  auto pf = std::make_unique<ParticleFilter>(c, motion, std::make_shared<WallConstraint>(walls),
                                             RandomEngine(2));
  StepStamps stamps;
  pf->initGaussian({2.0, 1.0, 0.0}, Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal(), 0.0);
  stamps.start(pf->stats().steps, 100.0, 0);
  for (int k = 1; k <= 4; ++k) {
    pf->update(step(100.0 + 0.5 * k, 0.0));
    stamps.add(100.0 + 0.5 * k, 0);
  }
  const std::vector<SmoothedPoint> old_track = pf->smoothedTrack();
  ASSERT_EQ(old_track.size(), 5u);
  // The old track must end at the last stamp (the switch comes between steps).
  EXPECT_THROW(stamps.redrawn({old_track.begin(), old_track.end() - 1}, 0), std::logic_error);
  MapSwitchResult r = switchMap(std::move(pf), walls, c, motion, 9, 0.0, MapSwitchMode::kRedraw);
  ASSERT_TRUE(r.carried);
  ASSERT_EQ(r.filter->stats().steps, 0);  // a new filter
  stamps.redrawn(old_track, r.filter->stats().steps);
  EXPECT_EQ(stamps.frozenPoints(), 4u);
  for (int k = 1; k <= 3; ++k) {
    r.filter->update(step(102.0 + 0.5 * k, 0.0));
    stamps.add(102.0 + 0.5 * k, 1);
  }
  const std::vector<SmoothedPoint> new_track = r.filter->smoothedTrack();
  ASSERT_EQ(new_track.size(), 4u);
  const std::vector<StampedPose2d> dated = stamps.date(new_track);
  ASSERT_EQ(dated.size(), 8u);  // the start and 7 steps
  for (int k = 0; k < 8; ++k) {
    EXPECT_DOUBLE_EQ(dated[k].t, 100.0 + 0.5 * k) << k;
    EXPECT_EQ(dated[k].floor, k <= 4 ? 0 : 1) << k;  // step 4's pose was walked on floor 0
    const SmoothedPoint& from = k < 4 ? old_track[k] : new_track[k - 4];
    EXPECT_EQ(dated[k].x, from.x) << k;
    EXPECT_EQ(dated[k].yaw, from.yaw) << k;
  }
  // Walking east from (2, 1) in 0.7 m steps: 7 steps on, about 4.9 m further.
  EXPECT_NEAR(dated[7].x, 2.0 + 7 * 0.7, 0.5);
  // The newest points reach into the frozen part.
  const std::vector<StampedPose2d> newest = stamps.date(new_track, 6);
  ASSERT_EQ(newest.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(newest[k].t, dated[k + 2].t) << k;
  // A new belief (start) forgets the frozen part.
  stamps.start(r.filter->stats().steps, 110.0, 1);
  EXPECT_EQ(stamps.frozenPoints(), 0u);
  EXPECT_EQ(stamps.date({new_track.back()}).size(), 1u);
  StepStamps none;
  EXPECT_THROW(none.redrawn({}, 0), std::logic_error);
}

TEST(SmoothingSchedule, AtMostOncePerPeriodOfStepTime) {
  SmoothingSchedule s(5.0);
  EXPECT_FALSE(s.stale());
  EXPECT_TRUE(s.stepDue(10.0));  // nothing computed since the start
  EXPECT_TRUE(s.stale());
  s.computed(10.0);
  EXPECT_FALSE(s.stale());
  EXPECT_FALSE(s.stepDue(12.0));
  EXPECT_FALSE(s.stepDue(14.99));
  EXPECT_TRUE(s.stale());  // steps came: an idle timer or a request would compute
  EXPECT_TRUE(s.stepDue(15.0));
  s.computed(15.0);
  EXPECT_FALSE(s.stepDue(16.0));
  // A request (or the idle timer) computed at 16: the period counts from there.
  s.computed(16.0);
  EXPECT_FALSE(s.stepDue(20.5));
  EXPECT_TRUE(s.stepDue(21.0));
  s.computed(21.0);
  // Time went back (a bag loop): due at once.
  EXPECT_TRUE(s.stepDue(3.0));
  s.computed(3.0);
  // A restart (re-initialisation): the first step is due whatever its stamp.
  s.restart();
  EXPECT_FALSE(s.stale());
  EXPECT_TRUE(s.stepDue(3.5));

  SmoothingSchedule every(0.0);
  every.computed(1.0);
  EXPECT_TRUE(every.stepDue(1.0));
  EXPECT_TRUE(every.stepDue(1.5));

  EXPECT_THROW(SmoothingSchedule(-1.0), std::invalid_argument);
  EXPECT_THROW(SmoothingSchedule(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(SmoothingSchedule(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace pdr_localization

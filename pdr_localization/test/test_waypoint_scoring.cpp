// scoreRun (waypoint_scoring.h): a run's estimate scored at surveyed waypoints, on tracks whose
// errors are known by construction: waypoints on the track offset by a constant vector are that
// vector's length away, dead reckoning rotated by a grid angle is undone by the oracle, and
// waypoints outside the recording's span are scored at the track's ends within kSpanTolerance
// (1 s) of it and counted, not scored, beyond.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pdr_localization/waypoint_scoring.h"

namespace pdr_localization {
namespace {

// A walk of 1 s steps of 0.7 m: east for 5 steps, then north for 5, from (0, 0) at t = 10 s;
// its steps (headings in the heading source's frame = the track's) and its track.
struct Walk {
  std::vector<StepInput> steps;
  std::vector<TrackPoint> track{{10.0, 0.0, 0.0}};
};

Walk lWalk() {
  Walk w;
  double x = 0.0, y = 0.0;
  for (int k = 1; k <= 10; ++k) {
    StepInput s;
    s.t = 10.0 + k;
    s.length = 0.7;
    s.heading = k <= 5 ? 0.0 : M_PI / 2;
    x += s.length * std::cos(s.heading);
    y += s.length * std::sin(s.heading);
    w.steps.push_back(s);
    w.track.push_back({s.t, x, y});
  }
  return w;
}

RunTracks tracksOf(const Walk& w) {
  RunTracks t;
  t.estimate = w.track;
  t.steps = w.steps;
  t.t_begin = 10.0;
  t.t_end = 21.0;  // the recording goes on 1 s after the last step
  return t;
}

// The track's position at t, by hand: linear between the step ends.
Eigen::Vector2d at(const Walk& w, double t) {
  for (std::size_t k = 1; k < w.track.size(); ++k) {
    const TrackPoint &a = w.track[k - 1], &b = w.track[k];
    if (t <= b.t) {
      const double f = (t - a.t) / (b.t - a.t);
      return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
    }
  }
  return {w.track.back().x, w.track.back().y};
}

TEST(WaypointScoring, AnOffsetTrackGivesExactlyTheOffset) {
  const Walk w = lWalk();
  const Eigen::Vector2d offset(0.3, -0.4);  // 0.5 m
  std::vector<Waypoint> wps;
  for (double t : {10.0, 11.5, 13.25, 15.0, 16.6, 19.9, 20.5}) {
    const Eigen::Vector2d p = at(w, t) + offset;
    wps.push_back({t, p.x(), p.y()});
  }
  const RunScore s = scoreRun(tracksOf(w), wps);
  ASSERT_EQ(s.later.size(), 6u);
  ASSERT_EQ(s.errors.size(), 6u);
  EXPECT_EQ(s.start_outside, 0.0);
  EXPECT_EQ(s.split.before.size() + s.split.after.size() + s.split.held, 0u);
  for (std::size_t k = 0; k < s.later.size(); ++k) {
    EXPECT_NEAR(s.errors[k], 0.5, 1e-12) << k;
    EXPECT_NEAR(s.later[k].error, 0.5, 1e-12) << k;
    EXPECT_TRUE((s.later[k].estimate - at(w, wps[k + 1].t)).norm() < 1e-12) << k;
    // The oracle's dead reckoning starts at the first waypoint: offset as the waypoints are,
    // it meets them (rotation 0).
    EXPECT_NEAR(s.oracle_errors[k], 0.0, 1e-12) << k;
  }
  EXPECT_NEAR(s.oracle_rotation, 0.0, 1e-12);
  const ErrorFigures f = errorFigures(s.errors);
  EXPECT_EQ(f.n, 6u);
  EXPECT_NEAR(f.median, 0.5, 1e-12);
  EXPECT_NEAR(f.max, 0.5, 1e-12);
  EXPECT_TRUE(s.smoothed_errors.empty());
}

// The waypoints are the walk turned by 40 degrees about its start and moved to (50, 20): the
// estimate (not turned) is off by the chord of each point's turn, 2 r sin(20 deg); the oracle's
// rotation is 40 degrees (on its half-degree grid) and its errors vanish.
TEST(WaypointScoring, TheOracleUndoesAGridRotation) {
  const Walk w = lWalk();
  const double a = 40.0 * M_PI / 180.0;
  const Eigen::Vector2d c(50.0, 20.0);
  auto turned = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(c.x() + std::cos(a) * p.x() - std::sin(a) * p.y(),
                           c.y() + std::sin(a) * p.x() + std::cos(a) * p.y());
  };
  std::vector<Waypoint> wps;
  for (double t : {10.0, 12.0, 14.5, 17.0, 21.0}) {
    const Eigen::Vector2d p = turned(at(w, t));
    wps.push_back({t, p.x(), p.y()});
  }
  RunTracks tracks = tracksOf(w);
  // The estimate moved to the start as well: its error is the turn's chord alone.
  for (TrackPoint& p : tracks.estimate) {
    p.x += c.x();
    p.y += c.y();
  }
  const RunScore s = scoreRun(tracks, wps);
  ASSERT_EQ(s.errors.size(), 4u);
  EXPECT_NEAR(s.oracle_rotation, a, 1e-12);
  for (std::size_t k = 0; k < 4; ++k) {
    const double r = at(w, wps[k + 1].t).norm();
    EXPECT_NEAR(s.errors[k], 2.0 * r * std::sin(a / 2.0), 1e-9) << k;
    EXPECT_NEAR(s.oracle_errors[k], 0.0, 1e-9) << k;
  }
}

// The rule on its own: how far a time lies outside [10, 21] s, and whether it is scored (at most
// 1 s outside, the bound itself included).
TEST(WaypointScoring, TheSpanRuleScoresWithinOneSecondOutside) {
  EXPECT_EQ(kSpanTolerance, 1.0);
  const TimeSpan span{10.0, 21.0};
  EXPECT_EQ(span.outside(15.0), 0.0);
  EXPECT_EQ(span.outside(10.0), 0.0);
  EXPECT_EQ(span.outside(21.0), 0.0);
  EXPECT_DOUBLE_EQ(span.outside(9.75), -0.25);
  EXPECT_DOUBLE_EQ(span.outside(21.5), 0.5);
  EXPECT_TRUE(span.scores(9.0));
  EXPECT_TRUE(span.scores(22.0));
  EXPECT_FALSE(span.scores(8.99));
  EXPECT_FALSE(span.scores(22.01));
  // The first waypoint is the start whatever its time; of the later ones, 9.5 and 21.5 are held,
  // 8.5 and 30 are left out, each on its side.
  const SpanSplit split = splitBySpan({{5.0, 0.0, 0.0},
                                       {8.5, 1.0, 0.0},
                                       {9.5, 2.0, 0.0},
                                       {15.0, 3.0, 0.0},
                                       {21.5, 4.0, 0.0},
                                       {30.0, 5.0, 0.0}},
                                      span);
  ASSERT_EQ(split.scored.size(), 4u);
  EXPECT_EQ(split.scored[0].t, 5.0);
  EXPECT_EQ(split.scored[1].t, 9.5);
  EXPECT_EQ(split.scored[3].t, 21.5);
  EXPECT_EQ(split.held, 2u);
  ASSERT_EQ(split.before.size(), 1u);
  EXPECT_EQ(split.before[0].t, 8.5);
  ASSERT_EQ(split.after.size(), 1u);
  EXPECT_EQ(split.after[0].t, 30.0);
  EXPECT_EQ(spanText(split, span),
            "2 waypoints more than 1 s outside the recording's time span [10.000, 21.000] s not "
            "scored (1 before it, 1 after it): t = 8.500 t = 30.000; 2 within 1 s outside it "
            "scored with the track held at its ends");
  EXPECT_EQ(spanText(splitBySpan({{10.0, 0, 0}, {21.2, 0, 0}}, span), span),
            "1 within 1 s outside the recording's time span scored with the track held at its "
            "ends");
  EXPECT_EQ(spanText(splitBySpan({{10.0, 0, 0}, {20.0, 0, 0}}, span), span), "");
}

// Waypoints within 1 s outside [t_begin, t_end] are scored with the tracks held at their ends;
// further outside they are counted on their side and carry NaN; the scores and the oracle's fit
// take the scored ones only. The start outside the span is said (how far), and still the start.
TEST(WaypointScoring, WaypointsOutsideTheSpanAreHeldWithinOneSecondElseCounted) {
  const Walk w = lWalk();
  // The track starts at (0, 0) at 10 s and ends at (3.5, 3.5) at 20 s; the span is [10, 21].
  std::vector<Waypoint> wps{{8.0, 0.0, 0.0},  {8.5, 5.0, 5.0},  {9.8, 0.3, 0.4},  {12.0, 1.4, 0.0},
                            {18.0, 3.5, 2.8}, {21.5, 3.5, 4.5}, {22.0, 4.1, 3.5}, {30.0, 9.0, 9.0}};
  RunTracks tracks = tracksOf(w);
  tracks.smoothed = w.track;
  tracks.smoothed.back().y += 1.0;  // the smoothed track ends 1 m further north: (3.5, 4.5)
  const RunScore s = scoreRun(tracks, wps);
  EXPECT_DOUBLE_EQ(s.start_outside, -2.0);
  EXPECT_EQ(s.split.before.size(), 1u);
  EXPECT_EQ(s.split.after.size(), 1u);
  EXPECT_EQ(s.split.held, 3u);  // 9.8, 21.5, 22.0
  ASSERT_EQ(s.later.size(), 7u);
  const bool scored[] = {false, true, true, true, true, true, false};
  for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(s.later[k].scored, scored[k]) << k;
  EXPECT_TRUE(std::isnan(s.later[0].error));
  EXPECT_TRUE(std::isnan(s.later[0].oracle_error));
  EXPECT_TRUE(std::isnan(s.later[6].smoothed_error));
  EXPECT_DOUBLE_EQ(s.later[5].outside, 1.0);
  ASSERT_EQ(s.errors.size(), 5u);
  ASSERT_EQ(s.oracle_errors.size(), 5u);
  ASSERT_EQ(s.smoothed_errors.size(), 5u);
  // 9.8 s: held at the start (0, 0), (0.3, 0.4) is 0.5 m off; (1.4, 0) at 12 s is on the track;
  // at 18 s the track is at (3.5, 2.1), 0.7 m south; 21.5 s and 22 s: held at the end (3.5, 3.5),
  // 1 m and 0.6 m off.
  const double expected[] = {0.5, 0.0, 0.7, 1.0, 0.6};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(s.errors[k], expected[k], 1e-12) << k;
  EXPECT_NEAR(s.later[4].estimate.x(), 3.5, 1e-12);
  EXPECT_NEAR(s.later[4].estimate.y(), 3.5, 1e-12);
  // The smoothed track differs after 20 s only: held at (3.5, 4.5).
  const double smoothed[] = {0.5, 0.0, 0.7, 0.0, std::hypot(0.6, 1.0)};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(s.smoothed_errors[k], smoothed[k], 1e-12) << k;
  EXPECT_NEAR(s.later[3].smoothed.y(), 2.1, 1e-12);
}

TEST(WaypointScoring, NoOracleWithoutHeadingsAndBadInputRefused) {
  const Walk w = lWalk();
  RunTracks tracks = tracksOf(w);
  tracks.oracle = false;
  const RunScore s = scoreRun(tracks, {{10.0, 0.0, 0.0}, {12.0, 1.4, 0.0}});
  EXPECT_EQ(s.errors.size(), 1u);
  EXPECT_TRUE(s.oracle_errors.empty());
  EXPECT_TRUE(std::isnan(s.oracle_rotation));
  // One waypoint: the start, nothing scored.
  EXPECT_TRUE(scoreRun(tracksOf(w), {{10.0, 0.0, 0.0}}).errors.empty());
  EXPECT_THROW(scoreRun(tracksOf(w), {}), std::invalid_argument);
  RunTracks empty;
  EXPECT_THROW(scoreRun(empty, {{10.0, 0.0, 0.0}}), std::invalid_argument);
  try {
    scoreRun(tracksOf(w), {{10.0, 0.0, 0.0}, {14.0, 0.0, 0.0}, {13.0, 0.0, 0.0}});
    ADD_FAILURE() << "waypoints out of order accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint 3 is earlier than the one before it"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pdr_localization

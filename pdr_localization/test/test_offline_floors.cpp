// pdr_offline --barometer on the simulated two-floor walk (pdr_sim's two_floors: up the stairs
// of maps/exhibition_hall_2floors.bt and through a door of the upper floor that is a wall on the
// ground floor). The tools run as a user runs them (pdr_simulate, pdr_offline); the truth comes
// from the simulation's bag (truth/pose), the estimate from poses.csv and result.bag's floor.
// Figures: [ FIGURE ] lines.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Int32.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

const std::string kMap = std::string(PDR_MAPS_DIR) + "/exhibition_hall_2floors.bt";

std::string tempDir() {
  char name[] = "/tmp/pdr_offline_floors_XXXXXX";
  return mkdtemp(name);
}

// Exit status of the command; its stderr into *err.
int run(const std::string& cmd, std::string* err = nullptr) {
  const std::string log = tempDir() + "/stderr.txt";
  const int status = std::system((cmd + " > /dev/null 2> " + log).c_str());
  if (err) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::vector<std::string>> csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

struct Truth {
  std::vector<double> t, x, y, z;  // the pelvis's position over time (truth/pose)
  double end_x = 0.0, end_y = 0.0;
  // The position at time `at` (the nearest truth sample, 100 Hz).
  std::pair<double, double> at(double when) const {
    const auto it = std::lower_bound(t.begin(), t.end(), when);
    const std::size_t i = it == t.end() ? t.size() - 1 : static_cast<std::size_t>(it - t.begin());
    return {x[i], y[i]};
  }
};

Truth readTruth(const std::string& bag_path) {
  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  Truth truth;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("truth/pose"))) {
    const auto p = m.instantiate<geometry_msgs::PoseStamped>();
    truth.t.push_back(p->header.stamp.toSec());
    truth.x.push_back(p->pose.position.x);
    truth.y.push_back(p->pose.position.y);
    truth.z.push_back(p->pose.position.z);
    truth.end_x = p->pose.position.x;
    truth.end_y = p->pose.position.y;
  }
  return truth;
}

// The floor_tracker's documented model applied to the truth (FloorTracker's header): the
// altitude low-passed with a 2 s time constant at the barometer's 25 Hz, referenced to the first
// 5 s, a change declared once it has stayed above (direction +1) or below (-1) 3/4 of the 4 m
// storey for 2 s. The median of 5 samples delays a climb by 2 samples (0.08 s) on top.
double expectedSwitchTime(const Truth& truth, double direction = 1.0) {
  double ref = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < truth.t.size() && truth.t[i] - truth.t[0] <= 5.0; ++i) {
    ref += truth.z[i];
    ++n;
  }
  ref /= n;
  double smooth = 0.0, prev_t = truth.t[0], above_since = -1.0;
  for (std::size_t i = 0; i < truth.t.size(); i += 4) {  // 100 Hz truth, 25 Hz barometer
    const double t = truth.t[i];
    smooth += (1.0 - std::exp(-(t - prev_t) / 2.0)) * (truth.z[i] - ref - smooth);
    prev_t = t;
    if (direction * smooth > 3.0) {
      if (above_since < 0.0) above_since = t;
      if (t - above_since >= 2.0) return t + 0.08;
    } else {
      above_since = -1.0;
    }
  }
  return NAN;
}

struct OfflineRun {
  int status = -1;
  std::string err;
  double switch_t = NAN;  // the first floor change in result.bag (its floor topic)
  int last_floor = -1, poses_floor_1 = 0, rows = 0;
  double end_x = NAN, end_y = NAN;
};

// two_floors' start: the ground floor's corridor, facing west.
constexpr const char* kStartUp = "14,13.7,3.14159";

OfflineRun offline(const std::string& bag, const std::string& out, const std::string& extra,
                   const std::string& start = kStartUp) {
  OfflineRun r;
  r.status = run(std::string(PDR_OFFLINE_EXE) + " --input " + bag + " --out " + out + " --map " +
                     kMap + " --floor-bounds 0,4,8 --initial-pose " + start + " " + extra,
                 &r.err);
  if (r.status != 0) return r;
  const auto rows = csv(out + "/poses.csv");
  if (rows.size() < 2 || rows[0].back() != "floor") return r;
  r.rows = static_cast<int>(rows.size()) - 1;
  for (std::size_t k = 1; k < rows.size(); ++k) r.poses_floor_1 += rows[k].back() == "1";
  r.last_floor = std::stoi(rows.back().back());
  r.end_x = std::stod(rows.back()[1]);
  r.end_y = std::stod(rows.back()[2]);
  rosbag::Bag result(out + "/result.bag", rosbag::bagmode::Read);
  int first_floor = -1;
  for (const rosbag::MessageInstance& m : rosbag::View(result, rosbag::TopicQuery("floor"))) {
    const auto f = m.instantiate<std_msgs::Int32>();
    if (!f) continue;
    if (first_floor < 0) first_floor = f->data;
    if (f->data != first_floor && std::isnan(r.switch_t)) r.switch_t = m.getTime().toSec();
  }
  return r;
}

// The walk's bag (and its true steps, t,length,heading,x,y,z, in dir/truth.csv).
std::string simulate(const std::string& dir, int seed, const std::string& scenario = "two_floors") {
  const std::string bag = dir + "/walk.bag";
  EXPECT_EQ(run(std::string(PDR_SIMULATE_EXE) + " --scenario " + scenario + " --seed " +
                std::to_string(seed) + " --out " + bag + " --truth " + dir + "/truth.csv"),
            0);
  return bag;
}

// The step lengths on the stairs: the true steps that climb (end higher than the one before;
// with direction -1 lower) span [t0, t1]; the estimated steps (steps.csv) stamped within it,
// half a step's slack either side, against the true treads. Both means [m] and the counts.
struct StairSteps {
  double tread = 0.0, estimated = 0.0;
  int true_steps = 0, estimated_steps = 0;
};
StairSteps stairSteps(const std::string& truth_csv, const std::string& steps_csv,
                      double direction = 1.0) {
  StairSteps r;
  const auto truth = csv(truth_csv);
  double t0 = INFINITY, t1 = -INFINITY, prev_z = NAN, prev_t = 0.0;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const double t = std::stod(truth[k][0]), z = std::stod(truth[k][5]);
    if (direction * (z - prev_z) > 1e-6) {  // (false for the first step: NaN)
      t0 = std::min(t0, prev_t);
      t1 = std::max(t1, t);
      r.tread += std::stod(truth[k][1]);
      ++r.true_steps;
    }
    prev_z = z;
    prev_t = t;
  }
  const auto steps = csv(steps_csv);
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const double t = std::stod(steps[k][0]);
    if (t < t0 - 0.3 || t > t1 + 0.3) continue;
    r.estimated += std::stod(steps[k][1]);
    ++r.estimated_steps;
  }
  r.tread /= std::max(1, r.true_steps);
  r.estimated /= std::max(1, r.estimated_steps);
  return r;
}

// pdr_offline's summary: "N steps climbing".
int climbingSteps(const std::string& err) {
  const std::size_t at = err.find(" steps climbing");
  if (at == std::string::npos) return -1;
  std::size_t begin = at;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(err[begin - 1]))) --begin;
  return begin < at ? std::stoi(err.substr(begin, at - begin)) : -1;
}

// Tolerance of the switch time: 0.5 s. The pressure noise (1 Pa = 8.5 cm a sample) low-passed
// at 2 s leaves ~1.5 cm on the altitude, which at the 3 m crossing (the smoothed altitude rises
// at ~0.2 m/s there) moves it by < 0.1 s; quantisation, drift (10 Pa/h) and the pressure's
// reference are of the same order or smaller; the rest is margin.
// Final error: at most 1.5 m. The walk ends with 8.3 m north through the upper floor's door into
// a room that bounds the estimate sideways only, and the fuzzy step model makes the simulated
// level steps 11 % short (0.62 m against 0.70 m on this walk): ~0.9 m along the leg; 1.5 m
// leaves the filter's spread. Without the barometer the filter stays on the ground floor's map,
// where the door is a wall: its error is printed beside (and must be larger).
TEST(OfflineFloors, BarometerSwitchesToTheUpperFloorWhenTheTruthSays) {
  for (int seed : {1, 2, 3}) {
    const std::string dir = tempDir();
    const std::string bag = simulate(dir, seed);
    const Truth truth = readTruth(bag);
    const double expected = expectedSwitchTime(truth);
    ASSERT_FALSE(std::isnan(expected));
    const OfflineRun with = offline(bag, dir + "/with", "--barometer --seed 1");
    ASSERT_EQ(with.status, 0) << with.err;
    const OfflineRun keep = offline(bag, dir + "/keep", "--barometer --map-switch keep --seed 1");
    ASSERT_EQ(keep.status, 0) << keep.err;
    const OfflineRun without = offline(bag, dir + "/without", "--seed 1");
    ASSERT_EQ(without.status, 0) << without.err;
    // The steps on the stairs taken at the level-walking model's word (climb_detector.h off).
    const OfflineRun narrow =
        offline(bag, dir + "/narrow", "--barometer --climb-length-sigma 0 --seed 1");
    ASSERT_EQ(narrow.status, 0) << narrow.err;
    auto error = [&](const OfflineRun& r) {
      return std::hypot(r.end_x - truth.end_x, r.end_y - truth.end_y);
    };
    std::printf(
        "[ FIGURE ] two_floors seed %d: floor switch at %.2f s, expected %.2f s (truth at 3 m "
        "+ the tracker's lags): %+.2f s; final error on the upper floor %.2f m with "
        "--barometer (--map-switch keep: %.2f m), %.2f m without (stays on floor 0)\n",
        seed, with.switch_t, expected, with.switch_t - expected, error(with), error(keep),
        error(without));
    // What the step model makes of the stairs (a figure: README "Floors offline").
    const StairSteps stairs = stairSteps(dir + "/truth.csv", dir + "/with/steps.csv");
    std::printf(
        "[ FIGURE ] two_floors seed %d stairs: %d steps estimated for %d true ones, mean length "
        "%.3f m against the mean tread %.3f m (%+.0f %%)\n",
        seed, stairs.estimated_steps, stairs.true_steps, stairs.estimated, stairs.tread,
        100.0 * (stairs.estimated / stairs.tread - 1.0));
    const int climbing = climbingSteps(with.err), climbing_off = climbingSteps(narrow.err);
    std::printf(
        "[ FIGURE ] two_floors seed %d stairs: %d steps climbing by the barometer (length sigma "
        "widened), %d true steps climb; final error %.2f m, %.2f m with --climb-length-sigma 0 "
        "(keep: %.2f m)\n",
        seed, climbing, stairs.true_steps, error(with), error(narrow), error(keep));
    EXPECT_LE(std::abs(stairs.estimated_steps - stairs.true_steps), 2) << "seed " << seed;
    // The 2 s slope lags the climb by about a second: a step or two at either end of each flight
    // falls on the other side; no level step counts (the level's slopes stay under 0.05 m/s).
    EXPECT_LE(std::abs(climbing - stairs.true_steps), 4) << "seed " << seed;
    EXPECT_EQ(climbing_off, 0);
    // The stairwell's walls, not the model's overlong stairs steps, place the walker upstairs.
    EXPECT_LT(error(with), error(narrow)) << "seed " << seed;
    EXPECT_NEAR(with.switch_t, expected, 0.5) << "seed " << seed;
    EXPECT_NEAR(keep.switch_t, with.switch_t, 1e-6) << "the tracker does not depend on the filter";
    EXPECT_EQ(with.last_floor, 1);
    EXPECT_EQ(keep.last_floor, 1);
    EXPECT_EQ(without.last_floor, 0);
    EXPECT_EQ(without.poses_floor_1, 0);
    EXPECT_LT(error(with), 1.5) << "seed " << seed;
    EXPECT_LT(error(with), error(without)) << "seed " << seed;
    std::filesystem::remove_all(dir);
  }
}

// two_floors walked back (pdr_sim's two_floors_down): from the upper floor's room down the same
// stairs and east along the ground floor's corridor, started on floor 1. The tracker goes down
// at its model's time (the smoothed altitude 3 m below the start level for 2 s), the steps that
// descend are widened as those that climb (within 4: the slope's lag), and the filter ends on
// the ground floor. Final error: at most 3 m. The last 13 m go east along the corridor, bounded
// sideways only, starting about 2.5 m ahead of the walker (the level steps 11 % short, a scale
// the corridors never taught the cloud; keep carries the scale the stairs biased short, which
// here lets the walker catch up: doc/map_switch.md); measured 1.96-2.01 m.
// Without the barometer the filter stays on floor 1, whose gallery lies over the corridor: its
// error is printed, not compared (the plan does not tell the floors apart there).
TEST(OfflineFloors, BarometerFollowsTheStairsDown) {
  for (int seed : {1, 2, 3}) {
    const std::string dir = tempDir();
    const std::string bag = simulate(dir, seed, "two_floors_down");
    const Truth truth = readTruth(bag);
    const double expected = expectedSwitchTime(truth, -1.0);
    ASSERT_FALSE(std::isnan(expected));
    const std::string start = "15,21,-1.5708";
    const OfflineRun with = offline(bag, dir + "/with", "--floor 1 --barometer --seed 1", start);
    ASSERT_EQ(with.status, 0) << with.err;
    const OfflineRun narrow = offline(
        bag, dir + "/narrow", "--floor 1 --barometer --climb-length-sigma 0 --seed 1", start);
    ASSERT_EQ(narrow.status, 0) << narrow.err;
    const OfflineRun without = offline(bag, dir + "/without", "--floor 1 --seed 1", start);
    ASSERT_EQ(without.status, 0) << without.err;
    auto error = [&](const OfflineRun& r) {
      return std::hypot(r.end_x - truth.end_x, r.end_y - truth.end_y);
    };
    const StairSteps stairs = stairSteps(dir + "/truth.csv", dir + "/with/steps.csv", -1.0);
    const int widened = climbingSteps(with.err);
    std::printf(
        "[ FIGURE ] two_floors_down seed %d: floor switch at %.2f s, expected %.2f s: %+.2f s; "
        "%d steps widened, %d true steps descend (estimated %.3f m against %.3f m, %+.0f %%); "
        "final error on the ground floor %.2f m (%.2f m with --climb-length-sigma 0), %.2f m "
        "without --barometer (stays on floor 1)\n",
        seed, with.switch_t, expected, with.switch_t - expected, widened, stairs.true_steps,
        stairs.estimated, stairs.tread, 100.0 * (stairs.estimated / stairs.tread - 1.0),
        error(with), error(narrow), error(without));
    EXPECT_NEAR(with.switch_t, expected, 0.5) << "seed " << seed;
    EXPECT_EQ(with.last_floor, 0);
    EXPECT_EQ(without.last_floor, 1);
    EXPECT_LE(std::abs(widened - stairs.true_steps), 4) << "seed " << seed;
    EXPECT_EQ(climbingSteps(narrow.err), 0);
    EXPECT_LT(error(with), 3.0) << "seed " << seed;
    std::filesystem::remove_all(dir);
  }
}

// Mean distance [m] of a track's rows (t, x, y, ...) on `floor` (the last column) from the truth
// at their stamps; *n: the rows counted.
double meanError(const std::vector<std::vector<std::string>>& rows, const Truth& truth, int floor,
                 int* n) {
  double sum = 0.0;
  *n = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (std::stoi(rows[k].back()) != floor) continue;
    const auto [x, y] = truth.at(std::stod(rows[k][0]));
    sum += std::hypot(std::stod(rows[k][1]) - x, std::stod(rows[k][2]) - y);
    ++*n;
  }
  return *n > 0 ? sum / *n : NAN;
}

// --smooth with --barometer: smoothed.csv has poses.csv's rows (the start, then a row per step,
// the same stamps) and their floors, with either map switch (keep: the lineage goes on through
// the switch; redraw: the track before is smoothed on its own up to the switch, StepStamps::
// redrawn), and poses.csv is the run's without --smooth (the lineage changes no draw). Final
// error with redraw (the default): at most 1.5 m, as the causal one (above): the track's last
// point is the weighted mean of the same particles that the causal estimate averages (its main
// cluster), all through the upper floor's door, so the same leg's 11 % short steps and the
// room's sideways bounds hold it. keep's final error is printed, not bounded (neither is its
// causal one above: the step scale learned on the stairs is carried onto level walking, README
// "Floors offline"). Printed beside: both tracks' mean error over the poses on each floor (no
// bound: the smoother's gain there depends on what the walls tell, and on floor 0 it is a loss
// on this walk, see README).
TEST(OfflineFloors, SmoothedTrackFollowsTheFloorChange) {
  for (int seed : {1, 2, 3}) {
    const std::string dir = tempDir();
    const std::string bag = simulate(dir, seed);
    const Truth truth = readTruth(bag);
    for (const char* mode : {"redraw", "keep"}) {
      const std::string out = dir + "/" + mode;
      const OfflineRun r =
          offline(bag, out, std::string("--barometer --smooth --seed 1 --map-switch ") + mode);
      ASSERT_EQ(r.status, 0) << r.err;
      ASSERT_EQ(r.last_floor, 1) << mode;
      const auto poses = csv(out + "/poses.csv"), smoothed = csv(out + "/smoothed.csv");
      ASSERT_EQ(smoothed.front(), (std::vector<std::string>{"t", "x", "y", "yaw", "floor"}));
      ASSERT_EQ(smoothed.size(), poses.size()) << mode << ": a row per pose";
      for (std::size_t k = 1; k < poses.size(); ++k) {
        ASSERT_EQ(smoothed[k].size(), 5u);
        EXPECT_EQ(smoothed[k][0], poses[k][0]) << mode << " row " << k << ": the same stamps";
        EXPECT_EQ(smoothed[k][4], poses[k][7]) << mode << " row " << k << ": the same floor";
      }
      // The lineage changes no draw: poses.csv is that of the run without --smooth.
      const OfflineRun plain =
          offline(bag, out + "_plain", std::string("--barometer --seed 1 --map-switch ") + mode);
      ASSERT_EQ(plain.status, 0) << plain.err;
      EXPECT_EQ(csv(out + "_plain/poses.csv"), poses) << mode;
      const double causal = std::hypot(r.end_x - truth.end_x, r.end_y - truth.end_y);
      const double smooth = std::hypot(std::stod(smoothed.back()[1]) - truth.end_x,
                                       std::stod(smoothed.back()[2]) - truth.end_y);
      int n0 = 0, n1 = 0;
      const double causal0 = meanError(poses, truth, 0, &n0),
                   causal1 = meanError(poses, truth, 1, &n1);
      const double smooth0 = meanError(smoothed, truth, 0, &n0),
                   smooth1 = meanError(smoothed, truth, 1, &n1);
      // The largest jump between consecutive smoothed poses (the stitch of a redraw among them).
      double jump = 0.0;
      for (std::size_t k = 2; k < smoothed.size(); ++k) {
        jump =
            std::max(jump, std::hypot(std::stod(smoothed[k][1]) - std::stod(smoothed[k - 1][1]),
                                      std::stod(smoothed[k][2]) - std::stod(smoothed[k - 1][2])));
      }
      std::printf(
          "[ FIGURE ] two_floors seed %d --barometer --map-switch %s --smooth: final error on the "
          "upper floor %.2f m smoothed, %.2f m causal; mean error floor 0 (%d poses) %.2f m "
          "smoothed, %.2f m causal; floor 1 (%d poses) %.2f m smoothed, %.2f m causal; largest "
          "step of the smoothed track %.2f m\n",
          seed, mode, smooth, causal, n0, smooth0, causal0, n1, smooth1, causal1, jump);
      if (std::string(mode) == "redraw") {
        EXPECT_LT(smooth, 1.5) << mode << " seed " << seed;
      }
    }
    std::filesystem::remove_all(dir);
  }
}

// The walk as a user's own CSV files (the IMU in one, the barometer at its own stamps in another,
// in hPa as phone apps write it; every value printed to the last bit) gives what the bag gives:
// the same poses.csv, floor column included.
TEST(OfflineFloors, ACsvWithAPressureFileFollowsFloorsAsTheBagDoes) {
  const std::string dir = tempDir();
  const std::string bag = simulate(dir, 1);
  const std::string imu_csv = dir + "/imu.csv", pressure_csv = dir + "/pressure.csv";
  {
    rosbag::Bag in(bag, rosbag::bagmode::Read);
    std::FILE* imu = std::fopen(imu_csv.c_str(), "w");
    std::FILE* baro = std::fopen(pressure_csv.c_str(), "w");
    ASSERT_TRUE(imu && baro);
    std::fprintf(imu, "t,ax,ay,az,gx,gy,gz\n");
    std::fprintf(baro, "t,p\n");
    int pressures = 0;
    for (const rosbag::MessageInstance& m : rosbag::View(in)) {
      if (const auto s = m.instantiate<sensor_msgs::Imu>(); s && m.getTopic() == "imu/data_raw") {
        std::fprintf(imu, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s->header.stamp.toSec(),
                     s->linear_acceleration.x, s->linear_acceleration.y, s->linear_acceleration.z,
                     s->angular_velocity.x, s->angular_velocity.y, s->angular_velocity.z);
      } else if (const auto p = m.instantiate<sensor_msgs::FluidPressure>()) {
        std::fprintf(baro, "%.17g,%.17g\n", p->header.stamp.toSec(), p->fluid_pressure / 100.0);
        ++pressures;
      }
    }
    std::fclose(imu);
    std::fclose(baro);
    ASSERT_GT(pressures, 1000);
  }
  const OfflineRun from_bag = offline(bag, dir + "/bag", "--barometer --seed 1");
  ASSERT_EQ(from_bag.status, 0) << from_bag.err;
  const OfflineRun from_csv =
      offline(imu_csv, dir + "/csv",
              "--format csv --pressure-file " + pressure_csv + " --barometer --seed 1");
  ASSERT_EQ(from_csv.status, 0) << from_csv.err;
  EXPECT_EQ(from_csv.last_floor, 1);
  EXPECT_GT(from_csv.poses_floor_1, 0);
  const auto a = csv(dir + "/bag/poses.csv"), b = csv(dir + "/csv/poses.csv");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << "poses.csv row " << k;
  std::printf(
      "[ FIGURE ] two_floors seed 1 from CSV files (--pressure-file, hPa): %d poses, %d on "
      "floor 1, equal to the bag's\n",
      from_csv.rows, from_csv.poses_floor_1);
  // A CSV without any pressure is refused, naming the input.
  std::string err;
  EXPECT_EQ(run(std::string(PDR_OFFLINE_EXE) + " --input " + imu_csv + " --format csv --out " +
                    dir + "/o --barometer --map " + kMap + " --floor-bounds 0,4,8",
                &err),
            1);
  EXPECT_NE(err.find(imu_csv + ": no pressure (--barometer needs a p column or --pressure-file)"),
            std::string::npos)
      << err;
  std::filesystem::remove_all(dir);
}

TEST(OfflineFloors, BadCombinationsAreRefusedNamingTheOptionOrTopic) {
  const std::string dir = tempDir();
  std::string err;
  const std::string bag = simulate(dir, 1);
  // A map_server map has no floors.
  EXPECT_EQ(run(std::string(PDR_OFFLINE_EXE) + " --input " + bag + " --out " + dir +
                    "/o --barometer --map " + PDR_MAPS_DIR + "/exhibition_hall.yaml",
                &err),
            2);
  EXPECT_NE(err.find("--barometer needs an OctoMap --map"), std::string::npos) << err;
  EXPECT_EQ(
      run(std::string(PDR_OFFLINE_EXE) + " --input " + bag + " --out " + dir + "/o --barometer",
          &err),
      2);
  EXPECT_NE(err.find("--barometer needs an OctoMap --map"), std::string::npos) << err;
  // The stairs' widening reads the climb from the pressure.
  EXPECT_EQ(run(std::string(PDR_OFFLINE_EXE) + " --input " + bag + " --out " + dir + "/o --map " +
                    kMap + " --floor-bounds 0,4,8 --climb-length-sigma 0.5",
                &err),
            2);
  EXPECT_NE(err.find("--climb-length-sigma needs --barometer"), std::string::npos) << err;
  EXPECT_EQ(run(std::string(PDR_OFFLINE_EXE) + " --input " + bag + " --out " + dir + "/o --map " +
                    kMap + " --floor-bounds 0,4,8 --barometer --climb-length-sigma 11",
                &err),
            2);
  EXPECT_NE(err.find("--climb-length-sigma"), std::string::npos) << err;
  // A bag without the pressure (the loop scenario has no barometer).
  const std::string flat = dir + "/flat.bag";
  ASSERT_EQ(run(std::string(PDR_SIMULATE_EXE) + " --scenario straight_60cm --out " + flat), 0);
  EXPECT_EQ(run(std::string(PDR_OFFLINE_EXE) + " --input " + flat + " --out " + dir +
                    "/o --barometer --map " + kMap + " --floor-bounds 0,4,8",
                &err),
            1);
  EXPECT_NE(err.find("no sensor_msgs/FluidPressure on imu/pressure"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

}  // namespace

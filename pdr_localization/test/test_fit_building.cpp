// pdr_fit_building end to end on simulated phone walks written as a site-1 style dataset (the
// map frame a known rotation and scale of the simulation's), its input errors, pdr_offline
// --building's conflicts, and on a real site-1 walk (skipped without the dataset) --building
// against the same constants given as explicit options.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pdr_fusion/calibration/mag_offset_file.h"
#include "pdr_localization/io/building_yaml.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/motion_model.h"
#include "pdr_sim/simulation.h"
#include "tool_run.h"

namespace pdr_localization {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

// Runs `exe args`, stderr into *err; the exit status.
int run(const std::string& exe, const std::string& args, std::string* err = nullptr) {
  const std::string path = ::testing::TempDir() + "fit_building_stderr.txt";
  const int status = std::system((exe + " " + args + " >/dev/null 2>" + path).c_str());
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  if (err) *err = text.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class FitBuilding : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fit_building_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A simulated handheld phone walk (no sensor errors but the magnetometer's field, the earth's:
// horizontal towards the simulation's +y), route `route` from the origin.
pdr_sim::SimulationResult phoneWalk(const std::vector<Eigen::Vector2d>& route, std::uint64_t seed) {
  pdr_sim::Scenario sc;
  sc.mounting = pdr_sim::Mounting::handheld();
  sc.sensor = pdr_sim::SensorParams::ideal();
  for (const Eigen::Vector2d& p : route) {
    pdr_sim::Waypoint w;
    w.to = p;
    sc.route.push_back(w);
  }
  return pdr_sim::simulate(sc, seed);
}

// Writes the walk as DIR/traces/<id>.imu.csv (site-1 columns, field in uT, `hard_iron` [uT] the
// phone's own field added to it) and <id>.waypoints.csv: the walk's start and every 8th true step
// end, in a map frame that is the simulation's turned by `rotation`, scaled by `scale` and shifted
// by (40, 20) m.
void writeWalk(const fs::path& dir, const std::string& id, const pdr_sim::SimulationResult& sim,
               double rotation, double scale,
               const Eigen::Vector3d& hard_iron = Eigen::Vector3d::Zero()) {
  fs::create_directories(dir / "traces");
  const double t0 = sim.scenario.start_time;
  {
    std::ofstream out(dir / "traces" / (id + ".imu.csv"));
    out.precision(12);
    out << "t,ax,ay,az,gx,gy,gz,mx,my,mz\n";
    for (const auto& s : sim.samples) {
      const Eigen::Vector3d m = s.mag * 1e6 + hard_iron;
      out << t0 + s.t << ',' << s.accel.x() << ',' << s.accel.y() << ',' << s.accel.z() << ','
          << s.gyro.x() << ',' << s.gyro.y() << ',' << s.gyro.z() << ',' << m.x() << ',' << m.y()
          << ',' << m.z() << '\n';
    }
  }
  std::ofstream out(dir / "traces" / (id + ".waypoints.csv"));
  out.precision(12);
  out << "t,x,y\n";
  const double c = std::cos(rotation), s = std::sin(rotation);
  auto point = [&](double t, const Eigen::Vector2d& p) {
    out << t0 + t << ',' << 40.0 + scale * (c * p.x() - s * p.y()) << ','
        << 20.0 + scale * (s * p.x() + c * p.y()) << '\n';
  };
  point(sim.steps.front().t - sim.steps.front().duration, sim.scenario.start);
  for (std::size_t k = 8; k < sim.steps.size(); k += 8)
    point(sim.steps[k].t, sim.steps[k].position);
}

// Three walks of different shapes; the simulations. With `hard_iron`, walk k's phone adds
// (k + 1) * hard_iron [uT] to its field (three phones).
std::vector<pdr_sim::SimulationResult> writeDataset(
    const fs::path& dir, double rotation, double scale,
    const Eigen::Vector3d& hard_iron = Eigen::Vector3d::Zero()) {
  const std::vector<std::vector<Eigen::Vector2d>> routes = {
      {{15, 0}, {15, 10}, {3, 10}}, {{0, 12}, {-10, 12}, {-10, 25}}, {{10, 8}, {20, 0}, {30, 8}}};
  std::vector<pdr_sim::SimulationResult> sims;
  for (std::size_t k = 0; k < routes.size(); ++k) {
    sims.push_back(phoneWalk(routes[k], 11 + k));
    writeWalk(dir, "walk" + std::to_string(k), sims.back(), rotation, scale,
              static_cast<double>(k + 1) * hard_iron);
  }
  return sims;
}

// The same walk as an Indoor Location Competition trace (Unix ms stamps from `t0_ms`; the
// surveyed points of writeWalk as TYPE_WAYPOINT lines at their times, in time order with the
// samples).
void writeTrace(const fs::path& path, const fs::path& waypoints_csv,
                const pdr_sim::SimulationResult& sim, long long t0_ms) {
  const std::vector<Waypoint> wps = io::readWaypointCsv(waypoints_csv.string());
  std::ofstream out(path);
  out.precision(9);
  out << "#\tSiteID:test\n";
  std::size_t next = 0;
  for (const auto& s : sim.samples) {
    const long long ms = t0_ms + std::llround(s.t * 1000.0);
    const double t = sim.scenario.start_time + s.t;
    for (; next < wps.size() && wps[next].t <= t + 1e-9; ++next)
      out << t0_ms + std::llround((wps[next].t - sim.scenario.start_time) * 1000.0)
          << "\tTYPE_WAYPOINT\t" << wps[next].x << '\t' << wps[next].y << '\n';
    out << ms << "\tTYPE_ACCELEROMETER\t" << s.accel.x() << '\t' << s.accel.y() << '\t'
        << s.accel.z() << "\t3\n";
    out << ms << "\tTYPE_GYROSCOPE\t" << s.gyro.x() << '\t' << s.gyro.y() << '\t' << s.gyro.z()
        << "\t3\n";
    out << ms << "\tTYPE_MAGNETIC_FIELD\t" << s.mag.x() * 1e6 << '\t' << s.mag.y() * 1e6 << '\t'
        << s.mag.z() * 1e6 << "\t3\n";
  }
}

const std::string kFit = PDR_FIT_BUILDING_EXE;
const std::string kOffline = PDR_OFFLINE_EXE;

TEST_F(FitBuilding, RecoversTheMapRotationFieldAndScale) {
  const double rotation = 35.0 * kDeg;
  writeDataset(dir_ / "a", rotation, 1.0);
  writeDataset(dir_ / "b", rotation, 1.3);  // the same walks on a plan drawn 1.3 x larger
  std::string err;
  const std::string a = (dir_ / "a.yaml").string(), b = (dir_ / "b.yaml").string();
  ASSERT_EQ(run(kFit, "--dataset " + (dir_ / "a").string() + " --out " + a, &err), 0) << err;
  ASSERT_EQ(run(kFit, "--dataset " + (dir_ / "b").string() + " --out " + b, &err), 0) << err;
  const io::BuildingFile fa = io::readBuildingYaml(a), fb = io::readBuildingYaml(b);
  EXPECT_EQ(fa.constants.walks, 3u);
  EXPECT_EQ(fa.placement, "handheld");
  EXPECT_EQ(fa.step_method, "vertical_acceleration");
  EXPECT_EQ(fa.step_model, "kim");
  // The steps' headings are magnetic (ENU, the field north): the map is turned from them by the
  // rotation the dataset applied, and the field, the simulation's +y, lies at rotation + 90 deg.
  EXPECT_NEAR(fa.constants.heading_offset_mean, rotation, 3.0 * kDeg);
  ASSERT_TRUE(fa.has_field);
  EXPECT_EQ(fa.constants.field_walks, 3u);
  EXPECT_NEAR(fa.constants.mag_north_yaw, rotation + 90.0 * kDeg, 3.0 * kDeg);
  EXPECT_DOUBLE_EQ(fa.mag_sigma, 0.5);
  // A plan 1.3 x larger: K 1.3 x larger, the rotation the same.
  EXPECT_NEAR(fb.step_constant / fa.step_constant, 1.3, 1e-6);
  EXPECT_NEAR(fb.constants.heading_offset_mean, fa.constants.heading_offset_mean, 1e-9);
}

TEST_F(FitBuilding, TracesGiveTheDatasetsConstants) {
  const double rotation = -60.0 * kDeg;
  const auto sims = writeDataset(dir_ / "a", rotation, 1.0);
  std::string traces;
  for (std::size_t k = 0; k < sims.size(); ++k) {
    const std::string id = "walk" + std::to_string(k);
    const fs::path trace = dir_ / (id + ".txt");
    writeTrace(trace, dir_ / "a" / "traces" / (id + ".waypoints.csv"), sims[k], 1574572522000);
    traces += " --trace " + trace.string();
  }
  std::string err;
  const std::string a = (dir_ / "a.yaml").string(), b = (dir_ / "b.yaml").string();
  ASSERT_EQ(run(kFit, "--dataset " + (dir_ / "a").string() + " --out " + a, &err), 0) << err;
  ASSERT_EQ(run(kFit, traces + " --out " + b, &err), 0) << err;
  const io::BuildingFile fa = io::readBuildingYaml(a), fb = io::readBuildingYaml(b);
  EXPECT_EQ(fb.constants.walks, 3u);
  EXPECT_NEAR(fb.constants.heading_offset_mean, rotation, 3.0 * kDeg);
  // The same samples and points at another clock, 9 digits: the same constants but for rounding.
  EXPECT_NEAR(fb.constants.heading_offset_mean, fa.constants.heading_offset_mean, 0.6 * kDeg);
  EXPECT_NEAR(fb.constants.mag_north_yaw, fa.constants.mag_north_yaw, 0.6 * kDeg);
  EXPECT_NEAR(fb.step_constant / fa.step_constant, 1.0, 0.01);
  // A trace with one surveyed point.
  std::ofstream(dir_ / "one.txt") << "1574572522000\tTYPE_WAYPOINT\t1\t2\n"
                                     "1574572522010\tTYPE_ACCELEROMETER\t0\t0\t9.8\t3\n";
  EXPECT_EQ(run(kFit, traces + " --trace " + (dir_ / "one.txt").string() + " --out " + b, &err), 1);
  EXPECT_NE(err.find("one.txt: 1 TYPE_WAYPOINT lines, at least 2 needed"), std::string::npos)
      << err;
}

TEST_F(FitBuilding, LeftOutWalkStepsCoverItsTrueDistance) {
  const auto sims = writeDataset(dir_ / "a", 0.0, 1.0);
  const std::string yaml = (dir_ / "b.yaml").string();
  std::string err;
  ASSERT_EQ(
      run(kFit, "--dataset " + (dir_ / "a").string() + " --leave-out walk0 --out " + yaml, &err), 0)
      << err;
  EXPECT_EQ(io::readBuildingYaml(yaml).constants.walks, 2u);
  // --leave-one-out-dir writes the same file for each walk in one pass; --out from all walks.
  const fs::path loo = dir_ / "loo";
  ASSERT_EQ(run(kFit,
                "--dataset " + (dir_ / "a").string() + " --leave-one-out-dir " + loo.string() +
                    " --out " + (dir_ / "all.yaml").string(),
                &err),
            0)
      << err;
  EXPECT_EQ(readAll(loo / "walk0.yaml"), readAll(yaml));
  EXPECT_TRUE(fs::exists(loo / "walk1.yaml") && fs::exists(loo / "walk2.yaml"));
  EXPECT_EQ(io::readBuildingYaml((dir_ / "all.yaml").string()).constants.walks, 3u);
  // pdr_offline with the constants of the other two walks on walk0 (no map: dead reckoning).
  const fs::path out = dir_ / "run";
  ASSERT_EQ(run(kOffline,
                "--input " + (dir_ / "a" / "traces" / "walk0.imu.csv").string() + " --building " +
                    yaml + " --out " + out.string() + " --no-bag",
                &err),
            0)
      << err;
  const std::vector<Waypoint> wps =
      io::readWaypointCsv((dir_ / "a" / "traces" / "walk0.waypoints.csv").string());
  double stepped = 0.0;
  for (const StepInput& s : io::readStepCsv((out / "steps.csv").string()))
    if (s.t > wps.front().t && s.t <= wps.back().t) stepped += s.length;
  double walked = 0.0;  // the true steps' distance between the same points
  for (const auto& s : sims[0].steps) {
    const double t = sims[0].scenario.start_time + s.t;
    if (t > wps.front().t + 1e-6 && t <= wps.back().t + 1e-6) walked += s.length;
  }
  // Default Kim K would be a waist sensor's; the fitted one must get a phone's steps within 10 %.
  EXPECT_NEAR(stepped / walked, 1.0, 0.1) << stepped << " m stepped, " << walked << " m walked";
}

TEST_F(FitBuilding, BadInputsNameTheFile) {
  writeDataset(dir_ / "a", 0.0, 1.0);
  const fs::path traces = dir_ / "a" / "traces";
  const std::string args =
      "--dataset " + (dir_ / "a").string() + " --out " + (dir_ / "b.yaml").string();
  std::string err;
  // A surveyed point outside the recording (a clock in ms, say).
  const fs::path wp = traces / "walk1.waypoints.csv";
  const std::string good = [&] {
    std::ifstream in(wp);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  std::ofstream(wp) << "t,x,y\n100,0,0\n5e9,1,1\n";
  EXPECT_EQ(run(kFit, args, &err), 1);
  EXPECT_NE(
      err.find(
          "walk1.imu.csv: surveyed point 2 at t = 5000000000.000 s lies more than 1 s outside"),
      std::string::npos)
      << err;
  std::ofstream(wp) << "t,x,y\n100,0,0\n";
  EXPECT_EQ(run(kFit, args, &err), 1);
  EXPECT_NE(err.find("walk1.waypoints.csv: 1 surveyed points, at least 2 needed"),
            std::string::npos)
      << err;
  std::ofstream(wp) << "t,x\n100,0\n";
  EXPECT_EQ(run(kFit, args, &err), 1);
  EXPECT_NE(err.find("walk1.waypoints.csv: line 1: missing column 'y'"), std::string::npos) << err;
  fs::remove(wp);
  EXPECT_EQ(run(kFit, args, &err), 1);
  EXPECT_NE(err.find("walk1.waypoints.csv: missing"), std::string::npos) << err;
  std::ofstream(wp) << good;
  // A recording without a magnetometer.
  {
    std::ifstream in(traces / "walk2.imu.csv");
    std::ostringstream text;
    std::string line;
    while (std::getline(in, line)) {
      for (int k = 0; k < 3; ++k) line.erase(line.rfind(','));
      text << line << '\n';
    }
    in.close();
    std::ofstream(traces / "walk2.imu.csv") << text.str();
  }
  EXPECT_EQ(run(kFit, args, &err), 1);
  EXPECT_NE(err.find("walk2.imu.csv: no magnetometer"), std::string::npos) << err;
  // Argument errors: exit 2.
  // --out naming one of the --leave-one-out-dir files (written after it, over it).
  const std::string loo_out = (dir_ / "walk1.yaml").string();
  EXPECT_EQ(run(kFit,
                "--dataset " + (dir_ / "a").string() + " --leave-one-out-dir " + dir_.string() +
                    "/. --out " + loo_out,
                &err),
            2);
  EXPECT_NE(err.find("--out '" + loo_out + "' and --leave-one-out-dir's file for " +
                     (traces / "walk1.imu.csv").string() + " '" + dir_.string() +
                     "/./walk1.yaml' are one file"),
            std::string::npos)
      << err;
  EXPECT_EQ(run(kFit, args + " --leave-out walk9", &err), 2);
  EXPECT_NE(err.find("--leave-out 'walk9': no such walk"), std::string::npos) << err;
  EXPECT_EQ(run(kFit, args + " --step-model fuzzy", &err), 2);
  EXPECT_NE(err.find("'fuzzy' has no single constant"), std::string::npos) << err;
  EXPECT_EQ(run(kFit, "--dataset " + (dir_ / "a").string(), &err), 2);
  EXPECT_EQ(run(kFit, "--out x.yaml", &err), 2);
  fs::create_directories(dir_ / "empty" / "traces");
  EXPECT_EQ(run(kFit, "--dataset " + (dir_ / "empty").string() + " --out x.yaml", &err), 1);
  EXPECT_NE(err.find("traces: no <id>.imu.csv walk"), std::string::npos) << err;
}

TEST_F(FitBuilding, OfflineRefusesConflictsAndBadFiles) {
  const std::string yaml = (dir_ / "building.yaml").string();
  std::ofstream(yaml) << "walks: 3\nplacement: handheld\nstep_method: vertical_acceleration\n"
                         "step_model: kim\nstep_constant: 0.47\nstep_scale: 0.78\n"
                         "heading_offset_mean: 0.05\nheading_offset_sigma: 0.3\n"
                         "mag_north_yaw: 1.6\nmag_sigma: 0.5\n";
  const std::string base = "--input walk.csv --out " + (dir_ / "o").string() + " --building " +
                           yaml + " --map map.yaml ";
  const std::string file = "--building " + yaml;
  const std::pair<std::string, std::string> conflicts[] = {
      {"--heading-prior 0.1,0.2", "--heading-prior conflicts with " + file},
      {"--mag-observation 1,0.5", "--mag-observation conflicts with " + file},
      {"--step-model weinberg",
       "--step-model weinberg conflicts with " + file + " (its step_model: kim)"},
      {"--placement waist",
       "--placement waist conflicts with " + file + " (its placement: handheld)"},
      {"--method combined", "--method combined conflicts with " + file},
      {"--step-constant 0.5", "--step-constant conflicts with " + file},
      {"--walker-height 1.8", "--walker-height conflicts with " + file},
      {"--magnetometer --mag-gain 0.05", "--mag-gain conflicts with " + file}};
  std::string err;
  for (const auto& [option, message] : conflicts) {
    EXPECT_EQ(run(kOffline, base + option, &err), 2) << option;
    EXPECT_NE(err.find(message), std::string::npos) << err;
  }
  std::ofstream(yaml, std::ios::app) << "mag_sigma: 0.4\n";
  EXPECT_EQ(run(kOffline, base, &err), 1);
  EXPECT_NE(err.find(yaml + ": field 'mag_sigma' is given twice"), std::string::npos) << err;
}

// --mag-hard-iron walk: three phones each with its own field offset. Fitted as recorded, the
// field constant is off and differs from the clean phones'; with each walk's offset removed it is
// the clean one's, the file says how its walks were read, and pdr_offline --building reads its
// run the same way (the offset removed: the run's start heading is the clean walk's).
TEST_F(FitBuilding, HardIronWalkRemovesEachWalksOwnOffset) {
  const double rotation = 20.0 * kDeg;
  const Eigen::Vector3d hard_iron(6.0, -9.0, 3.0);  // [uT] walk k: (k + 1) times this
  writeDataset(dir_ / "clean", rotation, 1.0);
  writeDataset(dir_ / "phones", rotation, 1.0, hard_iron);
  const std::string clean = (dir_ / "clean.yaml").string(), raw = (dir_ / "raw.yaml").string(),
                    fixed = (dir_ / "fixed.yaml").string();
  std::string err;
  ASSERT_EQ(run(kFit, "--dataset " + (dir_ / "clean").string() + " --out " + clean, &err), 0)
      << err;
  ASSERT_EQ(run(kFit, "--dataset " + (dir_ / "phones").string() + " --out " + raw, &err), 0) << err;
  const testing::ToolRun r = testing::runTool(
      kFit, "--dataset " + (dir_ / "phones").string() + " --mag-hard-iron walk --out " + fixed);
  ASSERT_EQ(r.status, 0) << r.out;
  const io::BuildingFile fc = io::readBuildingYaml(clean), fr = io::readBuildingYaml(raw),
                         ff = io::readBuildingYaml(fixed);
  EXPECT_EQ(fc.mag_hard_iron, "none");
  EXPECT_EQ(ff.mag_hard_iron, "walk");
  ASSERT_TRUE(fc.has_field && fr.has_field && ff.has_field);
  auto deg = [](double a) { return std::abs(wrapAngle(a)) / kDeg; };
  // The offsets (6-27 uT against the earth's field) bend the field constants.
  EXPECT_GT(std::max(deg(fr.constants.mag_north_yaw - fc.constants.mag_north_yaw),
                     deg(fr.constants.heading_offset_mean - fc.constants.heading_offset_mean)),
            5.0);
  EXPECT_LT(deg(ff.constants.mag_north_yaw - fc.constants.mag_north_yaw), 1.0);
  EXPECT_LT(deg(ff.constants.heading_offset_mean - fc.constants.heading_offset_mean), 1.0);
  // Each walk's line names its offset: held flat, the phone's x and y are seen.
  for (int k = 0; k < 3; ++k) {
    const std::string line = r.out.substr(r.out.find("walk" + std::to_string(k) + ":"));
    double x = NAN, y = NAN, z = NAN;
    ASSERT_EQ(
        std::sscanf(line.c_str() + line.find("hard iron "), "hard iron %lf,%lf,%lf", &x, &y, &z), 3)
        << line;
    EXPECT_NEAR(x, (k + 1) * hard_iron.x(), 0.5) << line;
    EXPECT_NEAR(y, (k + 1) * hard_iron.y(), 0.5) << line;
  }
  // The run with the fitted file on the third phone's walk: its own offset fitted and removed
  // (the start heading the clean walk's), where the raw file's run keeps the bent one.
  const std::string walk = " --input " + (dir_ / "phones" / "traces" / "walk2.imu.csv").string();
  const std::string clean_walk =
      " --input " + (dir_ / "clean" / "traces" / "walk2.imu.csv").string();
  auto firstHeading = [&](const std::string& args, const std::string& out) {
    const testing::ToolRun o =
        testing::runTool(kOffline, args + " --no-bag --out " + (dir_ / out).string());
    EXPECT_EQ(o.status, 0) << o.out;
    const std::vector<StepInput> steps = io::readStepCsv((dir_ / out / "steps.csv").string());
    EXPECT_FALSE(steps.empty()) << o.out;
    return std::make_pair(steps.empty() ? NAN : steps.front().heading, o.out);
  };
  const auto [h_clean, out_clean] = firstHeading(clean_walk + " --building " + clean, "c");
  const auto [h_fixed, out_fixed] = firstHeading(walk + " --building " + fixed, "f");
  const auto [h_raw, out_raw] = firstHeading(walk + " --building " + raw, "r");
  const std::size_t said = out_fixed.find("--mag-hard-iron walk: offset ");
  ASSERT_NE(said, std::string::npos) << out_fixed;
  double x = NAN, y = NAN;
  ASSERT_EQ(std::sscanf(out_fixed.c_str() + said, "--mag-hard-iron walk: offset %lf,%lf", &x, &y),
            2);
  EXPECT_NEAR(x, 3 * hard_iron.x(), 0.5) << out_fixed;
  EXPECT_NEAR(y, 3 * hard_iron.y(), 0.5) << out_fixed;
  EXPECT_EQ(out_raw.find("--mag-hard-iron"), std::string::npos) << out_raw;
  EXPECT_LT(deg(h_fixed - h_clean), 1.0) << h_fixed << " " << h_clean;
  // The same offset known beforehand (--mag-offset, as the run printed it): no first pass, the
  // same start heading; against a file whose walks were read as recorded it is refused.
  char known[96];
  std::snprintf(known, sizeof known, " --mag-offset %.2f,%.2f,%.2f", 3 * hard_iron.x(),
                3 * hard_iron.y(), 3 * hard_iron.z());
  const auto [h_known, out_known] = firstHeading(walk + " --building " + fixed + known, "k");
  EXPECT_EQ(out_known.find("--mag-hard-iron walk: offset"), std::string::npos) << out_known;
  EXPECT_LT(deg(h_known - h_clean), 1.0) << h_known << " " << h_clean;
  // The fit kept in a file for the next run (--mag-offset-out, the nodes' parameter) and read
  // back (--mag-offset-file): the same start heading as the fit's own run.
  const std::string store = (dir_ / "store" / "phone.yaml").string();  // a new folder: made
  const auto [h_stored, out_stored] =
      firstHeading(walk + " --building " + fixed + " --mag-offset-out " + store, "o");
  EXPECT_NE(out_stored.find("--mag-offset-out " + store + ": "), std::string::npos) << out_stored;
  const Eigen::Vector3d stored = pdr_fusion::calibration::readMagOffsetFile(store).offset * 1e6;
  EXPECT_NEAR(stored.x(), x, 0.01) << out_stored;
  EXPECT_NEAR(stored.y(), y, 0.01) << out_stored;
  const auto [h_read, out_read] =
      firstHeading(walk + " --building " + fixed + " --mag-offset-file " + store, "i");
  EXPECT_EQ(out_read.find("--mag-hard-iron walk: offset"), std::string::npos) << out_read;
  EXPECT_NEAR(h_read, h_fixed, 1e-6);
  // The causal use: the run takes the store's offset, and the walk's own fit (a first pass for
  // the store alone) is added to the store after it.
  const auto [h_causal, out_causal] = firstHeading(
      walk + " --building " + fixed + " --mag-offset-file " + store + " --mag-offset-out " + store,
      "c2");
  EXPECT_NE(out_causal.find("for --mag-offset-out's store (the run takes --mag-offset's)"),
            std::string::npos)
      << out_causal;
  EXPECT_NEAR(h_causal, h_read, 1e-9);
  ASSERT_EQ(pdr_fusion::calibration::readMagOffsetFile(store).runs.size(), 2u) << out_causal;
  const auto [h_again, out_again] =
      firstHeading(walk + " --building " + fixed + " --mag-offset-out " + store, "o2");
  const pdr_fusion::calibration::MagOffsetFile three =
      pdr_fusion::calibration::readMagOffsetFile(store);
  ASSERT_EQ(three.runs.size(), 3u) << out_again;
  std::ofstream(store) << "heading:\n  mag_offset: [" << stored.x() * 1e-6 << ", "
                       << stored.y() * 1e-6 << ", " << stored.z() * 1e-6 << "]\n";
  EXPECT_EQ(
      run(kOffline, walk + " --building " + raw + " --mag-offset-out " + store + " --out x", &err),
      2);
  EXPECT_NE(err.find("--mag-offset-out writes the offset of --mag-hard-iron walk or running"),
            std::string::npos)
      << err;
  EXPECT_EQ(run(kOffline, walk + " --building " + raw + known + " --out x", &err), 2);
  EXPECT_NE(err.find("--mag-offset conflicts with --building " + raw + " (its mag_hard_iron: none"),
            std::string::npos)
      << err;
  EXPECT_GT(deg(h_raw - h_clean), 5.0) << h_raw << " " << h_clean;
  // An explicit option that reads the field otherwise than the file's walks were read.
  EXPECT_EQ(run(kOffline, walk + " --building " + fixed + " --mag-hard-iron none --out x", &err),
            2);
  EXPECT_NE(err.find("--mag-hard-iron none conflicts with --building " + fixed +
                     " (its mag_hard_iron: walk, how its walks' field was read)"),
            std::string::npos)
      << err;
  // The running estimate started from the known offset reads the field as the file's walks were
  // read (their offsets removed): accepted, the start heading the clean walk's; without a start
  // it is refused, saying what would make it consistent.
  const auto [h_walk_running, out_walk_running] =
      firstHeading(walk + " --building " + fixed + " --mag-hard-iron running" + known, "wr");
  EXPECT_LT(deg(h_walk_running - h_clean), 1.0) << out_walk_running;
  EXPECT_EQ(run(kOffline, walk + " --building " + fixed + " --mag-hard-iron running --out x", &err),
            2);
  EXPECT_NE(err.find("--mag-hard-iron running conflicts with --building " + fixed +
                     " (its mag_hard_iron: walk, how its walks' field was read; with a known "
                     "start, --mag-offset or --mag-offset-file, it is taken)"),
            std::string::npos)
      << err;
  EXPECT_EQ(run(kOffline, walk + " --building " + raw + " --mag-hard-iron walk --out x", &err), 2);
  EXPECT_NE(err.find("--mag-hard-iron walk conflicts with --building " + raw), std::string::npos)
      << err;
  // running: the pipeline's causal estimate, known once a walk has turned; the file says so and
  // pdr_offline --building takes it (a different explicit mode is refused).
  const std::string running = (dir_ / "running.yaml").string();
  ASSERT_EQ(
      run(kFit,
          "--dataset " + (dir_ / "phones").string() + " --mag-hard-iron running --out " + running,
          &err),
      0)
      << err;
  const io::BuildingFile fn = io::readBuildingYaml(running);
  EXPECT_EQ(fn.mag_hard_iron, "running");
  std::printf(
      "[ FIGURE ] three simulated phones with their own offsets: field map yaw %.2f deg "
      "as recorded, %.2f deg running estimate, %.2f deg each walk's own fit, %.2f deg "
      "clean\n",
      fr.constants.mag_north_yaw / kDeg, fn.constants.mag_north_yaw / kDeg,
      ff.constants.mag_north_yaw / kDeg, fc.constants.mag_north_yaw / kDeg);
  // Not asserted closer to the clean one: the start heading is read before the estimate is known
  // (uncorrected) and the later steps' field after it, so the two disagree by the offset's bend.
  EXPECT_EQ(run(kOffline, walk + " --building " + running + " --mag-hard-iron walk --out x", &err),
            2);
  EXPECT_NE(err.find("--mag-hard-iron walk conflicts with --building " + running +
                     " (its mag_hard_iron: running"),
            std::string::npos)
      << err;
  EXPECT_EQ(run(kOffline,
                walk + " --building " + running + " --no-bag --out " + (dir_ / "n").string(), &err),
            0)
      << err;
  // The running estimate started from the offset known beforehand: known from the first
  // sample, so the start heading is the clean walk's (read uncorrected without the start).
  const auto [h_started, out_started] = firstHeading(walk + " --building " + running + known, "s");
  const auto [h_unstarted, out_unstarted] = firstHeading(walk + " --building " + running, "u");
  EXPECT_NE(out_started.find("(known beforehand): the running estimate's start"), std::string::npos)
      << out_started;
  EXPECT_LT(deg(h_started - h_clean), 1.0) << h_started << " " << h_clean;
  EXPECT_GT(deg(h_unstarted - h_clean), 5.0) << h_unstarted << " " << h_clean;
  // The running estimate at the end of the walk (unstarted: its own, from the walk) added to
  // the store, which now holds two runs, the fit's and this one, and their median (the mean).
  const auto [h_end, out_end] =
      firstHeading(walk + " --building " + running + " --mag-offset-out " + store, "e");
  EXPECT_NE(out_end.find("the estimate at the end of"), std::string::npos) << out_end;
  const pdr_fusion::calibration::MagOffsetFile two =
      pdr_fusion::calibration::readMagOffsetFile(store);
  ASSERT_EQ(two.runs.size(), 2u) << out_end;
  EXPECT_NEAR(two.runs[0].x() * 1e6, stored.x(), 1e-4);
  const Eigen::Vector3d end = two.runs[1];
  EXPECT_NEAR(end.x(), 3 * hard_iron.x() * 1e-6, 0.5e-6) << out_end;
  EXPECT_NEAR(end.y(), 3 * hard_iron.y() * 1e-6, 0.5e-6) << out_end;
  EXPECT_LT((two.offset - 0.5 * (two.runs[0] + two.runs[1])).norm(), 1e-11);
  // A file there that is not a store is not overwritten.
  const std::string not_store = (dir_ / "not_store.yaml").string();
  std::ofstream(not_store) << "placement: handheld\n";
  EXPECT_EQ(
      run(kOffline, walk + " --building " + running + " --mag-offset-out " + not_store + " --out x",
          &err),
      2);
  EXPECT_NE(err.find("--mag-offset-out: " + not_store + ": field 'placement'"), std::string::npos)
      << err;
  EXPECT_EQ(
      run(kFit, "--dataset " + (dir_ / "phones").string() + " --mag-hard-iron on --out " + fixed,
          &err),
      2);
  EXPECT_NE(err.find("--mag-hard-iron 'on' is not none, walk or running"), std::string::npos)
      << err;
}

TEST_F(FitBuilding, Site1BuildingEqualsExplicitOptions) {
  const char* env = std::getenv("PDR_DATASETS_DIR");
  const std::string site =
      std::string(env && *env ? env : PDR_DATASETS_DIR) + "/indoor-location-site1-f1";
  if (!std::ifstream(site + "/map.yaml").good()) {
    std::printf("[ SKIP ] fit-building on site 1: %s/map.yaml is absent\n", site.c_str());
    GTEST_SKIP() << "dataset absent: " << site;
  }
  // The constants from four other walks of the floor (the 2nd to 5th trace ids in sorted order,
  // whichever the folder holds), the run on the first.
  const std::vector<std::string> ids = io::listTraceIds(site + "/traces", ".waypoints.csv");
  if (ids.size() < 5) {  // a property of the split read, not of the format
    std::printf("[ SKIP ] fit-building on site 1: %zu traces in %s/traces, 5 needed\n", ids.size(),
                site.c_str());
    GTEST_SKIP() << "fewer than 5 traces in " << site << "/traces";
  }
  fs::create_directories(dir_ / "survey" / "traces");
  for (std::size_t k = 1; k < 5; ++k)
    for (const char* suffix : {".imu.csv", ".waypoints.csv"})
      fs::copy_file(site + "/traces/" + ids[k] + suffix,
                    dir_ / "survey" / "traces" / (ids[k] + suffix));
  const std::string yaml = (dir_ / "building.yaml").string();
  std::string err;
  ASSERT_EQ(run(kFit, "--dataset " + (dir_ / "survey").string() + " --out " + yaml, &err), 0)
      << err;
  const io::BuildingFile b = io::readBuildingYaml(yaml);
  std::printf(
      "[ FIGURE ] site1 building.yaml from %zu walks: heading offset %.3f rad (sigma %.3f), field "
      "map yaw %.3f rad from %zu walks, step constant %.3f; run on trace %s\n",
      b.constants.walks, b.constants.heading_offset_mean, b.constants.heading_offset_sigma,
      b.constants.mag_north_yaw, b.constants.field_walks, b.step_constant, ids[0].c_str());
  ASSERT_TRUE(b.has_field);
  const std::vector<Waypoint> wps =
      io::readWaypointCsv(site + "/traces/" + ids[0] + ".waypoints.csv");
  char common[512];
  std::snprintf(common, sizeof common,
                "--input %s/traces/%s.imu.csv --map %s/map.yaml --flatten-alpha "
                "--initial-pose %.17g,%.17g --particles 500 --no-bag",
                site.c_str(), ids[0].c_str(), site.c_str(), wps.front().x, wps.front().y);
  ASSERT_EQ(run(kOffline,
                std::string(common) + " --building " + yaml + " --out " +
                    (dir_ / "with_building").string(),
                &err),
            0)
      << err;
  char explicit_options[512];
  std::snprintf(explicit_options, sizeof explicit_options,
                " --placement handheld --method vertical_acceleration --step-model kim "
                "--step-constant %.17g --magnetometer --mag-initial-yaw --mag-gain 0 "
                "--heading-prior %.17g,%.17g --mag-observation %.17g,%.17g",
                b.step_constant, b.constants.heading_offset_mean, b.constants.heading_offset_sigma,
                b.constants.mag_north_yaw, b.mag_sigma);
  ASSERT_EQ(
      run(kOffline,
          std::string(common) + explicit_options + " --out " + (dir_ / "explicit").string(), &err),
      0)
      << err;
  const std::string poses = readAll(dir_ / "with_building" / "poses.csv");
  EXPECT_GT(std::count(poses.begin(), poses.end(), '\n'), 10);
  EXPECT_EQ(poses, readAll(dir_ / "explicit" / "poses.csv"));
  EXPECT_EQ(readAll(dir_ / "with_building" / "steps.csv"),
            readAll(dir_ / "explicit" / "steps.csv"));
  // And the constants are not the defaults': the steps differ from Kim's default K.
  ASSERT_EQ(run(kOffline,
                std::string(common) +
                    " --placement handheld --step-model kim "
                    "--magnetometer --mag-initial-yaw --mag-gain 0 --out " +
                    (dir_ / "default_k").string(),
                &err),
            0)
      << err;
  EXPECT_NE(readAll(dir_ / "default_k" / "steps.csv"), readAll(dir_ / "explicit" / "steps.csv"));
}

}  // namespace
}  // namespace pdr_localization

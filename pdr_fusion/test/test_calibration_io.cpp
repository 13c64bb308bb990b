// The calibration YAML and the pdr_calibrate tool: written files load back, merge, fail with
// messages naming file and field, and the tool's YAML applied independently (u = T^-1 K^-1 (y-b)
// computed here from the raw YAML fields) reproduces the residual it states.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/LU>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include "calibration_synthetic.h"
#include "pdr_fusion/calibration/calibration_io.h"

namespace pdr_fusion {
namespace calibration {
namespace {

std::string tmpPath(const std::string& name) {
  return (::testing::TempDir().empty() ? std::string("/tmp/") : ::testing::TempDir()) +
         "pdr_calib_" + std::to_string(::getpid()) + "_" + name;
}

TriadCalibration sampleCalibration() {
  TriadCalibration c;
  c.model = testing::table1();
  c.scale_stddev = {1e-4, 2e-4, 3e-4};
  c.bias_stddev = {1e-3, 2e-3, 3e-3};
  c.nonorthogonality_stddev = {1e-5, 2e-5, 3e-5};
  c.residual_rms_before = 0.12345678901;
  c.residual_rms_after = 0.0012345678901;
  c.intervals_used = 17;
  c.reference = testing::kG;
  c.before_reference = "identity";
  return c;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CalibrationIo, WrittenSectionLoadsBackAndMerges) {
  const std::string path = tmpPath("merge.yaml");
  writeText(path, "other_tool:\n  keep: 5\n");
  const TriadCalibration c = sampleCalibration();
  ASSERT_TRUE(writeCalibrationSection(path, "accelerometer", c, {"static poses", "m/s^2"}).ok());
  TriadCalibration g = c;
  g.model = testing::table2();
  ASSERT_TRUE(writeCalibrationSection(path, "gyroscope", g, {"turntable", "rad/s"}).ok());
  // Rewriting the accelerometer keeps the gyroscope and the foreign section.
  ASSERT_TRUE(writeCalibrationSection(path, "accelerometer", c, {"static poses", "m/s^2"}).ok());
  const auto a = loadCalibrationSection(path, "accelerometer");
  const auto b = loadCalibrationSection(path, "gyroscope");
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_LT((a.value().scale - c.model.scale).norm(), 1e-11);
  EXPECT_LT((a.value().bias - c.model.bias).norm(), 1e-11);
  EXPECT_LT((a.value().nonorthogonality - c.model.nonorthogonality).norm(), 1e-11);
  EXPECT_LT((b.value().scale - g.model.scale).norm(), 1e-11);
  const YAML::Node root = YAML::LoadFile(path);
  EXPECT_EQ(root["other_tool"]["keep"].as<int>(), 5);
  EXPECT_EQ(root["accelerometer"]["intervals_used"].as<int>(), 17);
  EXPECT_NEAR(root["accelerometer"]["residual_rms_after"].as<double>(), 0.0012345678901, 1e-14);
  EXPECT_EQ(root["accelerometer"]["scale_stddev"].size(), 3u);
  std::remove(path.c_str());
}

// The section is written to PATH.tmp and renamed over PATH: a write that fails (a full disk,
// here the temporary file is /dev/full) must leave the old file as it was and name the file.
TEST(CalibrationIo, AFailedWriteLeavesTheOldFile) {
  if (!std::ifstream("/dev/full").good()) GTEST_SKIP() << "no /dev/full on this machine";
  const std::string path = tmpPath("full.yaml");
  const TriadCalibration c = sampleCalibration();
  ASSERT_TRUE(writeCalibrationSection(path, "accelerometer", c, {"static poses", "m/s^2"}).ok());
  std::ifstream before_in(path);
  const std::string before((std::istreambuf_iterator<char>(before_in)), {});
  std::remove((path + ".tmp").c_str());
  ASSERT_EQ(::symlink("/dev/full", (path + ".tmp").c_str()), 0);
  TriadCalibration g = c;
  g.model = testing::table2();
  const auto r = writeCalibrationSection(path, "gyroscope", g, {"turntable", "rad/s"});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(path), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("failed"), std::string::npos) << r.error().message;
  std::ifstream after_in(path);
  const std::string after((std::istreambuf_iterator<char>(after_in)), {});
  EXPECT_EQ(after, before);
  std::remove((path + ".tmp").c_str());
  std::remove(path.c_str());
}

TEST(CalibrationIo, LoaderErrorsNameFileAndField) {
  const std::string path = tmpPath("bad.yaml");
  auto expectError = [&](const std::string& text, const std::string& needle) {
    writeText(path, text);
    const auto r = loadCalibrationSection(path, "accelerometer");
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.error().code, CalibrationErrorCode::kBadFile);
    EXPECT_NE(r.error().message.find(path), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(needle), std::string::npos) << r.error().message;
  };
  expectError("gyroscope: {}\n", "no 'accelerometer' section");
  expectError("accelerometer:\n  bias: [0, 0, 0]\n  nonorthogonality: [0, 0, 0]\n",
              "accelerometer.scale: missing");
  expectError("accelerometer:\n  scale: [1, 1]\n  bias: [0, 0, 0]\n  nonorthogonality: [0, 0, 0]\n",
              "accelerometer.scale: expected a list of 3 numbers");
  expectError(
      "accelerometer:\n  scale: [1, 1, 1]\n  bias: [0, abc, 0]\n  nonorthogonality: [0, 0, 0]\n",
      "accelerometer.bias[1]: not a number");
  expectError(
      "accelerometer:\n  scale: [1, 0, 1]\n  bias: [0, 0, 0]\n  nonorthogonality: [0, 0, 0]\n",
      "accelerometer.scale[1]: zero");
  expectError("accelerometer: [1, 2\n", "not valid YAML");
  // A repeated key: yaml-cpp would answer with the first and ignore the second.
  expectError(
      "accelerometer:\n  scale: [1, 1, 1]\n  bias: [0, 0, 0]\n  nonorthogonality: [0, 0, 0]\n"
      "  bias: [1, 1, 1]\n",
      "accelerometer.bias: given twice (again at line 5)");
  expectError(
      "accelerometer:\n  scale: [1, 1, 1]\n  bias: [0, 0, 0]\n  nonorthogonality: [0, 0, 0]\n"
      "accelerometer:\n  scale: [2, 2, 2]\n  bias: [0, 0, 0]\n  nonorthogonality: [0, 0, 0]\n",
      "accelerometer: given twice (again at line 5)");
  std::remove(path.c_str());
  const auto missing = loadCalibrationSection(tmpPath("does_not_exist.yaml"), "accelerometer");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos);
}

// A folder where the calibration file should be: named, for reading and for writing (yaml-cpp
// reads it through a stream that throws std::ios_base::failure, which stopped pdr_calibrate
// --output DIR and pdr_tune_step_length --calibration DIR with an abort).
TEST(CalibrationIo, AFolderIsNamedNotThrown) {
  const std::string folder = tmpPath("calibration_folder");
  std::filesystem::create_directories(folder);
  const auto loaded = loadCalibrationFile(folder);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().message, folder + ": is a folder, not a file");
  const auto section = loadCalibrationSection(folder, "accelerometer");
  ASSERT_FALSE(section.ok());
  EXPECT_EQ(section.error().message, folder + ": is a folder, not a file");
  const auto written =
      writeCalibrationSection(folder, "gyroscope", sampleCalibration(), {"turntable", "rad/s"});
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().message, folder + ": is a folder, not a file");
  std::filesystem::remove_all(folder);
}

TEST(CalibrationIo, WholeFileLoadsBothSectionsOrNamesTheBadOne) {
  const std::string path = tmpPath("both.yaml");
  std::remove(path.c_str());
  ASSERT_TRUE(
      writeCalibrationSection(path, "gyroscope", sampleCalibration(), {"turntable", "rad/s"}).ok());
  auto f = loadCalibrationFile(path);
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_FALSE(f.value().accelerometer.has_value());
  ASSERT_TRUE(f.value().gyroscope.has_value());
  EXPECT_LT((f.value().gyroscope->bias - testing::table1().bias).norm(), 1e-11);
  writeText(path,
            "gyroscope:\n  scale: [1, 1, 1]\n  bias: [0, 0]\n  nonorthogonality: [0, 0, 0]\n");
  f = loadCalibrationFile(path);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().message.find("gyroscope.bias: expected a list of 3 numbers"),
            std::string::npos)
      << f.error().message;
  writeText(path, "magnetometer: {}\n");
  f = loadCalibrationFile(path);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().message.find("neither"), std::string::npos);
  std::remove(path.c_str());
}

TEST(CalibrationIo, RecordingReadersReportTheLine) {
  const std::string p = tmpPath("rec.txt");
  writeText(p, "0.00 1 2 3\n0.01 1 2 3\n0.02 1 x 3\n");
  auto r = readImuTkFile(p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("line 3: field y is not a finite number"), std::string::npos)
      << r.error().message;
  const std::string c = tmpPath("rec.csv");
  writeText(c, "t,ax,ay,az,gx,gy,gz\n0,1,2,3,4,5,6\n0.01,1,2,3,4,5\n");
  auto rc = readImuCsvFile(c);
  ASSERT_FALSE(rc.ok());
  EXPECT_NE(rc.error().message.find("line 3: expected 7 columns"), std::string::npos)
      << rc.error().message;
  // A binary first line (a gzip given as the CSV) is quoted with its bytes escaped.
  writeText(c, std::string("\x1f\x8b\x08\x00\xff\n", 6));
  rc = readImuCsvFile(c);
  ASSERT_FALSE(rc.ok());
  EXPECT_NE(rc.error().message.find(
                "line 1: header must be t,ax,ay,az,gx,gy,gz, got '\\x1f\\x8b\\x08\\x00\\xff'"),
            std::string::npos)
      << rc.error().message;
  writeText(c, "t,ax,ay,az,gx,gy,gz\n0,1,2,3,4,5,6\n0.01,1,2,3,4,5,7\n");
  rc = readImuCsvFile(c);
  ASSERT_TRUE(rc.ok());
  EXPECT_EQ(rc.value().gyro[1].y.z(), 7.0);
  std::remove(p.c_str());
  std::remove(c.c_str());
}

// A sample earlier than the one before it (a spliced or reordered file) is refused with its line:
// the static detection's median step hid it, and the fit took the samples in file order.
TEST(CalibrationIo, RecordingReadersRefuseTimeGoingBack) {
  const std::string p = tmpPath("back.txt");
  writeText(p, "0.00 1 2 3\n0.02 1 2 3\n0.01 1 2 3\n0.01 1 2 3\n");
  const auto r = readImuTkFile(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            p + ": line 3: time 0.01 s goes back (the sample before it is at 0.02 s)");
  const std::string c = tmpPath("back.csv");
  writeText(c, "t,ax,ay,az,gx,gy,gz\n5,1,2,3,4,5,6\n5,1,2,3,4,5,6\n4.5,1,2,3,4,5,7\n");
  const auto rc = readImuCsvFile(c);
  ASSERT_FALSE(rc.ok());
  EXPECT_EQ(rc.error().message,
            c + ": line 4: time 4.5 s goes back (the sample before it is at 5 s)");
  std::remove(p.c_str());
  std::remove(c.c_str());
}

// nan, inf or an overflowing number in a recording is refused with its line and column: a sample
// holding one would enter the static detection and the fit. So are "1." (what a file cut after
// the point leaves of "1.5") and hexadecimal, which std::stod reads. A byte-order mark before the
// CSV header (a spreadsheet's "CSV UTF-8") is not part of the first column's name.
TEST(CalibrationIo, RecordingReadersRefuseNonFiniteValuesAndReadABom) {
  const std::string p = tmpPath("nonfinite.txt");
  const std::string c = tmpPath("nonfinite.csv");
  for (const std::string bad : {"nan", "inf", "-inf", "1e999", "1.", "0x10"}) {
    writeText(p, "0.00 1 2 3\n0.01 1 " + bad + " 3\n");
    const auto r = readImuTkFile(p);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find(p + ": line 2: field y is not a finite number: '" + bad + "'"),
              std::string::npos)
        << r.error().message;
    writeText(c, "t,ax,ay,az,gx,gy,gz\n0,1,2,3,4,5,6\n0.01,1,2,3,4," + bad + ",6\n");
    const auto rc = readImuCsvFile(c);
    ASSERT_FALSE(rc.ok()) << bad;
    EXPECT_NE(
        rc.error().message.find(c + ": line 3: column gy is not a finite number: '" + bad + "'"),
        std::string::npos)
        << rc.error().message;
  }
  writeText(c, "\xEF\xBB\xBFt,ax,ay,az,gx,gy,gz\r\n0,1,2,3,4,5,6\r\n0.01,1,2,3,4,5,7\r\n");
  const auto bom = readImuCsvFile(c);
  ASSERT_TRUE(bom.ok()) << bom.error().message;
  ASSERT_EQ(bom.value().gyro.size(), 2u);
  EXPECT_EQ(bom.value().gyro[1].y.z(), 7.0);
  // A folder named as the recording is said to be one (it opens as an empty stream).
  const std::string folder = ::testing::TempDir();
  for (const auto& error :
       {readImuTkFile(folder).error().message, readImuCsvFile(folder).error().message}) {
    EXPECT_EQ(error, folder + ": is a folder, not a file");
  }
  std::remove(p.c_str());
  std::remove(c.c_str());
}

// The recordings as pdr_driver's table reader reads them (text_table.h): the CSV's header line is
// optional (the columns by position then), '#' comments may be indented, a trailing comma before a
// CRLF line end ends the row, a name given twice is not the header asked for; IMU-TK text after a
// byte-order mark is read (was: "field time is not a finite number"), and an error on a last line
// without a line end says the file may be cut short (was not said).
TEST(CalibrationIo, RecordingReadersReadAsTheSuitesTables) {
  const std::string kCutShort = " (the last line, without a line end: is the file cut short?)";
  const std::string c = tmpPath("table.csv");
  writeText(c, "\n  # no header\r\n0,1,2,3,4,5,6,\r\n\t# pose 2\n0.01,1,2,3,4,5,7,\r\n");
  const auto rc = readImuCsvFile(c);
  ASSERT_TRUE(rc.ok()) << rc.error().message;
  ASSERT_EQ(rc.value().gyro.size(), 2u);
  EXPECT_EQ(rc.value().accel[1].t, 0.01);
  EXPECT_EQ(rc.value().gyro[1].y.z(), 7.0);
  writeText(c, "t,ax,ay,az,gx,gy,gx\n0,1,2,3,4,5,6\n");
  EXPECT_EQ(readImuCsvFile(c).error().message,
            c + ": line 1: header must be t,ax,ay,az,gx,gy,gz, got 't,ax,ay,az,gx,gy,gx'");
  writeText(c, "t,ax,ay,az,gx,gy,gz\n0,1,2,3,4,5,6\n0.01,1,2,3,4,5,1.");
  EXPECT_EQ(readImuCsvFile(c).error().message,
            c + ": line 3: column gz is not a finite number: '1.'" + kCutShort);
  const std::string p = tmpPath("table.txt");
  writeText(p,
            "\xEF\xBB\xBF"
            "0.00 1 2 3\n # still\n0.01 1 2 3\n");
  const auto r = readImuTkFile(p);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r.value().size(), 2u);
  EXPECT_EQ(r.value()[0].t, 0.0);
  writeText(p, "0.00 1 2 3\n0.01 1 2");
  EXPECT_EQ(readImuTkFile(p).error().message,
            p + ": line 2: expected 4 fields (time x y z), got 3" + kCutShort);
  writeText(p, "# nothing\n\n");
  EXPECT_EQ(readImuTkFile(p).error().message, p + ": no samples");
  std::remove(c.c_str());
  std::remove(p.c_str());
}

// Runs the tool, returns its exit code and stdout.
int runTool(const std::string& args, std::string* out) {
  FILE* p = ::popen((std::string(PDR_CALIBRATE_EXE) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  out->clear();
  while (std::fgets(buf, sizeof buf, p)) *out += buf;
  const int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// The residual of the tool's YAML on the intervals it printed, computed here from scratch.
void checkStatedResidual(const std::string& tool_out, const std::string& yaml,
                         const TriadSeries& raw, double g, double* residual) {
  const YAML::Node a = YAML::LoadFile(yaml)["accelerometer"];
  ASSERT_TRUE(a);
  Eigen::Matrix3d k = Eigen::Matrix3d::Zero(), t = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) {
    k(i, i) = a["scale"][i].as<double>();
    b[i] = a["bias"][i].as<double>();
  }
  const double ax = a["nonorthogonality"][0].as<double>(),
               ay = a["nonorthogonality"][1].as<double>(),
               az = a["nonorthogonality"][2].as<double>();
  t(1, 0) = az;
  t(2, 0) = -ay;
  t(2, 1) = ax;
  const Eigen::Matrix3d inv = t.inverse() * k.inverse();
  std::istringstream lines(tool_out);
  std::string line;
  double ss = 0.0;
  int n = 0;
  while (std::getline(lines, line)) {
    double t0, t1;
    std::size_t idx, samples;
    if (std::sscanf(line.c_str(), " %zu t = %lf .. %lf s (%zu samples)", &idx, &t0, &t1,
                    &samples) != 4)
      continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t m = 0;
    for (const TriadSample& s : raw)
      if (s.t >= t0 - 5e-4 && s.t <= t1 + 5e-4) sum += s.y, ++m;
    ASSERT_EQ(m, samples) << line;
    ss += std::pow((inv * (sum / m - b)).norm() - g, 2);
    ++n;
  }
  ASSERT_EQ(n, a["intervals_used"].as<int>());
  *residual = std::sqrt(ss / n);
  EXPECT_NEAR(*residual, a["residual_rms_after"].as<double>(),
              1e-6 * a["residual_rms_after"].as<double>());
}

TEST(CalibrateTool, AccelYamlReproducesTheStatedResidual) {
  // A 16-bit sensor in counts with the Table 1 errors, in IMU-TK's text format.
  SensorErrorModel counts = testing::table1();
  counts.scale *= 400.0;
  counts.bias = Eigen::Vector3d(33000, 32500, 33300) + 400.0 * counts.bias;
  const auto rec = testing::multiPoseRecording(testing::sphereDirections(16), counts,
                                               SensorErrorModel::identity(), 0.03 * 400, 0.0, 3);
  const std::string in = tmpPath("acc.txt"), yaml = tmpPath("calib.yaml"),
                    png = tmpPath("fig4.png");
  {
    std::ofstream f(in);
    f.precision(10);
    for (const TriadSample& s : rec.accel)
      f << s.t << ' ' << std::lround(s.y.x()) << ' ' << std::lround(s.y.y()) << ' '
        << std::lround(s.y.z()) << '\n';
  }
  std::remove(yaml.c_str());
  std::string out;
  const int code = runTool(
      "accel --input " + in + " --format imu_tk --output " + yaml + " --still 15 --plot " + png,
      &out);
  ASSERT_EQ(code, 0) << out;
  double residual = 0.0;
  TriadSeries rounded = rec.accel;
  for (TriadSample& s : rounded) s.y = s.y.array().round().matrix();
  checkStatedResidual(out, yaml, rounded, testing::kG, &residual);
  EXPECT_LT(residual / testing::kG, 0.003);  // below 0.3% of g
  const auto model = loadCalibrationSection(yaml, "accelerometer");
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_LT(((model.value().scale - counts.scale).array() / counts.scale.array()).abs().maxCoeff(),
            1e-3);
  struct stat st;
  EXPECT_EQ(::stat(png.c_str(), &st), 0);
  EXPECT_GT(st.st_size, 1000);
  std::remove(in.c_str());
  std::remove(yaml.c_str());
  std::remove(png.c_str());
}

TEST(CalibrateTool, TurntableFreeGyroFromACsv) {
  const auto rec = testing::multiPoseRecording(testing::sphereDirections(20), testing::table1(),
                                               testing::table2(), 0.03, 0.003, 17);
  const std::string csv = tmpPath("poses.csv"), yaml = tmpPath("poses.yaml");
  {
    std::ofstream f(csv);
    f.precision(12);
    f << "t,ax,ay,az,gx,gy,gz\n";
    for (std::size_t i = 0; i < rec.accel.size(); ++i) {
      const auto& a = rec.accel[i].y;
      const auto& g = rec.gyro[i].y;
      f << rec.accel[i].t << ',' << a.x() << ',' << a.y() << ',' << a.z() << ',' << g.x() << ','
        << g.y() << ',' << g.z() << '\n';
    }
  }
  std::remove(yaml.c_str());
  std::string out;
  ASSERT_EQ(runTool("gyro --method poses --input " + csv + " --format csv --output " + yaml +
                        " --still 15",
                    &out),
            0)
      << out;
  const auto g = loadCalibrationSection(yaml, "gyroscope");
  ASSERT_TRUE(g.ok()) << g.error().message;
  const SensorErrorModel t = testing::table2();
  EXPECT_LT((g.value().scale - t.scale).cwiseAbs().maxCoeff(), 0.001);
  EXPECT_LT((g.value().bias - t.bias).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT((g.value().nonorthogonality - t.nonorthogonality).cwiseAbs().maxCoeff(), 0.002);
  EXPECT_EQ(YAML::LoadFile(yaml)["gyroscope"]["method"].as<std::string>(),
            "turntable-free (poses)");
  std::remove(csv.c_str());
  std::remove(yaml.c_str());
}

TEST(CalibrateTool, ArgumentAndDataErrors) {
  std::string out;
  EXPECT_EQ(runTool("--help", &out), 0);
  EXPECT_NE(out.find("usage: pdr_calibrate"), std::string::npos);
  EXPECT_EQ(runTool("magnetometer --input x --format csv --output y", &out), 2);
  EXPECT_EQ(runTool("accel --input x --format xml --output y", &out), 2);
  EXPECT_EQ(runTool("accel --input x --format csv", &out), 2);
  EXPECT_EQ(runTool("gyro --input x --format csv --output y --rate -5", &out), 2);
  // Options the chosen fit does not read are refused, not ignored; so is an option given twice.
  EXPECT_EQ(runTool("accel --input x --format csv --output y --rate 100", &out), 2);
  EXPECT_NE(out.find("--rate applies to gyro --method turntable"), std::string::npos) << out;
  EXPECT_EQ(runTool("gyro --input x --format csv --output y --fit-frame-rotation", &out), 2);
  EXPECT_NE(out.find("--fit-frame-rotation applies to gyro --method poses"), std::string::npos)
      << out;
  EXPECT_EQ(runTool("gyro --method poses --input x --format csv --output y --accel-input z", &out),
            2);
  EXPECT_NE(out.find("--accel-input applies to gyro --method poses --format imu_tk"),
            std::string::npos)
      << out;
  EXPECT_EQ(runTool("accel --input x --input z --format csv --output y", &out), 2);
  EXPECT_NE(out.find("--input is given twice ('x', then 'z')"), std::string::npos) << out;
  // A CSV of one orientation: exit 1 with the plain reason.
  const std::string csv = tmpPath("one.csv"), yaml = tmpPath("one.yaml");
  {
    std::ofstream f(csv);
    f << "t,ax,ay,az,gx,gy,gz\n";
    for (int i = 0; i < 8000; ++i)
      f << i * 0.01 << ",0.01,-0.02," << 9.81 + 0.01 * ((i * 7919) % 13 - 6) << ",0,0,0\n";
  }
  EXPECT_EQ(
      runTool("accel --input " + csv + " --format csv --output " + yaml + " --still 20", &out), 1);
  // One still period: a single interval, said plainly.
  EXPECT_NE(out.find("1 usable static intervals; need 9"), std::string::npos) << out;
  EXPECT_EQ(runTool("accel --input /nonexistent.csv --format csv --output " + yaml, &out), 1);
  EXPECT_NE(out.find("/nonexistent.csv: cannot open"), std::string::npos) << out;
  std::remove(csv.c_str());
}

// --output or --plot naming the recording wrote over it; --plot naming --output left the PNG
// where the calibration was said to be written. All exit 2 before anything is read or written.
TEST(CalibrateTool, AnOutputOverAnInputOrTheOtherOutputIsRefused) {
  const std::string csv = tmpPath("refused.csv"), yaml = tmpPath("refused.yaml");
  const std::string text = "t,ax,ay,az,gx,gy,gz\n0,0,0,9.81,0,0,0\n0.01,0,0,9.81,0,0,0\n";
  std::ofstream(csv) << text;
  const std::string args = "accel --input " + csv + " --format csv ";
  const std::pair<std::string, std::string> refused[] = {
      {"--output " + csv, "--output '" + csv + "' would overwrite the input '" + csv + "'"},
      {"--output " + yaml + " --plot " + csv,
       "--plot '" + csv + "' would overwrite the input '" + csv + "'"},
      {"--output " + yaml + " --plot " + yaml,
       "--output '" + yaml + "' and --plot '" + yaml + "' are one file"},
  };
  for (const auto& [outputs, message] : refused) {
    std::string out;
    EXPECT_EQ(runTool(args + outputs, &out), 2) << outputs;
    EXPECT_NE(out.find(message), std::string::npos) << out;
  }
  std::ifstream in(csv);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), text);  // untouched
  EXPECT_FALSE(std::ifstream(yaml).good());
  std::remove(csv.c_str());
}

TEST(CalibrateTool, XsensRecordingThroughTheTool) {
  const char* env = std::getenv("PDR_DATASETS_DIR");
  const std::string dir = std::string(env && *env ? env : PDR_DATASETS_DIR) + "/imu_tk-xsens";
  struct stat st;
  if (::stat((dir + "/xsens_acc.txt").c_str(), &st) != 0) {
    std::printf("[ SKIP ] calibrate tool on real data: %s is absent\n", dir.c_str());
    GTEST_SKIP() << dir << " is absent";
  }
  const std::string yaml = tmpPath("xsens.yaml"), png_a = tmpPath("xsens_acc.png");
  std::remove(yaml.c_str());
  std::string out;
  ASSERT_EQ(runTool("accel --input " + dir + "/xsens_acc.txt --format imu_tk --output " + yaml +
                        " --plot " + png_a,
                    &out),
            0)
      << out;
  const auto raw = readImuTkFile(dir + "/xsens_acc.txt");
  ASSERT_TRUE(raw.ok());
  double residual = 0.0;
  checkStatedResidual(out, yaml, raw.value(), 9.80665, &residual);
  std::printf(
      "[ FIGURE ] pdr_calibrate accel xsens_acc.txt: YAML applied independently gives "
      "norm error rms %.4f%% of g\n",
      100 * residual / 9.80665);
  EXPECT_LT(residual / 9.80665, 0.0005);
  ASSERT_EQ(runTool("gyro --method poses --input " + dir + "/xsens_gyro.txt --accel-input " + dir +
                        "/xsens_acc.txt --format imu_tk --output " + yaml,
                    &out),
            0)
      << out;
  const YAML::Node root = YAML::LoadFile(yaml);
  ASSERT_TRUE(root["accelerometer"]) << "accelerometer section kept";
  ASSERT_TRUE(root["gyroscope"]);
  std::printf(
      "[ FIGURE ] pdr_calibrate gyro --method poses xsens_gyro.txt: gravity direction "
      "error rms %.3f deg after (%.3f before)\n",
      root["gyroscope"]["residual_rms_after"].as<double>() * 180 / M_PI,
      root["gyroscope"]["residual_rms_before"].as<double>() * 180 / M_PI);
  std::remove(yaml.c_str());
  std::remove(png_a.c_str());
}

}  // namespace
}  // namespace calibration
}  // namespace pdr_fusion

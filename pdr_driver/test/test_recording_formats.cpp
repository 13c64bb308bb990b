// The table of recording formats, their recognition and readRecording's dispatch: each format read
// through readRecording gives what its own reader gives (with non-default options, so an option
// not passed on shows), an unknown one is an error listing the known ones.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "pdr_driver/device_encoders.h"
#include "pdr_driver/ipin_log.h"
#include "pdr_driver/oxiod.h"
#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/phone_app_exports.h"
#include "pdr_driver/printable_text.h"
#include "pdr_driver/recording_formats.h"
#include "pdr_driver/recording_options.h"
#include "pdr_driver/witmotion.h"

using namespace pdr_driver;
namespace fs = std::filesystem;

namespace {

constexpr double g = 9.80665;

// A fresh folder in /tmp, removed with its files at the end.
struct Folder {
  std::string path;
  Folder() {
    char name[] = "/tmp/pdr_recording_formatsXXXXXX";
    path = mkdtemp(name);
  }
  ~Folder() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = path + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
};

void expectSameRead(const ReadResult& via, const ReadResult& direct, const std::string& what) {
  ASSERT_TRUE(direct.ok) << what << ": " << direct.error;
  ASSERT_TRUE(via.ok) << what << ": " << via.error;
  ASSERT_GT(direct.samples.size(), 0u) << what;
  ASSERT_EQ(via.samples.size(), direct.samples.size()) << what;
  for (std::size_t k = 0; k < direct.samples.size(); ++k) {
    const ImuSample &a = via.samples[k], &b = direct.samples[k];
    EXPECT_EQ(a.t, b.t) << what << " sample " << k;
    EXPECT_EQ(a.accel, b.accel) << what << " sample " << k;
    EXPECT_EQ(a.has_gyro, b.has_gyro) << what << " sample " << k;
    EXPECT_EQ(a.gyro, b.gyro) << what << " sample " << k;
    EXPECT_EQ(a.has_mag, b.has_mag) << what << " sample " << k;
    EXPECT_EQ(a.mag, b.mag) << what << " sample " << k;
  }
  ASSERT_EQ(via.pressures.size(), direct.pressures.size()) << what;
  for (std::size_t k = 0; k < direct.pressures.size(); ++k) {
    EXPECT_EQ(via.pressures[k].t, direct.pressures[k].t) << what;
    EXPECT_EQ(via.pressures[k].pressure, direct.pressures[k].pressure) << what;
  }
  EXPECT_EQ(via.notes, direct.notes) << what;
  EXPECT_EQ(via.gaps, direct.gaps) << what;
  EXPECT_EQ(via.missing_samples, direct.missing_samples) << what;
}

// A Sensor Logger export of an Android phone (Unix ns; the app's z, y, x column order), two
// samples.
void writeSensorLoggerExport(const Folder& f) {
  f.write("TotalAcceleration.csv",
          "time,seconds_elapsed,z,y,x\n1700000000000000000,0,9.8,0.1,0.2\n"
          "1700000000010000000,0.01,9.7,0.1,0.3\n");
  f.write("Gyroscope.csv",
          "time,seconds_elapsed,z,y,x\n1700000000000000000,0,0.01,0,0\n"
          "1700000000010000000,0.01,0.02,0,0\n");
  f.write("Metadata.csv", "version,device name,platform,standardisation\n3,P,android,false\n");
}

// Each sample's accel differs from the last, so a shifted or dropped one shows.
std::string witmotionLog(const WitmotionRanges& ranges) {
  std::string bytes;
  for (int i = 0; i < 20; ++i) {
    ImuSample s;
    s.accel = {0.1 * i, -0.05 * i, g};
    s.has_gyro = true;
    s.gyro = {0.01 * i, 0.0, -0.02};
    const auto b = encodeWitmotionSample(s, ranges);
    bytes.append(b.begin(), b.end());
    const auto p = encodeWitmotionPressure(99000 + 10 * i, 0);
    bytes.append(p.begin(), p.end());
  }
  return bytes;
}

}  // namespace

TEST(RecordingFormats, TableNamesAreUniqueAndEachIsRead) {
  std::set<std::string> names;
  Folder dir;
  const std::string missing = dir.path + "/no_such_recording";
  for (const RecordingFormat& f : recordingFormats()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " twice";
    EXPECT_EQ(findRecordingFormat(f.name), &f);
    const std::string d = f.description;
    EXPECT_FALSE(d.empty()) << f.name;
    EXPECT_EQ(d.find('\n'), std::string::npos) << f.name << ": one line";
    // Each has a reader behind it: a missing file is its reader's error, naming the file.
    const ReadResult r = readRecording(f.name, missing);
    EXPECT_FALSE(r.ok) << f.name;
    EXPECT_NE(r.error.find(missing), std::string::npos) << f.name << ": " << r.error;
    EXPECT_EQ(r.error.find("not a recording format"), std::string::npos) << f.name;
  }
  EXPECT_EQ(names,
            (std::set<std::string>{"csv", "sensor-logger", "phyphox", "xsens", "indoor-location",
                                   "oxiod", "ipin-log", "witmotion-log", "pdr-log"}));
  EXPECT_EQ(findRecordingFormat("bag"), nullptr);  // the tools read bags themselves
  EXPECT_EQ(recordingFormatNames(),
            "csv, sensor-logger, phyphox, xsens, indoor-location, oxiod, ipin-log, witmotion-log, "
            "pdr-log");
}

// A binary file given as a text recording (a gzip's header, a PNG's, NULs, bytes >= 0x80 on the
// first line): each text format's error names the file and the line and quotes what it read in
// printable form, not raw (control bytes and NULs put on the terminal, a whole binary "line").
TEST(RecordingFormats, BinaryInputIsQuotedPrintably) {
  Folder dir;
  std::string first_line = std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00", 8) + "\x03\xed\x9d" +
                           "\x89PNG\r\x1a\x7f\x01\x1b[2J" + std::string(200, '\xff');
  const std::string path =
      dir.write("binary.txt", first_line + "\n" + std::string("\x00\x01\x02\n", 4));
  for (const RecordingFormat& f : recordingFormats()) {
    const std::string name = f.name;
    if (name == "witmotion-log" || name == "pdr-log" || name == kSensorLoggerFormat)
      continue;  // byte logs are binary; a Sensor Logger export is a folder
    const ReadResult r = readRecording(name, path);
    EXPECT_FALSE(r.ok) << name;
    EXPECT_NE(r.error.find(path + ":1: "), std::string::npos) << name << ": " << r.error;
    for (const char c : r.error) {
      const auto b = static_cast<unsigned char>(c);
      EXPECT_TRUE(b >= 0x20 && b < 0x7f)
          << name << ": byte 0x" << std::hex << static_cast<int>(b) << " in " << printable(r.error);
      if (!(b >= 0x20 && b < 0x7f)) break;
    }
    EXPECT_LT(r.error.size(), path.size() + 400) << name << ": " << printable(r.error);
  }
}

TEST(PrintableText, EscapesWhatIsNotPrintableAsciiAndCutsLongText) {
  EXPECT_EQ(printable("Time (s)"), "Time (s)");
  EXPECT_EQ(printable(std::string("1.5\r\t\n\x00\x1f\x7f\x80\xff", 11)),
            "1.5\\r\\t\\n\\x00\\x1f\\x7f\\x80\\xff");
  EXPECT_EQ(printable("abcdef", 3), "abc...");
  EXPECT_EQ(printable("abc", 3), "abc");
  EXPECT_EQ(printable("\x01\x02", 1), "\\x01...");
}

TEST(RecordingFormats, UnknownFormatListsTheKnownOnes) {
  const ReadResult r = readRecording("bvh", "/tmp/x.bvh");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error,
            "'bvh' is not a recording format (csv, sensor-logger, phyphox, xsens, "
            "indoor-location, oxiod, ipin-log, witmotion-log, pdr-log)");
}

TEST(RecordingFormats, WhichOptionAppliesToWhichFormat) {
  EXPECT_EQ(formatsTaking(kCsvOption), "csv");
  EXPECT_EQ(formatsTaking(kWaypointsOption), "indoor-location, oxiod and ipin-log");
  EXPECT_EQ(formatsTaking(kRateOption), "witmotion-log");
  EXPECT_EQ(optionMismatch("csv", kCsvOption, "--column"), "");
  EXPECT_EQ(optionMismatch("xsens", kCsvOption, "--column"), "--column applies to --format csv");
  EXPECT_EQ(optionMismatch("csv", kRateOption, "--rate"),
            "--rate applies to --format witmotion-log");
  EXPECT_EQ(optionMismatch("pdr-log", kRateOption, "--rate"),
            "--rate applies to --format witmotion-log");  // its samples carry their time
  EXPECT_EQ(optionMismatch("phyphox", kWaypointsOption, "--waypoints-out"),
            "--waypoints-out applies to --format indoor-location, oxiod and ipin-log");
  EXPECT_EQ(optionMismatch("oxiod", kWaypointsOption, "--waypoints-out"), "");
  EXPECT_EQ(optionMismatch("bag", kUncalibratedOption, "--uncalibrated"),
            "--uncalibrated applies to --format indoor-location");
  // Stamps from 0 (a tool adds an offset to make them ROS times) or the recording's own clock.
  EXPECT_TRUE(findRecordingFormat("csv")->own_clock);
  EXPECT_TRUE(findRecordingFormat("indoor-location")->own_clock);
  EXPECT_FALSE(findRecordingFormat("xsens")->own_clock);
  EXPECT_EQ(findRecordingFormat("xsens")->pressure, nullptr);
  EXPECT_NE(findRecordingFormat("witmotion-log")->pressure, nullptr);
  EXPECT_FALSE(findRecordingFormat("ipin-log")->own_clock);  // the app's clock: s since its start
  EXPECT_NE(findRecordingFormat("ipin-log")->pressure, nullptr);
}

TEST(RecordingFormats, RecognisedByHeaderThenExtension) {
  Folder dir;
  std::string how = "stale";
  const std::string phyphox =
      dir.write("Raw Data.csv",
                "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\","
                "\"Acceleration z (m/s^2)\"\n0.0E0,0.0E0,0.0E0,9.8E0\n");
  EXPECT_EQ(recogniseRecordingFormat(phyphox, &how), "phyphox");
  EXPECT_NE(how.find("phyphox"), std::string::npos) << how;
  EXPECT_EQ(recogniseRecordingFormat(dir.path, &how), "phyphox");  // the folder holding it
  const std::string plain = dir.write("walk.csv", "t,ax,ay,az\n1,0,0,9.8\n");
  EXPECT_EQ(recogniseRecordingFormat(plain, &how), "csv");
  EXPECT_EQ(how, "");
  EXPECT_EQ(recogniseRecordingFormat(dir.path + "/walk.bag", &how), "bag");
  EXPECT_EQ(recogniseRecordingFormat(dir.write("walk.txt", "x\n"), &how), "");
  const std::string log = dir.write("logfile.txt", "% GetSensorData\nACCE;0.1;50.0;0;0;9.8;3\n");
  EXPECT_EQ(recogniseRecordingFormat(log, &how), "ipin-log");
  EXPECT_NE(how.find("GetSensorData"), std::string::npos) << how;
  EXPECT_EQ(recogniseRecordingFormat(plain, nullptr), "csv");
}

TEST(RecordingFormats, EachFormatReadsAsItsOwnReader) {
  Folder dir;
  RecordingReadOptions o;
  {  // csv in g with the gyro in a file of its own
    o.csv.accel = CsvImportOptions::AccelUnit::kG;
    o.csv.gyro_file = dir.write("gyro.csv", "t,gx,gy,gz\n0,0.1,0,0\n1,0.2,0,0\n");
    const std::string p = dir.write("a.csv", "t,ax,ay,az,p\n0,0,0,1,1000\n0.5,0.1,0,1,1001\n");
    expectSameRead(readRecording("csv", p, o), readImuCsv(p, o.csv), "csv");
    EXPECT_NEAR(readRecording("csv", p, o).samples[1].accel.x(), 0.1 * g, 1e-9);
  }
  {  // Sensor Logger's folder
    Folder logger;
    writeSensorLoggerExport(logger);
    expectSameRead(readRecording(kSensorLoggerFormat, logger.path, o),
                   readPhoneAppExport(logger.path, kSensorLoggerFormat), "sensor-logger");
  }
  {  // phyphox's one file
    const std::string p = dir.write(
        "phyphox.csv",
        "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\","
        "\"Acceleration z (m/s^2)\"\n0.0E0,1.0E-1,0.0E0,9.8E0\n1.0E-2,2.0E-1,0.0E0,9.7E0\n");
    expectSameRead(readRecording(kPhyphoxFormat, p, o), readPhoneAppExport(p, kPhyphoxFormat),
                   "phyphox");
  }
  {  // Xsens with its field scaled (an option only it takes)
    o.xsens.mag_field_tesla = 50e-6;
    const std::string p =
        dir.write("xsens.txt",
                  "Acquisition frequency: 100 Hz\n"
                  "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X\tMag_Y\tMag_Z\n"
                  "0\t8.2\t0.1\t5.9\t0.01\t0\t0\t-0.29\t0.07\t-0.8\n"
                  "1\t8.1\t0.1\t5.9\t0.01\t0\t0\t-0.29\t0.07\t-0.8\n"
                  "4\t8.0\t0.1\t5.9\t0.01\t0\t0\t-0.29\t0.07\t-0.8\n");
    const ReadResult via = readRecording("xsens", p, o);
    expectSameRead(via, readXsensText(p, o.xsens), "xsens");
    ASSERT_TRUE(via.ok);
    EXPECT_TRUE(via.samples[0].has_mag);
    EXPECT_NE(via.samples[0].mag, readXsensText(p).samples[0].mag);  // the option took effect
  }
  {  // Indoor Location, uncalibrated streams, waypoints out
    const std::string p = dir.write("trace.txt",
                                    "1574572522291\tTYPE_WAYPOINT\t208.5\t216.25\n"
                                    "1574572522400\tTYPE_ACCELEROMETER\t0.5\t-0.25\t9.75\t2\n"
                                    "1574572522400\tTYPE_GYROSCOPE\t0.1\t0.2\t-0.3\t3\n"
                                    "1574572522400\tTYPE_ACCELEROMETER_UNCALIBRATED\t0.6\t-0.2\t9.8"
                                    "\t0\t0\t0\t2\n"
                                    "1574572522400\tTYPE_GYROSCOPE_UNCALIBRATED\t0.2\t0.3\t-0.2\t0"
                                    "\t0\t0\t3\n"
                                    "1574572522420\tTYPE_ACCELEROMETER\t1.5\t0.75\t8.75\t2\n"
                                    "1574572522420\tTYPE_GYROSCOPE\t0.3\t0.4\t-0.1\t3\n"
                                    "1574572522420\tTYPE_ACCELEROMETER_UNCALIBRATED\t1.6\t0.7\t8.8"
                                    "\t0\t0\t0\t2\n"
                                    "1574572522420\tTYPE_GYROSCOPE_UNCALIBRATED\t0.4\t0.5\t-0.2\t0"
                                    "\t0\t0\t3\n");
    o.indoor_location.uncalibrated = true;
    std::vector<Waypoint> via_waypoints, direct_waypoints;
    o.waypoints = &via_waypoints;
    expectSameRead(readRecording("indoor-location", p, o),
                   readIndoorLocationTrace(p, &direct_waypoints, o.indoor_location),
                   "indoor-location");
    ASSERT_EQ(via_waypoints.size(), 1u);
    ASSERT_EQ(direct_waypoints.size(), 1u);
    EXPECT_EQ(via_waypoints[0].x, 208.5);
    o.waypoints = nullptr;
  }
  {  // OxIOD
    const std::string p = dir.write("imu1.csv",
                                    "1.4955e+11,0,0,0,0.1,0,0,0,0,-1,0.01,0,0,20,0,-40\n"
                                    "1.4955e+11,0,0,0,0.2,0,0,0,0,-1,0.02,0,0,20,0,-40\n");
    expectSameRead(readRecording(kOxiodFormat, p, o), readOxiodImu(p), "oxiod");
    // Its Vicon track asked for: read from vi1.csv beside it, as readOxiodVicon reads it; without
    // the file, an error with setting kWaypoints.
    std::vector<Waypoint> via_waypoints, direct_waypoints;
    o.waypoints = &via_waypoints;
    ReadResult missing = readRecording(kOxiodFormat, p, o);
    EXPECT_FALSE(missing.ok);
    EXPECT_EQ(missing.setting, ReadResult::Setting::kWaypoints);
    EXPECT_NE(missing.error.find(dir.path + "/vi1.csv"), std::string::npos) << missing.error;
    const std::string vi = dir.write("vi1.csv",
                                     "1.4955e+11,1,0.5,-2.0,1.2,0,0,0,1\n"
                                     "1.4955e+11,2,0.6,-2.1,1.2,0,0,0,1\n");
    const ReadResult via = readRecording(kOxiodFormat, p, o);
    ASSERT_TRUE(via.ok) << via.error;
    std::string error;
    ASSERT_TRUE(readOxiodVicon(vi, p, readOxiodImu(p), 1.0, direct_waypoints, &error)) << error;
    ASSERT_EQ(via_waypoints.size(), 1u);  // rows 0.01 s apart: the first of each second
    ASSERT_EQ(direct_waypoints.size(), 1u);
    EXPECT_EQ(via_waypoints[0].x, 0.5);
    EXPECT_EQ(via_waypoints[0].y, -2.0);
    o.waypoints = nullptr;
  }
  {  // a GetSensorData logfile with its POSI positions out
    const std::string p = dir.write("logfile.txt",
                                    "% LogFile created by the 'GetSensorData' App for Android.\n"
                                    "ACCE;0.100;50.000;0.5;-0.25;9.75;3\n"
                                    "GYRO;0.101;50.000;0.1;0.2;-0.3;3\n"
                                    "PRES;0.102;50.001;1013.2;0\n"
                                    "ACCE;0.112;50.010;1.5;0.75;8.75;3\n"
                                    "GYRO;0.111;50.010;0.3;0.4;-0.1;3\n"
                                    "POSI;0.105;1;40.0;-3.0;0;0\n"
                                    "POSI;0.110;2;40.0001;-3.0;0;0\n");
    std::vector<Waypoint> via_waypoints, direct_waypoints;
    o.waypoints = &via_waypoints;
    expectSameRead(readRecording("ipin-log", p, o), readIpinLog(p, &direct_waypoints), "ipin-log");
    ASSERT_EQ(via_waypoints.size(), 2u);
    ASSERT_EQ(direct_waypoints.size(), 2u);
    EXPECT_EQ(via_waypoints[1].y, direct_waypoints[1].y);
    EXPECT_GT(via_waypoints[1].y, 11.0);  // 0.0001 deg north: 11.1 m
    // The app's placeholder position: an error of the waypoints asked for, not of the samples.
    const std::string placeholder =
        dir.write("placeholder.txt",
                  "ACCE;0.100;50.000;0.5;-0.25;9.75;3\nPOSI;0.110;1;0.00000000;0.00000000;0;0\n");
    const ReadResult refused = readRecording("ipin-log", placeholder, o);
    EXPECT_FALSE(refused.ok);
    EXPECT_EQ(refused.setting, ReadResult::Setting::kWaypoints);
    o.waypoints = nullptr;
    EXPECT_TRUE(readRecording("ipin-log", placeholder, o).ok);
  }
  {  // WitMotion at 8 g / 500 deg/s, placed at 50 Hz
    o.witmotion.accel_g = 8.0;
    o.witmotion.gyro_dps = 500.0;
    o.rate = 50.0;
    const std::string p = dir.write("wit.bin", witmotionLog(o.witmotion));
    WitmotionParser parser(o.witmotion);
    const ReadResult via = readRecording("witmotion-log", p, o);
    expectSameRead(via, readByteLog(p, parser, 50.0), "witmotion-log");
    ASSERT_TRUE(via.ok);
    EXPECT_NEAR(via.samples[19].accel.x(), 1.9, 0.01);  // decoded with the ranges given
    EXPECT_NEAR(via.samples[19].t, 19 / 50.0, 1e-12);
    EXPECT_EQ(via.pressures.size(), 20u);
    // Without the rate: the reader's error, which the tools' options complete.
    RecordingReadOptions no_rate = o;
    no_rate.rate = 0.0;
    const ReadResult failed = readRecording("witmotion-log", p, no_rate);
    EXPECT_FALSE(failed.ok);
    EXPECT_EQ(failed.setting, ReadResult::Setting::kRate);
    EXPECT_EQ(RecordingCommandLine::errorOf(failed, "witmotion-log"), failed.error + ": --rate HZ");
  }
  {  // a pdr-protocol log
    std::string bytes;
    for (int i = 0; i < 10; ++i) {
      ImuSample s;
      s.accel = {0.2 * i, 0.0, g};
      s.has_gyro = true;
      s.gyro = {0.0, 0.01 * i, 0.0};
      const auto b = encodePdrSample(s, static_cast<uint16_t>(i), 1000000u + 10000u * i);
      bytes.append(b.begin(), b.end());
    }
    const std::string p = dir.write("pdr.bin", bytes);
    PdrParser parser;
    expectSameRead(readRecording("pdr-log", p, o), readByteLog(p, parser, 0.0), "pdr-log");
  }
}

namespace {

// The options of `args` taken as a tool takes them, then checked against `format`.
void takeAndCheck(std::vector<const char*> args, const std::string& format) {
  args.insert(args.begin(), "tool");
  CommandLine cli("tool", static_cast<int>(args.size()), args.data(), "usage");
  RecordingCommandLine reading;
  while (cli.next())
    if (!reading.take(cli)) cli.unknown();
  reading.check(format, cli);
  std::exit(0);
}

}  // namespace

TEST(RecordingCommandLine, OptionsAreCheckedAgainstTheFormat) {
  using ::testing::ExitedWithCode;
  EXPECT_EXIT(takeAndCheck({"--rate", "50", "--accel-range-g", "8"}, "witmotion-log"),
              ExitedWithCode(0), "");
  EXPECT_EXIT(takeAndCheck({"--rate", "50", "--accel-unit", "g"}, "witmotion-log"),
              ExitedWithCode(2), "--accel-unit applies to --format csv");
  EXPECT_EXIT(takeAndCheck({"--xsens-mag-field-ut", "50"}, "csv"), ExitedWithCode(2),
              "--xsens-mag-field-ut applies to --format xsens");
  EXPECT_EXIT(takeAndCheck({"--gyro-range-dps", "500"}, "pdr-log"), ExitedWithCode(2),
              "--gyro-range-dps applies to --format witmotion-log");
  EXPECT_EXIT(takeAndCheck({"--uncalibrated"}, "bag"), ExitedWithCode(2),
              "--uncalibrated applies to --format indoor-location");
  EXPECT_EXIT(takeAndCheck({"--rate", "-1"}, "witmotion-log"), ExitedWithCode(2),
              "--rate: '-1' is outside");
}

// A pressure implausible in its unit: the reader names no option; the tools' option is added for
// a CSV, whose unit --pressure-unit sets, and not for a phone app's export, whose unit the app
// fixes (Sensor Logger's Barometer.csv in mbar).
TEST(RecordingCommandLine, PressureUnitNamedOnlyWhereTheOptionApplies) {
  Folder logger;
  writeSensorLoggerExport(logger);
  logger.write("Barometer.csv",
               "time,seconds_elapsed,relativeAltitude,pressure\n1700000000000000000,0,0,101325\n");
  const ReadResult app = readRecording(kSensorLoggerFormat, logger.path);
  ASSERT_FALSE(app.ok);
  EXPECT_NE(app.error.find("Barometer.csv:2: p = 101325 read as mbar"), std::string::npos)
      << app.error;
  EXPECT_EQ(app.error.find("--"), std::string::npos) << app.error;
  EXPECT_EQ(RecordingCommandLine::errorOf(app, kSensorLoggerFormat), app.error);

  const std::string csv = logger.write("walk.csv", "t,ax,ay,az,p\n0,0,0,9.8,101325\n");
  const ReadResult r = readRecording("csv", csv);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.setting, ReadResult::Setting::kPressureUnit);
  EXPECT_EQ(r.error.find("--"), std::string::npos) << r.error;
  EXPECT_EQ(RecordingCommandLine::errorOf(r, "csv"), r.error + "; set --pressure-unit");
}

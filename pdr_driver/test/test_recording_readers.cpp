#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>

#include "datasets_test_util.h"
#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/pdr_protocol_encode.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/witmotion.h"
#include "temp_file_test_util.h"

using namespace pdr_driver;
using pdr_driver_test::TempFile;

namespace {

constexpr double g = 9.80665;

}  // namespace

TEST(ReadImuCsv, UnitsConvertedByHand) {
  TempFile f(
      "t,ax,ay,az,gx,gy,gz,mx,my,mz\n0.5,1,0,-0.5,90,0,-180,0.5,0,-1\n0.51,0,0,1,0,0,0,0,0,0\n");
  CsvImportOptions o;
  o.accel = CsvImportOptions::AccelUnit::kG;
  o.gyro = CsvImportOptions::GyroUnit::kDegPerSec;
  o.mag = CsvImportOptions::MagUnit::kGauss;
  const ReadResult r = readImuCsv(f.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_TRUE(r.has_gyro);
  EXPECT_TRUE(r.has_mag);
  const ImuSample& s = r.samples[0];
  EXPECT_DOUBLE_EQ(s.t, 0.5);
  EXPECT_NEAR(s.accel.x(), g, 1e-12);
  EXPECT_NEAR(s.accel.z(), -0.5 * g, 1e-12);
  EXPECT_NEAR(s.gyro.x(), M_PI / 2, 1e-12);
  EXPECT_NEAR(s.gyro.z(), -M_PI, 1e-12);
  EXPECT_NEAR(s.mag.x(), 50e-6, 1e-18);  // 0.5 gauss = 50 uT
  EXPECT_NEAR(s.mag.z(), -100e-6, 1e-18);
}

// A file without a header (a dataset's CSV): columns by position under given names, and the
// rows stamped at a nominal rate where the time column cannot order them.
TEST(ReadImuCsv, HeaderlessColumnsByPositionAndRowRate) {
  TempFile f("7,1,2,3\n7,4,5,6\n\n7,7,8,9\n");
  CsvImportOptions o;
  o.column_names = {"clock", "u", "v", "w"};
  o.columns = {{"t", "clock"}, {"ax", "v"}, {"ay", "w"}, {"az", "u"}};
  ReadResult r = readImuCsv(f.path(), o);  // the clock does not increase: an error on line 2
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(f.path() + ":2: t = 7 does not increase"), std::string::npos) << r.error;
  o.columns.erase("t");
  o.row_rate = 50.0;
  r = readImuCsv(f.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 3u);  // the first line is a row, not a header
  EXPECT_DOUBLE_EQ(r.samples[2].t, 2.0 / 50.0);
  EXPECT_DOUBLE_EQ(r.samples[0].accel.x(), 2.0);
  EXPECT_DOUBLE_EQ(r.samples[0].accel.y(), 3.0);
  EXPECT_DOUBLE_EQ(r.samples[0].accel.z(), 1.0);
  EXPECT_DOUBLE_EQ(r.samples[2].accel.z(), 7.0);
  EXPECT_NE(std::find(r.notes.begin(), r.notes.end(), "column 'clock' ignored"), r.notes.end());
  TempFile short_row("7,1,2,3\n7,4,5\n");
  r = readImuCsv(short_row.path(), o);
  EXPECT_NE(r.error.find(short_row.path() + ":2: expected 4 fields"), std::string::npos) << r.error;
  o.columns["ax"] = "s";  // not one of the given names
  r = readImuCsv(f.path(), o);
  EXPECT_NE(r.error.find("header has no column 's' (given for ax)"), std::string::npos) << r.error;
}

TEST(ReadImuCsv, AccelerometerOnlyAnyColumnOrderAndNotes) {
  TempFile f("az, t, ax, ay, pressure\n9.8,1.0,0.1,0.2,1013\n\n9.7,1.01,0.1,0.2,1013\n");
  const ReadResult r = readImuCsv(f.path());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.has_gyro);
  EXPECT_FALSE(r.samples[0].has_gyro);
  EXPECT_DOUBLE_EQ(r.samples[1].accel.z(), 9.7);
  EXPECT_DOUBLE_EQ(r.samples[1].t, 1.01);
  EXPECT_EQ(r.blank_lines, 1u);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0], "column 'pressure' ignored");
  EXPECT_EQ(r.notes[1], "no gyro columns: accelerometer-only recording");
}

TEST(ReadImuCsv, OtherHeaderNamesQuotedFieldsAndMilliseconds) {
  // A phone app's layout: quoted headers with commas and units inside, time in milliseconds,
  // gyro in deg/s; our names are mapped onto its columns with --column (case does not matter).
  TempFile f(
      "\"Time (ms)\",\"Acc x (m/s^2)\",\"Acc y (m/s^2)\",\"Acc z (m/s^2)\","
      "\"Gyr x, deg/s\",\"Gyr y, deg/s\",\"Gyr z, deg/s\",\"note \"\"A\"\"\"\n"
      "1000,0.5,-0.25,9.75,90,0,-45,\"x, y\"\n"
      "1020, 0.5 ,-0.25,9.75,0,0,0,\n");
  CsvImportOptions o;
  std::string error;
  for (const char* spec :
       {"t=time (ms)", "ax=Acc x (m/s^2)", "ay=Acc y (m/s^2)", "AZ = acc z (m/s^2)",
        "gx=Gyr x, deg/s", "gy=Gyr y, deg/s", "gz=Gyr z, deg/s"}) {
    ASSERT_TRUE(applyCsvOption("--column", spec, o, &error)) << spec;
    ASSERT_TRUE(error.empty()) << error;
  }
  ASSERT_TRUE(applyCsvOption("--time-unit", "ms", o, &error));
  ASSERT_TRUE(applyCsvOption("--gyro-unit", "degs", o, &error));
  ASSERT_TRUE(error.empty()) << error;
  const ReadResult r = readImuCsv(f.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.samples[0].t, 1.0);
  EXPECT_DOUBLE_EQ(r.samples[1].t, 1.02);
  EXPECT_DOUBLE_EQ(r.samples[1].accel.x(), 0.5);
  EXPECT_DOUBLE_EQ(r.samples[0].accel.y(), -0.25);
  EXPECT_NEAR(r.samples[0].gyro.x(), M_PI / 2, 1e-12);
  EXPECT_NEAR(r.samples[0].gyro.z(), -M_PI / 4, 1e-12);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0], "column 'note \"A\"' ignored");
}

TEST(ReadImuCsv, SensorsInFilesOfTheirOwnAreInterpolatedOntoTheAccelerometer) {
  // Accelerometer at 100 Hz for 0..1 s; gyro at 40 Hz from 0.1 to 0.9 s with a gap from 0.5 to
  // 0.75 s (longer than 5 median intervals of 25 ms); magnetometer at 10 Hz from 0 to 0.5 s.
  // Every value is linear in t, so linear interpolation is exact.
  std::string acc = "t,ax,ay,az\n", gyr = "time,gx,gy,gz\n", mag = "time,mx,my,mz\n";
  char row[128];
  for (int k = 0; k <= 100; ++k) {
    std::snprintf(row, sizeof row, "%.2f,0,0,9.8\n", k * 0.01);
    acc += row;
  }
  for (int k = 4; k <= 36; ++k) {
    const double t = k * 0.025;
    if (t > 0.5 && t < 0.75) continue;
    std::snprintf(row, sizeof row, "%.3f,%.6f,%.6f,0\n", t, 2.0 * t, 1.0 - t);
    gyr += row;
  }
  for (int k = 0; k <= 5; ++k) {
    std::snprintf(row, sizeof row, "%.1f,%.3f,0,-40\n", k * 0.1, 10.0 * k * 0.1);
    mag += row;
  }
  TempFile fa(acc), fg(gyr), fm(mag);
  CsvImportOptions o;
  std::string error;
  ASSERT_TRUE(applyCsvOption("--gyro-file", fg.path(), o, &error));
  ASSERT_TRUE(applyCsvOption("--mag-file", fm.path(), o, &error));
  ASSERT_TRUE(applyCsvOption("--column", "t=Time", o, &error));
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_FALSE(readImuCsv(fa.path(), o).ok) << "the accelerometer file's 't' is not 'Time'";
  o.columns.clear();
  ASSERT_TRUE(applyCsvOption("--column", "gx=GX", o, &error));
  TempFile fa2("time" + acc.substr(1));  // one time column name for all three files
  ASSERT_TRUE(applyCsvOption("--column", "t=TIME", o, &error));
  const ReadResult r = readImuCsv(fa2.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.has_gyro);
  EXPECT_TRUE(r.has_mag);
  // Kept: 0.10..0.50 (41 samples) and 0.75..0.90 (16); dropped: 10 + 10 outside the gyro's span,
  // 24 in its gap (0.51..0.74).
  ASSERT_EQ(r.samples.size(), 41u + 16u);
  std::size_t with_mag = 0;
  for (const ImuSample& s : r.samples) {
    ASSERT_TRUE(s.has_gyro);
    EXPECT_NEAR(s.gyro.x(), 2.0 * s.t, 1e-9) << s.t;
    EXPECT_NEAR(s.gyro.y(), 1.0 - s.t, 1e-9) << s.t;
    EXPECT_FALSE(s.t > 0.505 && s.t < 0.745) << s.t;
    if (s.has_mag) {
      ++with_mag;
      EXPECT_NEAR(s.mag.x(), 10.0 * s.t * 1e-6, 1e-15) << s.t;
      EXPECT_NEAR(s.mag.z(), -40e-6, 1e-15);
    }
  }
  EXPECT_EQ(with_mag, 41u);  // 0.10..0.50
  auto has_note = [&](const std::string& text) {
    for (const std::string& n : r.notes)
      if (n.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has_note(fg.path() + ": 20 samples dropped outside its time span"));
  EXPECT_TRUE(has_note(fg.path() + ": 24 samples dropped in its gaps"));
  EXPECT_TRUE(has_note(fm.path() + ": 16 samples without it outside its time span"));
  // A gyro file without its columns is named.
  TempFile bad("time,x,y,z\n0,1,2,3\n");
  CsvImportOptions ob;
  ASSERT_TRUE(applyCsvOption("--gyro-file", bad.path(), ob, &error));
  ASSERT_TRUE(applyCsvOption("--column", "t=time", ob, &error));
  const ReadResult rb = readImuCsv(fa2.path(), ob);
  EXPECT_FALSE(rb.ok);
  EXPECT_EQ(rb.error.rfind(bad.path() + ":1: header has no column 'gx' (needs t, gx gy gz", 0), 0u)
      << rb.error;
}

TEST(ReadImuCsv, BadCsvOptionsAndMappingsAreNamed) {
  CsvImportOptions o;
  std::string error;
  EXPECT_FALSE(applyCsvOption("--rate", "100", o, &error));
  EXPECT_FALSE(isCsvOption("--rate"));
  for (const char* flag : {"--time-unit", "--accel-unit", "--gyro-unit", "--mag-unit", "--column"})
    EXPECT_TRUE(isCsvOption(flag)) << flag;
  EXPECT_TRUE(applyCsvOption("--time-unit", "min", o, &error));
  EXPECT_EQ(error, "--time-unit 'min' unknown (ms, ns, s, us)");
  EXPECT_TRUE(applyCsvOption("--column", "ax", o, &error));
  EXPECT_NE(error.find("expected NAME=HEADER"), std::string::npos) << error;
  EXPECT_TRUE(applyCsvOption("--column", "qx=Quat x", o, &error));
  EXPECT_NE(error.find("'qx' is not a column name"), std::string::npos) << error;
  EXPECT_TRUE(applyCsvOption("--column", "ax=A", o, &error));
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_TRUE(applyCsvOption("--column", "ax=B", o, &error));
  EXPECT_NE(error.find("ax is given twice"), std::string::npos) << error;
  // A mapped header that is not in the file is named with the column it was given for.
  TempFile f("t,A,ay,az\n0,1,2,3\n");
  CsvImportOptions m;
  ASSERT_TRUE(applyCsvOption("--column", "ay=Acc y", m, &error));
  const ReadResult r = readImuCsv(f.path(), m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(":1: header has no column 'Acc y' (given for ay)"), std::string::npos)
      << r.error;
}

TEST(ReadImuCsv, MalformedInputNamesLineAndReason) {
  struct Case {
    const char* content;
    const char* expect;
  } cases[] = {
      {"", "empty file"},
      {"t,ax,ay\n", ":1: header has no column 'az'"},
      {"t,ax,ay,az,gx,gy\n", ":1: columns gx gy gz must all be present or all absent"},
      {"t,ax,ay,az\n0,1,2,3\n0.1,1,2\n", ":3: expected 4 fields as in the header, got 3"},
      {"t,ax,ay,az\n0,1,2,3\n0.1,1,nan,3\n", ":3: column ay: 'nan' is not a finite number"},
      {"t,ax,ay,az\n0,1,2,3\n0.2,1,2,3\n0.1,1,2,3\n", ":4: t = 0.1 does not increase"},
      {"t,ax,ay,az\n", "no samples after the header"},
  };
  for (const auto& c : cases) {
    TempFile f(c.content);
    const ReadResult r = readImuCsv(f.path());
    EXPECT_FALSE(r.ok) << c.content;
    EXPECT_NE(r.error.find(c.expect), std::string::npos) << r.error;
    EXPECT_EQ(r.error.rfind(f.path(), 0), 0u) << "error must start with the file name";
  }
  const ReadResult missing = readImuCsv("/nonexistent/x.csv");
  EXPECT_NE(missing.error.find("/nonexistent/x.csv: cannot open"), std::string::npos);
}

// A recording cut inside its last number: the last line has no line end and its field is what
// is left of the number. The forms std::strtod takes but no writer prints ("1.", hexadecimal)
// are refused on any line; a cut the number survives as a number ("0.12" of "0.123456") cannot
// be told from a complete one, and an unterminated last line that is well formed is read.
TEST(ReadImuCsv, LastNumberCutShortIsAnErrorNamingFileLineAndColumn) {
  const std::string head = "t,ax,ay,az\n0,1,2,3\n";
  for (const char* cut : {"1e", "1e-", "-", "1.", ".", "+"}) {
    TempFile f(head + "0.01,1,2," + cut);
    const ReadResult r = readImuCsv(f.path());
    EXPECT_FALSE(r.ok) << cut;
    EXPECT_EQ(r.error, f.path() + ":3: column az: '" + cut +
                           "' is not a finite number (the last line, without a line end: is the "
                           "file cut short?)");
  }
  for (const char* odd : {"1.", "0x1p3", "0x10", "infinity"}) {
    TempFile f(head + "0.01,1," + odd + ",3\n0.02,1,2,3\n");
    const ReadResult r = readImuCsv(f.path());
    EXPECT_FALSE(r.ok) << odd;
    EXPECT_EQ(r.error, f.path() + ":3: column ay: '" + odd + "' is not a finite number");
  }
  TempFile whole(head + "0.01,1,2,0.12");
  const ReadResult r = readImuCsv(whole.path());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.samples[1].accel.z(), 0.12);
  // Numbers as writers print them are still read.
  TempFile forms(head + "0.01,+1.5,-.25,1E+2\n0.02,2e-3,-0,10\n");
  const ReadResult f = readImuCsv(forms.path());
  ASSERT_TRUE(f.ok) << f.error;
  EXPECT_DOUBLE_EQ(f.samples[1].accel.x(), 1.5);
  EXPECT_DOUBLE_EQ(f.samples[1].accel.y(), -0.25);
  EXPECT_DOUBLE_EQ(f.samples[1].accel.z(), 100.0);
  EXPECT_DOUBLE_EQ(f.samples[2].accel.x(), 2e-3);
}

// A spreadsheet's "CSV UTF-8" export starts with a byte-order mark (and has CRLF line ends): the
// first column is still t. A folder given as the recording is named as one, by every reader
// (it opens as an empty stream, which read as "empty file" or "no valid frame, 0 bytes").
TEST(ReadImuCsv, ByteOrderMarkAndFolders) {
  TempFile bom("\xEF\xBB\xBFt,ax,ay,az\r\n0,1,2,3\r\n0.1,4,5,6\r\n");
  const ReadResult r = readImuCsv(bom.path());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.samples[1].t, 0.1);
  EXPECT_DOUBLE_EQ(r.samples[1].accel.z(), 6.0);
  char name[] = "/tmp/pdr_driver_folderXXXXXX";
  const std::string dir = ::mkdtemp(name);
  PdrParser pdr;
  for (const ReadResult& f :
       {readImuCsv(dir), readXsensText(dir), readIndoorLocationTrace(dir, nullptr),
        readByteLog(dir, pdr, 100.0)}) {
    EXPECT_FALSE(f.ok);
    EXPECT_EQ(f.error, dir + ": is a folder, not a file");
  }
  ::rmdir(dir.c_str());
}

TEST(ReadXsensText, GapsKeptAndCounted) {
  TempFile f(
      "Acquisition frequency: 100 Hz\n"
      "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X\tMag_Y\tMag_Z\n"
      "65534.0\t0\t0\t9.8\t0\t0\t0.1\t0.5\t0\t-0.8\n"
      "65535.0\t0\t0\t9.8\t0\t0\t0.1\t0.5\t0\t-0.8\n"
      "2.0\t0\t0\t9.8\t0\t0\t0.1\t0.5\t0\t-0.8\n"  // 0 and 1 missing, across the wrap
      "3.0\t0\t0\t9.8\t0\t0\t0.1\t0.5\t0\t-0.8\n"
      "7.0\t1\t0\t9.8\t0\t0\t0.1\t0.5\t0\t-0.8\n");
  XsensImportOptions o;
  o.mag_field_tesla = 50e-6;
  const ReadResult r = readXsensText(f.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 5u);
  EXPECT_DOUBLE_EQ(r.rate, 100.0);
  EXPECT_EQ(r.gaps, 2u);
  EXPECT_EQ(r.missing_samples, 2u + 3u);
  EXPECT_NEAR(r.samples[0].t, 655.34, 1e-9);
  EXPECT_NEAR(r.samples[2].t, 655.38, 1e-9);  // 65538 / 100
  EXPECT_NEAR(r.samples[4].t, 655.43, 1e-9);
  EXPECT_NEAR(r.samples[0].mag.z(), -40e-6, 1e-15);
  // Without a field strength the normalised field is not imported, and that is said.
  const ReadResult nomag = readXsensText(f.path());
  ASSERT_TRUE(nomag.ok);
  EXPECT_FALSE(nomag.has_mag);
  EXPECT_FALSE(nomag.notes.empty());
}

TEST(ReadXsensText, MalformedInput) {
  struct Case {
    const char* content;
    const char* expect;
  } cases[] = {
      {"Frequency 100\n", ":1: expected 'Acquisition frequency: <f> Hz'"},
      {"Acquisition frequency: 100 Hz\nPacketCounter\tAcc_X\n", ":2: header has no column 'Acc_Y'"},
      {"Acquisition frequency: 100 Hz\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n"
       "5\t0\t0\t0\t0\t0\t0\n5\t0\t0\t0\t0\t0\t0\n",
       ":4: PacketCounter 5 does not advance"},
      {"Acquisition frequency: 100 Hz\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n"
       "5.5\t0\t0\t0\t0\t0\t0\n",
       ":3: PacketCounter '5.5' is not an integer"},
      {"Acquisition frequency: 100 Hz\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n"
       "5\t0\t0\t0\t0\tx\t0\n",
       ":3: column Gyr_Y: 'x' is not a finite number"},
  };
  for (const auto& c : cases) {
    TempFile f(c.content);
    const ReadResult r = readXsensText(f.path());
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(c.expect), std::string::npos) << r.error;
  }
}

// A column named twice (which one holds the values?) is refused, as in a CSV recording; the
// reader took the last one.
TEST(ReadXsensText, ColumnNamedTwiceIsRefused) {
  TempFile f(
      "Acquisition frequency: 100 Hz\nPacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z"
      "\tAcc_X\n5\t1\t0\t0\t0\t0\t0\t2\n");
  const ReadResult r = readXsensText(f.path());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, f.path() + ":2: column 'Acc_X' appears twice");
}

// The first trial of the folder (sorted names), read against physics while the walker stands
// before the walk (up to 3 s before the trial's TrialBoundaries start in its JSON).
TEST(ReadXsensText, RealIpolTrial) {
  const std::string dir = pdr_driver_test::datasetsDir() + "/ipol-gait-dev";
  const std::string trial = pdr_driver_test::firstWithSuffix(dir, "_lb.txt");
  if (trial.empty()) {
    std::printf("[ SKIP ] xsens reader on a real trial: no <trial>_lb.txt in %s\n", dir.c_str());
    GTEST_SKIP() << "dataset absent: " << dir;
  }
  const std::string path = dir + "/" + trial + "_lb.txt", json = dir + "/" + trial + ".json";
  const ReadResult r = readXsensText(path);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GT(r.samples.size(), 1000u) << path;  // a 20 m walk at 100 Hz lasts more than 10 s
  // The walk's first sample (TrialBoundaries [start, end], sample n at n / rate s).
  std::ifstream json_in(json);
  const std::string meta((std::istreambuf_iterator<char>(json_in)), {});
  const std::size_t key = meta.find("\"TrialBoundaries\"");
  double start = NAN;
  ASSERT_TRUE(key != std::string::npos &&
              std::sscanf(meta.c_str() + key, "\"TrialBoundaries\" : [ %lf", &start) == 1)
      << json << ": no TrialBoundaries [start, end]";
  // Every counter value is either a sample or a counted missing packet.
  const double span_samples = (r.samples.back().t - r.samples.front().t) * r.rate + 1.0;
  // Physics: still before the walk starts: |a| = g, |w| ~ 0.
  double na = 0.0, nw = 0.0;
  std::size_t still = 0;
  for (const auto& s : r.samples) {
    if (still == 300 || s.t * r.rate >= start) break;
    na += s.accel.norm();
    nw += s.gyro.norm();
    ++still;
  }
  na /= still;
  nw /= still;
  std::printf(
      "[ FIGURE ] ipol %s_lb: %zu samples at %.0f Hz over %.2f s, %zu missing packets in "
      "%zu gaps, still |a| %.3f m/s^2, |w| %.4f rad/s\n",
      trial.c_str(), r.samples.size(), r.rate, r.samples.back().t - r.samples.front().t,
      r.missing_samples, r.gaps, na, nw);
  EXPECT_NEAR(span_samples, static_cast<double>(r.samples.size() + r.missing_samples), 1e-6);
  EXPECT_GE(still, 100u) << json << ": less than 1 s of standing before TrialBoundaries";
  // This unit reads about 3% high at rest (README: Acc_X 8.2, Acc_Z 5.9): within 5% of g.
  EXPECT_NEAR(na, g, 0.05 * g);
  EXPECT_LT(nw, 0.05);
}

TEST(ReadImuCsv, RealIndoorLocationTrace) {
  const std::string dir = pdr_driver_test::datasetsDir() + "/indoor-location-site1-f1/traces";
  const std::string id = pdr_driver_test::firstWithSuffix(dir, ".imu.csv");
  if (id.empty()) {
    std::printf("[ SKIP ] imu.csv reader on a real trace: no <id>.imu.csv in %s\n", dir.c_str());
    GTEST_SKIP() << "dataset absent: " << dir;
  }
  const std::string file = id + ".imu.csv";
  const ReadResult r = readImuCsv(dir + "/" + file);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.has_gyro);
  EXPECT_TRUE(r.has_mag);
  double na = 0.0, nm = 0.0;
  for (const auto& s : r.samples) {
    na += s.accel.norm() / r.samples.size();
    nm += s.mag.norm() / r.samples.size();
  }
  EXPECT_NEAR(na, g, 1.0);  // walking: the mean of |a| stays near g
  EXPECT_GT(nm, 15e-6);     // the Earth's field (indoors, disturbed) is tens of uT
  EXPECT_LT(nm, 120e-6);
  std::printf(
      "[ FIGURE ] indoor trace %s: %zu samples, %.1f s, mean |a| %.2f m/s^2, mean |B| "
      "%.1f uT\n",
      file.c_str(), r.samples.size(), r.samples.back().t - r.samples.front().t, na, nm * 1e6);
}

// A trace in the competition's layout, values chosen by hand: the gyro is logged between the
// accelerometer's stamps (linear interpolation checked), one line runs into the next, Wi-Fi and
// rotation-vector lines are counted, a repeated millisecond is left out and counted.
TEST(ReadIndoorLocationTrace, SyntheticTraceByHand) {
  TempFile f(
      "#\tstartTime:1574572522274\n"
      "#\tSiteID:abc\tSiteName:Mall\tFloorId:f1\tFloorName:F1\n"
      "#\tBrand:OPPO\tModel:PBCM10\tAndroidName:8.1.0\tAPILevel:27\t\n"
      "1574572522291\tTYPE_WAYPOINT\t208.5\t216.25\n"
      "1574572522400\tTYPE_ACCELEROMETER\t0.5\t-0.25\t9.75\t2\n"
      "1574572522400\tTYPE_MAGNETIC_FIELD\t-31.0\t-5.0\t-24.0\t3\n"
      "1574572522400\tTYPE_ROTATION_VECTOR\t0.05\t0.03\t-0.74\t3\n"
      "1574572522410\tTYPE_GYROSCOPE\t0.1\t0.2\t-0.3\t3\n"
      "1574572522420\tTYPE_ACCELEROMETER\t1.5\t0.75\t8.75\t21574572522430\tTYPE_GYROSCOPE\t0.3"
      "\t0.4\t-0.1\t3\n"
      "1574572522420\tTYPE_WIFI\tssid\tbssid\t-80\t2412\t1574572522000\n"
      "1574572522420\tTYPE_MAGNETIC_FIELD\t-33.0\t-7.0\t-22.0\t3\n"
      "1574572522420\tTYPE_MAGNETIC_FIELD\t-99.0\t-99.0\t-99.0\t3\n"
      "\n"
      "1574572522440\tTYPE_ACCELEROMETER\t2.5\t1.75\t7.75\t2\n"
      "1574572529000\tTYPE_WAYPOINT\t210\t220.5\n");
  std::vector<Waypoint> waypoints;
  const ReadResult r = readIndoorLocationTrace(f.path(), &waypoints);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.has_gyro);
  EXPECT_TRUE(r.has_mag);
  EXPECT_EQ(r.blank_lines, 1u);
  // Accelerometer stamps 0.400 / 0.420 / 0.440; the gyro spans 0.410-0.430, so only 0.420 has
  // one: halfway between (0.1, 0.2, -0.3) and (0.3, 0.4, -0.1). The others are dropped.
  ASSERT_EQ(r.samples.size(), 1u);
  const ImuSample& s = r.samples[0];
  EXPECT_NEAR(s.t, 1574572522.420, 1e-6);
  EXPECT_NEAR(s.accel.x(), 1.5, 1e-12);
  EXPECT_NEAR(s.accel.y(), 0.75, 1e-12);
  EXPECT_NEAR(s.accel.z(), 8.75, 1e-12);
  EXPECT_NEAR(s.gyro.x(), 0.2, 1e-12);
  EXPECT_NEAR(s.gyro.y(), 0.3, 1e-12);
  EXPECT_NEAR(s.gyro.z(), -0.2, 1e-12);
  ASSERT_TRUE(s.has_mag);  // the first reading at 0.420 (the repeated millisecond left out)
  EXPECT_NEAR(s.mag.x(), -33e-6, 1e-15);
  EXPECT_NEAR(s.mag.z(), -22e-6, 1e-15);
  ASSERT_EQ(waypoints.size(), 2u);
  EXPECT_NEAR(waypoints[0].t, 1574572522.291, 1e-6);
  EXPECT_DOUBLE_EQ(waypoints[0].x, 208.5);
  EXPECT_DOUBLE_EQ(waypoints[0].y, 216.25);
  EXPECT_DOUBLE_EQ(waypoints[1].y, 220.5);
  std::string notes;
  for (const std::string& n : r.notes) notes += n + "\n";
  EXPECT_NE(notes.find("SiteName Mall, SiteID abc, FloorName F1, Brand OPPO, Model PBCM10"),
            std::string::npos)
      << notes;
  EXPECT_NE(notes.find("1 lines ran into the next one and were split (first: line 9)"),
            std::string::npos)
      << notes;
  EXPECT_NE(notes.find("TYPE_WIFI: 1 lines not imported"), std::string::npos) << notes;
  EXPECT_NE(notes.find("TYPE_ROTATION_VECTOR: 1 lines not imported"), std::string::npos) << notes;
  EXPECT_NE(notes.find("1 readings at the same millisecond"), std::string::npos) << notes;
  EXPECT_NE(notes.find("2 samples dropped outside its time span"), std::string::npos) << notes;
}

// A trace cut inside its last line: the error names the line and says the file may be cut short
// (the same line with its line end is the plain error).
TEST(ReadIndoorLocationTrace, CutLastLineIsNamedAsPossiblyCutShort) {
  const std::string head = "1000000000000\tTYPE_ACCELEROMETER\t0\t0\t9.8\t2\n";
  const std::string note = " (the last line, without a line end: is the file cut short?)";
  const std::pair<const char*, std::string> cuts[] = {
      {"1000000000020\tTYPE_ACCELEROMETER\t0\t0\t9.",
       "TYPE_ACCELEROMETER value 3: '9.' is not a finite number"},
      {"1000000000020\tTYPE_ACCELEROMETER\t0\t0", "TYPE_ACCELEROMETER: expected 3 values, got 2"},
      {"10000000", "expected <Unix time ms> TYPE_<KIND> <values>, got '10000000'"}};
  for (const auto& [cut, message] : cuts) {
    TempFile f(head + cut);
    const ReadResult r = readIndoorLocationTrace(f.path(), nullptr);
    EXPECT_FALSE(r.ok) << cut;
    EXPECT_EQ(r.error, f.path() + ":2: " + message + note);
    TempFile ended(head + cut + "\n");
    const ReadResult e = readIndoorLocationTrace(ended.path(), nullptr);
    EXPECT_FALSE(e.ok) << cut;
    EXPECT_EQ(e.error, ended.path() + ":2: " + message);
  }
}

TEST(ReadIndoorLocationTrace, UncalibratedStreamsAndAccelerometerOnly) {
  TempFile f(
      "1000000000000\tTYPE_ACCELEROMETER\t0\t0\t9.8\t2\n"
      "1000000000000\tTYPE_ACCELEROMETER_UNCALIBRATED\t0.25\t0\t9.5\t0.0\t0.0\t0.0\t3\n"
      "1000000000020\tTYPE_ACCELEROMETER\t0\t0\t9.8\t2\n"
      "1000000000020\tTYPE_ACCELEROMETER_UNCALIBRATED\t0.5\t0\t9.5\t0.0\t0.0\t0.0\t3\n");
  ReadResult r = readIndoorLocationTrace(f.path(), nullptr);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.has_gyro);
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.samples[1].accel.x(), 0.0);
  IndoorLocationOptions o;
  o.uncalibrated = true;
  r = readIndoorLocationTrace(f.path(), nullptr, o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.samples[1].accel.x(), 0.5);
  EXPECT_NEAR(r.samples[1].t - r.samples[0].t, 0.020, 1e-6);  // Unix seconds: ulp 1.2e-7
  bool accel_only_noted = false;
  for (const std::string& n : r.notes)
    accel_only_noted |= n.find("no TYPE_GYROSCOPE_UNCALIBRATED lines") != std::string::npos;
  EXPECT_TRUE(accel_only_noted);
}

TEST(ReadIndoorLocationTrace, MalformedInputNamesLineAndReason) {
  const auto errorOf = [](const std::string& content, std::string* path) {
    TempFile f(content);
    *path = f.path();
    return readIndoorLocationTrace(f.path(), nullptr).error;
  };
  std::string p;
  std::string e = errorOf(
      "#\tstartTime:1\n1000000000000\tTYPE_ACCELEROMETER\t0\t0\t9.8\t2\n"
      "1000000000010\tTYPE_GYROSCOPE\t0\tx\t0\t3\n",
      &p);
  EXPECT_EQ(e, p + ":3: TYPE_GYROSCOPE value 2: 'x' is not a finite number");
  e = errorOf(
      "1000000000020\tTYPE_ACCELEROMETER\t0\t0\t9.8\t2\n"
      "1000000000010\tTYPE_ACCELEROMETER\t0\t0\t9.8\t2\n",
      &p);
  EXPECT_EQ(e, p + ":2: TYPE_ACCELEROMETER at 1000000000010 ms is earlier than the one before it");
  e = errorOf("1000000000020\tTYPE_ACCELEROMETER\t0\t9.8\n", &p);
  EXPECT_EQ(e, p + ":1: TYPE_ACCELEROMETER: expected 3 values, got 2");
  e = errorOf("12:00:01\tTYPE_ACCELEROMETER\t0\t0\t9.8\n", &p);
  EXPECT_EQ(e, p + ":1: expected <Unix time ms> TYPE_<KIND> <values>, got '12:00:01'");
  e = errorOf("1000000000020\tTYPE_ACCELEROMETER\t0\t0\t9.8\tTYPE_GYROSCOPE\t0\t0\t0\n", &p);
  EXPECT_EQ(e,
            p + ":1: 'TYPE_GYROSCOPE' in the middle of the line, without a record time before it");
  e = errorOf("1000000000020\tTYPE_WIFI\ta\tb\n", &p);
  EXPECT_EQ(e, p + ": no TYPE_ACCELEROMETER lines");
  EXPECT_EQ(readIndoorLocationTrace("/nonexistent/trace.txt", nullptr).error,
            "/nonexistent/trace.txt: cannot open (No such file or directory)");
}

// A real site-1 walk (converted to CSV in the data set) written back in the competition's
// layout, one record per sensor and stamp plus lines of other kinds, reads back as readImuCsv
// reads the CSV.
TEST(ReadIndoorLocationTrace, RealWalkInTheCompetitionLayout) {
  const std::string dir = pdr_driver_test::datasetsDir() + "/indoor-location-site1-f1/traces";
  const std::string id = pdr_driver_test::firstWithSuffix(dir, ".imu.csv");
  if (id.empty()) {
    std::printf("[ SKIP ] competition layout on a real trace: no <id>.imu.csv in %s\n",
                dir.c_str());
    GTEST_SKIP() << "dataset absent: " << dir;
  }
  const ReadResult csv = readImuCsv(dir + "/" + id + ".imu.csv");
  ASSERT_TRUE(csv.ok) << csv.error;
  std::ifstream wp_in(dir + "/" + id + ".waypoints.csv");
  std::vector<Waypoint> truth;
  std::string line;
  std::getline(wp_in, line);
  while (std::getline(wp_in, line)) {
    Waypoint w;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &w.t, &w.x, &w.y) == 3) truth.push_back(w);
  }
  ASSERT_FALSE(truth.empty());
  std::ostringstream txt;
  txt.precision(10);
  txt << "#\tstartTime:" << std::llround(csv.samples.front().t * 1e3) << "\n";
  std::size_t next_wp = 0;
  for (const ImuSample& s : csv.samples) {
    const long long ms = std::llround(s.t * 1e3);
    while (next_wp < truth.size() && truth[next_wp].t <= s.t) {
      txt << std::llround(truth[next_wp].t * 1e3) << "\tTYPE_WAYPOINT\t" << truth[next_wp].x << "\t"
          << truth[next_wp].y << "\n";
      ++next_wp;
    }
    txt << ms << "\tTYPE_ACCELEROMETER\t" << s.accel.x() << "\t" << s.accel.y() << "\t"
        << s.accel.z() << "\t3\n";
    txt << ms << "\tTYPE_MAGNETIC_FIELD\t" << s.mag.x() * 1e6 << "\t" << s.mag.y() * 1e6 << "\t"
        << s.mag.z() * 1e6 << "\t3\n";
    txt << ms << "\tTYPE_GYROSCOPE\t" << s.gyro.x() << "\t" << s.gyro.y() << "\t" << s.gyro.z()
        << "\t3\n";
    txt << ms << "\tTYPE_ROTATION_VECTOR\t0.05\t0.03\t-0.74\t3\n";
  }
  for (; next_wp < truth.size(); ++next_wp)
    txt << std::llround(truth[next_wp].t * 1e3) << "\tTYPE_WAYPOINT\t" << truth[next_wp].x << "\t"
        << truth[next_wp].y << "\n";
  TempFile f(txt.str());
  std::vector<Waypoint> waypoints;
  const ReadResult r = readIndoorLocationTrace(f.path(), &waypoints);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), csv.samples.size());
  double worst_a = 0.0, worst_g = 0.0, worst_m = 0.0, worst_t = 0.0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const ImuSample &a = r.samples[k], &b = csv.samples[k];
    worst_t = std::max(worst_t, std::abs(a.t - b.t));
    worst_a = std::max(worst_a, (a.accel - b.accel).norm());
    worst_g = std::max(worst_g, (a.gyro - b.gyro).norm());
    worst_m = std::max(worst_m, (a.mag - b.mag).norm());
  }
  EXPECT_LT(worst_t, 0.6e-3);  // the CSV's stamps rounded to the millisecond
  EXPECT_LT(worst_a, 1e-6);
  EXPECT_LT(worst_g, 1e-6);
  EXPECT_LT(worst_m, 1e-11);
  ASSERT_EQ(waypoints.size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_NEAR(waypoints[k].x, truth[k].x, 1e-6);
    EXPECT_NEAR(waypoints[k].y, truth[k].y, 1e-6);
  }
  std::printf(
      "[ FIGURE ] indoor trace %s in the competition layout: %zu samples, %zu waypoints read "
      "back; worst differences to the CSV: t %.2g s, accel %.2g m/s^2, gyro %.2g rad/s\n",
      id.c_str(), r.samples.size(), waypoints.size(), worst_t, worst_a, worst_g);
}

TEST(ReadByteLog, PdrLogKeepsDeviceTimeAndCountsLostFrames) {
  std::string bytes = "garbage";
  for (int i = 0; i < 20; ++i) {
    if (i == 7 || i == 8) continue;  // lost
    pdr_raw_sample_t s{};
    s.flags = PDR_FLAG_GYRO;
    s.accel_fs_g = 16;
    s.gyro_fs_dps = 2000;
    s.accel[2] = 2048;
    uint8_t buf[PDR_MAX_FRAME_SIZE];
    const size_t n = pdr_encode_raw_sample(buf, sizeof buf, static_cast<uint16_t>(i),
                                           5000000u + static_cast<uint32_t>(i) * 10000u, &s);
    bytes.append(reinterpret_cast<char*>(buf), n);
  }
  TempFile f(bytes);
  PdrParser p;
  const ReadResult r = readByteLog(f.path(), p, 0.0);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 18u);
  EXPECT_DOUBLE_EQ(r.samples[0].t, 0.0);
  EXPECT_NEAR(r.samples[7].t, 0.09, 1e-9);  // frame 9: the gap stays in the time line
  EXPECT_EQ(r.gaps, 1u);
  EXPECT_EQ(r.missing_samples, 2u);
  EXPECT_NEAR(r.samples[3].accel.z(), g, 1e-12);
  EXPECT_TRUE(r.notes.size() == 1 && r.notes[0].find("bytes skipped") != std::string::npos)
      << r.notes.size();  // the garbage prefix; the log ends on a whole frame
  // The log cut inside its last frame (head -c): that frame is left out, and said so.
  TempFile cut(bytes.substr(0, bytes.size() - 5));
  PdrParser pc;
  const ReadResult rc = readByteLog(cut.path(), pc, 0.0);
  ASSERT_TRUE(rc.ok) << rc.error;
  EXPECT_EQ(rc.samples.size(), 17u);
  const std::size_t frame = (bytes.size() - 7) / 18;  // the encoded frames are all one size
  const std::string note = "the log ends inside a frame: its last " + std::to_string(frame - 5) +
                           " bytes are not imported";
  EXPECT_NE(std::find(rc.notes.begin(), rc.notes.end(), note), rc.notes.end())
      << (rc.notes.empty() ? "no notes" : rc.notes.back());
}

TEST(ReadByteLog, WitmotionLogNeedsARateWithoutTimeFrames) {
  std::string bytes;
  for (int i = 0; i < 10; ++i) {
    ImuSample s;
    s.accel = {0, 0, g};
    s.has_mag = true;
    s.mag = {20e-6, 0, -40e-6};
    const auto b = encodeWitmotionSample(s, WitmotionRanges{});
    bytes.append(b.begin(), b.end());
  }
  TempFile f(bytes);
  WitmotionParser p0;
  const ReadResult no_rate = readByteLog(f.path(), p0, 0.0);
  EXPECT_FALSE(no_rate.ok);
  // The error says a rate is missing; the tool names its option for it (the reader names none).
  EXPECT_NE(no_rate.error.find(f.path() + ": the samples carry no device time"), std::string::npos)
      << no_rate.error;
  EXPECT_EQ(no_rate.setting, ReadResult::Setting::kRate);
  EXPECT_EQ(no_rate.error.find("--"), std::string::npos) << no_rate.error;
  WitmotionParser p;
  const ReadResult r = readByteLog(f.path(), p, 50.0);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 10u);
  EXPECT_NEAR(r.samples[9].t, 9 / 50.0, 1e-12);
  EXPECT_TRUE(r.samples[9].has_mag);
  EXPECT_NEAR(r.samples[9].mag.z(), -40e-6, 1e-7);
}

namespace {

bool hasNote(const ReadResult& r, const std::string& text) {
  return std::any_of(r.notes.begin(), r.notes.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

}  // namespace

// A p column in the main file: readings at their rows' t, in each unit (the same pressures
// written in Pa, hPa, kPa and mbar read back as the same pascals); empty p fields are rows
// without a reading, counted.
TEST(ReadImuCsv, PressureColumnAtItsRowsInEachUnit) {
  const double pa[] = {100050.0, 100037.5};  // rows 1 and 4; rows 2 and 3 without a reading
  for (const auto& [unit, per_unit] : std::vector<std::pair<std::string, double>>{
           {"Pa", 1.0}, {"hPa", 100.0}, {"kPa", 1000.0}, {"mbar", 100.0}}) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "t,ax,ay,az,p\n0.00,0,0,9.8,%.6f\n0.01,0,0,9.8,\n0.02,0,0,9.8,\n"
                  "0.03,0,0,9.8,%.6f\n",
                  pa[0] / per_unit, pa[1] / per_unit);
    TempFile f(text);
    CsvImportOptions o;
    std::string error;
    ASSERT_TRUE(applyCsvOption("--pressure-unit", unit, o, &error));
    ASSERT_TRUE(error.empty()) << error;
    const ReadResult r = readImuCsv(f.path(), o);
    ASSERT_TRUE(r.ok) << unit << ": " << r.error;
    EXPECT_EQ(r.samples.size(), 4u);
    ASSERT_EQ(r.pressures.size(), 2u) << unit;
    EXPECT_DOUBLE_EQ(r.pressures[0].t, 0.0);
    EXPECT_DOUBLE_EQ(r.pressures[1].t, 0.03);
    EXPECT_NEAR(r.pressures[0].pressure, pa[0], 1e-6) << unit;
    EXPECT_NEAR(r.pressures[1].pressure, pa[1], 1e-6) << unit;
    EXPECT_TRUE(hasNote(r, "2 pressure readings (p, from " + f.path() + ")"));
    EXPECT_TRUE(hasNote(r, "2 rows with an empty p (no reading)"));
  }
  // The default is hPa (Android's unit); a file without p has none.
  TempFile hpa("t,ax,ay,az,p\n0,0,0,9.8,1013.25\n");
  const ReadResult d = readImuCsv(hpa.path());
  ASSERT_TRUE(d.ok) << d.error;
  ASSERT_EQ(d.pressures.size(), 1u);
  EXPECT_DOUBLE_EQ(d.pressures[0].pressure, 101325.0);
  TempFile none("t,ax,ay,az\n0,0,0,9.8\n");
  const ReadResult n = readImuCsv(none.path());
  ASSERT_TRUE(n.ok) << n.error;
  EXPECT_TRUE(n.pressures.empty());
  EXPECT_FALSE(hasNote(n, "pressure"));
}

// A reading that is not a barometer's in the unit given (a wrong unit) is an error naming the
// file, the line and the unit that would fit, and saying the unit is the setting to look at
// (the tools name their option for it); a bad unit name lists the known ones.
TEST(ReadImuCsv, ImplausiblePressureNamesFileLineAndUnitOption) {
  struct Case {
    const char* unit;
    const char* value;
    std::string expect;
  } cases[] = {
      {"hPa", "101325",
       "p = 101325 read as hPa is 101325 hPa, not a barometer's reading (300-1100 hPa): Pa would "
       "read it as 1013.25 hPa"},
      {"Pa", "1013.25",
       "p = 1013.25 read as Pa is 10.1325 hPa, not a barometer's reading (300-1100 hPa): hPa "
       "would read it as 1013.25 hPa"},
      {"mbar", "101.325",
       "p = 101.325 read as mbar is 101.325 hPa, not a barometer's reading (300-1100 hPa): kPa "
       "would read it as 1013.25 hPa"},
      {"hPa", "0", "p = 0 read as hPa is 0 hPa, not a barometer's reading (300-1100 hPa)"},
  };
  for (const Case& c : cases) {
    TempFile f(std::string("t,ax,ay,az,p\n0,0,0,9.8,\n0.01,0,0,9.8,") + c.value + "\n");
    CsvImportOptions o;
    std::string error;
    applyCsvOption("--pressure-unit", c.unit, o, &error);
    ASSERT_TRUE(error.empty()) << error;
    const ReadResult r = readImuCsv(f.path(), o);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, f.path() + ":3: " + c.expect);
    EXPECT_EQ(r.setting, ReadResult::Setting::kPressureUnit);
  }
  TempFile word("t,ax,ay,az,p\n0,0,0,9.8,n/a\n");
  EXPECT_EQ(readImuCsv(word.path()).error,
            word.path() + ":2: column p: 'n/a' is not a finite number");
  CsvImportOptions o;
  std::string error;
  for (const char* flag : {"--pressure-unit", "--pressure-file"})
    EXPECT_TRUE(isCsvOption(flag)) << flag;
  EXPECT_TRUE(applyCsvOption("--pressure-unit", "psi", o, &error));
  EXPECT_EQ(error, "--pressure-unit 'psi' unknown (Pa, hPa, kPa, mbar)");
  EXPECT_TRUE(applyCsvOption("--pressure-file", "", o, &error));
  EXPECT_EQ(error, "--pressure-file needs a file name");
  EXPECT_TRUE(applyCsvOption("--column", "p=Pressure (hPa)", o, &error));
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(o.columns["p"], "Pressure (hPa)");
}

// phyphox's exports, one file per experiment: "Acceleration with g" (Time (s), Acceleration
// x/y/z (m/s^2), Absolute acceleration (m/s^2)) and "Pressure" (Time (s), Pressure (hPa), the
// layout of phyphox's pressure.phyphox export set), written here from that layout. They import
// with --column and --pressure-file alone; the barometer keeps its own stamps (5 Hz, not on the
// accelerometer's 100 Hz grid).
TEST(ReadImuCsv, PhyphoxPressureExportImportsWithColumnOptionsOnly) {
  std::string acc =
      "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\",\"Acceleration z "
      "(m/s^2)\",\"Absolute acceleration (m/s^2)\"\n";
  std::string baro = "\"Time (s)\",\"Pressure (hPa)\"\n";
  char row[160];
  for (int k = 0; k < 200; ++k) {
    std::snprintf(row, sizeof row, "%.9E,%.9E,%.9E,%.9E,%.9E\n", 0.004 + 0.01 * k, 0.1, 0.2, 9.8,
                  9.80255);
    acc += row;
  }
  std::vector<double> t_baro, hpa;
  for (int k = 0; k < 10; ++k) {
    t_baro.push_back(0.0173 + 0.2 * k);
    hpa.push_back(1009.8125 - 0.0125 * k);  // climbing: about 1 dm a reading
    std::snprintf(row, sizeof row, "%.9E,%.9E\n", t_baro.back(), hpa.back());
    baro += row;
  }
  TempFile fa(acc), fp(baro);
  CsvImportOptions o;
  std::string error;
  for (const char* c : {"t=Time (s)", "ax=Acceleration x (m/s^2)", "ay=Acceleration y (m/s^2)",
                        "az=Acceleration z (m/s^2)", "p=Pressure (hPa)"}) {
    ASSERT_TRUE(applyCsvOption("--column", c, o, &error));
    ASSERT_TRUE(error.empty()) << error;
  }
  ASSERT_TRUE(applyCsvOption("--pressure-file", fp.path(), o, &error));
  const ReadResult r = readImuCsv(fa.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.samples.size(), 200u);
  ASSERT_EQ(r.pressures.size(), 10u);
  for (std::size_t k = 0; k < r.pressures.size(); ++k) {
    EXPECT_NEAR(r.pressures[k].t, t_baro[k], 1e-12) << k;
    EXPECT_NEAR(r.pressures[k].pressure, hpa[k] * 100.0, 1e-6) << k;
  }
  EXPECT_TRUE(hasNote(r, "10 pressure readings (p, from " + fp.path() + ")"));
  EXPECT_TRUE(hasNote(r, "column 'Absolute acceleration (m/s^2)' ignored"));
  // The accelerometer's samples are untouched by the barometer.
  EXPECT_NEAR(r.samples[7].t, 0.074, 1e-12);
  EXPECT_NEAR(r.samples[7].accel.z(), 9.8, 1e-12);
}

// Sensor Logger's Barometer.csv (time [ns, Unix], seconds_elapsed, relativeAltitude, pressure
// [hPa]) beside its Accelerometer.csv (time, seconds_elapsed, z, y, x), written here from that
// layout.
TEST(ReadImuCsv, SensorLoggerBarometerFile) {
  TempFile fa(
      "time,seconds_elapsed,z,y,x\n"
      "1732998717100000000,0.27,9.81,0.1,0.2\n"
      "1732998717110000000,0.28,9.79,0.1,0.2\n"
      "1732998717120000000,0.29,9.80,0.1,0.2\n");
  TempFile fp(
      "time,seconds_elapsed,relativeAltitude,pressure\n"
      "1732998717131310600,0.302310546875,0,1007.3588256835938\n"
      "1732998717171307800,0.342307861328125,0.0158538818359375,1007.3571166992188\n");
  CsvImportOptions o;
  std::string error;
  for (const auto& [flag, value] :
       std::vector<std::pair<std::string, std::string>>{{"--time-unit", "ns"},
                                                        {"--column", "t=time"},
                                                        {"--column", "ax=x"},
                                                        {"--column", "ay=y"},
                                                        {"--column", "az=z"},
                                                        {"--column", "p=pressure"},
                                                        {"--pressure-file", fp.path()}}) {
    ASSERT_TRUE(applyCsvOption(flag, value, o, &error));
    ASSERT_TRUE(error.empty()) << error;
  }
  const ReadResult r = readImuCsv(fa.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.samples[0].accel.x(), 0.2);
  ASSERT_EQ(r.pressures.size(), 2u);
  EXPECT_NEAR(r.pressures[0].t, 1732998717.1313106, 1e-6);
  EXPECT_NEAR(r.pressures[1].t, 1732998717.1713078, 1e-6);
  EXPECT_NEAR(r.pressures[0].pressure, 100735.88256835938, 1e-6);
  EXPECT_NEAR(r.pressures[1].pressure, 100735.71166992188, 1e-6);
  EXPECT_TRUE(hasNote(r, fp.path() + ": column 'relativeAltitude' ignored"));
}

// A pressure file's errors name that file and its line.
TEST(ReadImuCsv, PressureFileErrorsNameItsFileAndLine) {
  TempFile fa("t,ax,ay,az\n0,0,0,9.8\n1,0,0,9.8\n");
  struct Case {
    std::string content;
    std::string expect;  // after the pressure file's path
  } cases[] = {
      {"t,pressure\n0,1000\n",
       ":1: header has no column 'p' (a pressure file needs t, p; other header names are given "
       "as NAME=HEADER)"},
      {"t,p\n0.5,1000\n0.4,1000\n", ":3: t = 0.4 does not increase (previous row at 0.500000)"},
      {"t,p\n0.5,1000\n0.6,\n", ":3: column p: '' is not a finite number"},
      {"t,p\n0.5,1000\n0.6,100000\n",
       ":3: p = 100000 read as hPa is 100000 hPa, not a barometer's reading (300-1100 hPa): Pa "
       "would read it as 1000 hPa"},
      {"t,p\n", ": no readings after the header"},
      {"\n", ": empty file (a header row t,p is needed)"},
  };
  for (const Case& c : cases) {
    TempFile fp(c.content);
    CsvImportOptions o;
    o.pressure_file = fp.path();
    const ReadResult r = readImuCsv(fa.path(), o);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, fp.path() + c.expect);
  }
  CsvImportOptions missing;
  missing.pressure_file = "/nonexistent/Pressure.csv";
  EXPECT_EQ(readImuCsv(fa.path(), missing).error.rfind("/nonexistent/Pressure.csv: cannot open", 0),
            0u);
}

// WitMotion 0x56 frames in a byte log: stamped as the sample of their period, as imu_driver
// stamps them live; one before any sample has no period (counted); a second one in a period
// replaces the first (counted).
TEST(ReadByteLog, WitmotionPressureFramesStampedAsTheirPeriodsSample) {
  const auto head = encodeWitmotionPressure(90000, 0);
  std::string bytes(head.begin(), head.end());
  WitmotionEncodeOptions time_frames;
  time_frames.time_frame = true;
  for (int i = 0; i < 10; ++i) {
    ImuSample s;
    s.t = 3600.0 + 0.02 * i;
    s.accel = {0, 0, g};
    s.has_gyro = true;
    const auto b = encodeWitmotionSample(s, WitmotionRanges{}, time_frames);
    bytes.append(b.begin(), b.end());
    const auto p = encodeWitmotionPressure(101325 - 3 * i, 1234);
    bytes.append(p.begin(), p.end());
  }
  const auto again = encodeWitmotionPressure(101000, 0);  // a second one in the last period
  bytes.append(again.begin(), again.end());
  TempFile f(bytes);
  WitmotionParser parser;
  const ReadResult r = readByteLog(f.path(), parser, 0.0);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 10u);
  ASSERT_EQ(r.pressures.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(r.pressures[i].t, r.samples[i].t) << i;
    EXPECT_NEAR(r.pressures[i].t, 0.02 * i, 1e-9) << i;
    if (i < 9) {
      EXPECT_EQ(r.pressures[i].pressure, 101325.0 - 3 * i) << i;
    }
  }
  EXPECT_EQ(r.pressures[9].pressure, 101000.0);
  EXPECT_TRUE(hasNote(r, "10 pressure readings (stamped as the sample of their period)"));
  EXPECT_TRUE(hasNote(r, "1 pressure frames before the first sample not imported"));
  EXPECT_TRUE(hasNote(r, "1 pressure frames replaced by a newer one in the same period"));
}

// CsvImportOptions::drop_repeated_rows (Sensor Logger's preset): a row repeating the one before
// it (same t, same values) is left out and counted, in the samples' file and in a pressure file;
// the same t with other values is an error naming the line; off, a repeated t is an error.
TEST(ReadImuCsv, RepeatedRowsDroppedOnlyWhenAskedAndOnlyWhenIdentical) {
  const TempFile acc("t,ax,ay,az\n1.00,0,0,9.8\n1.01,0,0,9.7\n1.01,0,0,9.7\n1.02,0,0,9.6\n");
  const TempFile baro("t,p\n1.0,1001.5\n1.0,1001.5\n1.5,1001.25\n");
  CsvImportOptions o;
  o.pressure_file = baro.path();
  ReadResult r = readImuCsv(acc.path(), o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(acc.path() + ":4: t = 1.01 does not increase"), std::string::npos)
      << r.error;
  o.drop_repeated_rows = true;
  r = readImuCsv(acc.path(), o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.samples[2].t, 1.02);
  EXPECT_DOUBLE_EQ(r.samples[2].accel.z(), 9.6);
  ASSERT_EQ(r.pressures.size(), 2u);
  EXPECT_DOUBLE_EQ(r.pressures[1].pressure, 100125.0);
  const std::string note = "1 rows repeating the previous row (same t and values) left out";
  EXPECT_NE(std::find(r.notes.begin(), r.notes.end(), note), r.notes.end());
  EXPECT_NE(std::find(r.notes.begin(), r.notes.end(), baro.path() + ": " + note), r.notes.end());
  const TempFile other("t,ax,ay,az\n1.00,0,0,9.8\n1.00,0,0,9.7\n");
  r = readImuCsv(other.path(), o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(other.path() + ":3: t = 1.00 repeats the previous row's time"),
            std::string::npos)
      << r.error;
  const TempFile other_baro("t,p\n1.0,1001.5\n1.0,1001.0\n");
  o.pressure_file = other_baro.path();
  r = readImuCsv(acc.path(), o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find(other_baro.path() + ":3: t = 1.0 repeats the previous row's time"),
            std::string::npos)
      << r.error;
}

// The hard-iron offset file (calibration/mag_offset_file.h): what is written reads back to the
// digits written, the file parses as the nodes' parameter (heading.mag_offset, a list of three
// numbers that YAML reads as numbers), and every bad file names itself and the field at fault.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pdr_fusion/calibration/mag_offset_file.h"

namespace pdr_fusion {
namespace calibration {
namespace {

std::string tempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    readMagOffsetFile(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MagOffsetFile, WrittenReadsBackAndIsTheNodesParameter) {
  MagOffsetFile file;
  file.offset = Eigen::Vector3d(-11.234567e-6, 9.5e-6, 0.0);
  file.runs = {Eigen::Vector3d(-12e-6, 9e-6, 1e-6), file.offset};
  const std::string path = ::testing::TempDir() + "mag_offset_written.yaml";
  writeMagOffsetFile(path, file, "a test");
  const MagOffsetFile back = readMagOffsetFile(path);
  // Seven significant digits written: 1e-5 uT.
  EXPECT_LT((back.offset - file.offset).cwiseAbs().maxCoeff(), 1e-11) << back.offset.transpose();
  ASSERT_EQ(back.runs.size(), 2u);
  for (int k = 0; k < 2; ++k)
    EXPECT_LT((back.runs[k] - file.runs[k]).cwiseAbs().maxCoeff(), 1e-11) << k;
  // As roslaunch's rosparam load reads it: numbers (YAML 1.1 reads 1e-5 without a dot as text).
  const YAML::Node doc = YAML::LoadFile(path);
  const YAML::Node v = doc["heading"]["mag_offset"];
  ASSERT_TRUE(v.IsSequence());
  for (int i = 0; i < 3; ++i) EXPECT_NE(v[i].Scalar().find('.'), std::string::npos) << v[i];
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("-11.23, 9.50, 0.00 uT"), std::string::npos) << text;
  EXPECT_NE(text.find("a test"), std::string::npos) << text;
  // A file with the offset alone (written by hand, or by an earlier version) reads too.
  const std::string alone =
      tempFile("mag_offset_alone.yaml", "heading:\n  mag_offset: [1.0e-5, -2.0e-5, 0.0]\n");
  const MagOffsetFile a = readMagOffsetFile(alone);
  EXPECT_EQ(a.offset, Eigen::Vector3d(1e-5, -2e-5, 0.0));
  EXPECT_TRUE(a.runs.empty());
  EXPECT_THROW(writeMagOffsetFile("/nonexistent/dir/x.yaml", file, "x"), std::runtime_error);
}

TEST(MagOffsetFile, AStoreKeepsTheLastRunsAndTheirMedian) {
  // Runs 1, 2, 3 then an outlier 40 uT in x: the median of the last three stays with the phone
  // (2 uT), where the last run alone would be 40.
  MagOffsetFile store{Eigen::Vector3d(1e-6, 10e-6, -5e-6), {}};  // one earlier offset, no runs
  store = addRun(store, Eigen::Vector3d(2e-6, 12e-6, -4e-6), 3);
  ASSERT_EQ(store.runs.size(), 2u);
  EXPECT_LT((store.offset - Eigen::Vector3d(1.5e-6, 11e-6, -4.5e-6)).norm(), 1e-15);  // the mean
  store = addRun(store, Eigen::Vector3d(3e-6, 11e-6, -6e-6), 3);
  EXPECT_LT((store.offset - Eigen::Vector3d(2e-6, 11e-6, -5e-6)).norm(), 1e-15);
  store = addRun(store, Eigen::Vector3d(40e-6, 11.5e-6, -5.5e-6), 3);
  ASSERT_EQ(store.runs.size(), 3u);  // the first one dropped
  EXPECT_EQ(store.runs.front(), Eigen::Vector3d(2e-6, 12e-6, -4e-6));
  EXPECT_LT((store.offset - Eigen::Vector3d(3e-6, 11.5e-6, -5.5e-6)).norm(), 1e-15);
  store = addRun(store, Eigen::Vector3d(7e-6, 0.0, 0.0), 1);  // keep 1: the run itself
  ASSERT_EQ(store.runs.size(), 1u);
  EXPECT_EQ(store.offset, Eigen::Vector3d(7e-6, 0.0, 0.0));
}

TEST(MagOffsetFile, AWriteReplacesTheFileWholeOrLeavesItAsItWas) {
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "mag_offset_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = dir + "/phone.yaml";
  writeMagOffsetFile(path, MagOffsetFile{Eigen::Vector3d(1e-5, 0.0, 0.0), {}}, "first");
  writeMagOffsetFile(path, MagOffsetFile{Eigen::Vector3d(2e-5, 0.0, 0.0), {}}, "second");
  EXPECT_NEAR(readMagOffsetFile(path).offset.x(), 2e-5, 1e-12);
  // Written through a temporary file beside it, renamed over it: none is left.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "phone.yaml");
  }
  EXPECT_EQ(entries, 1);
  // What cannot be replaced (a folder of that name) stays, named in the error, no temporary
  // file left.
  const std::string folder = dir + "/taken.yaml";
  fs::create_directories(folder + "/inside");
  try {
    writeMagOffsetFile(folder, MagOffsetFile{}, "x");
    FAIL() << "a folder was replaced";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind(folder + ": cannot replace it with " + folder + ".tmp", 0), 0u)
        << e.what();
  }
  EXPECT_TRUE(fs::is_directory(folder + "/inside"));
  entries = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++entries;
  EXPECT_EQ(entries, 2);  // phone.yaml and taken.yaml
}

TEST(MagOffsetFile, BadFilesNameTheFileAndTheField) {
  const std::string missing = ::testing::TempDir() + "mag_offset_missing.yaml";
  std::remove(missing.c_str());
  EXPECT_EQ(errorOf(missing), missing + ": cannot open the hard-iron offset file");
  for (const auto& [name, text, message] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"ut.yaml", "heading:\n  mag_offset: [-11.2, 9.5, 0.0]\n",
            "field 'heading.mag_offset' (line 2): -11.2 T is beyond any magnetometer's range "
            "(the file is in tesla, not uT)"},
           {"two.yaml", "heading:\n  mag_offset: [1.0e-5, 2.0e-5]\n",
            "field 'heading.mag_offset' (line 2) is not a list of 3 numbers"},
           {"text.yaml", "heading:\n  mag_offset: [1.0e-5, x, 0.0]\n",
            "field 'heading.mag_offset' (line 2): 'x' is not a number"},
           {"nan.yaml", "heading:\n  mag_offset: [1.0e-5, .nan, 0.0]\n",
            "field 'heading.mag_offset' (line 2) is not finite"},
           {"absent.yaml", "heading:\n  mag_gain: 0.0\n",
            "field 'heading.mag_gain' (line 2) is not one this file holds"},
           {"other.yaml", "heading:\n  mag_offset: [0.0, 0.0, 0.0]\nplacement: handheld\n",
            "field 'placement' (line 3) is not one this file holds (heading.mag_offset, "
            "mag_offset_runs)"},
           {"runs.yaml",
            "heading:\n  mag_offset: [0.0, 0.0, 0.0]\nmag_offset_runs:\n  - [0.0, 0.0, 0.0]\n"
            "  - [0.0, 5.0, 0.0]\n",
            "field 'mag_offset_runs[1]' (line 5): 5.0 T is beyond"},
           {"runs_empty.yaml", "heading:\n  mag_offset: [0.0, 0.0, 0.0]\nmag_offset_runs: []\n",
            "field 'mag_offset_runs' (line 3) is not a list of offsets"},
           {"flat.yaml", "mag_offset: [0.0, 0.0, 0.0]\n", "field 'mag_offset' (line 1)"},
           {"broken.yaml", "heading: [\n", "not YAML"},
           {"empty.yaml", "", "expected 'heading: {mag_offset: [x, y, z]}' [T]"}}) {
    const std::string path = tempFile("mag_offset_" + name, text);
    const std::string e = errorOf(path);
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << name << ": " << e;
    EXPECT_NE(e.find(message), std::string::npos) << name << ": " << e;
  }
}

}  // namespace
}  // namespace calibration
}  // namespace pdr_fusion

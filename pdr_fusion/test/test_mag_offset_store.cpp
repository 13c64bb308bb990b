// The live store of a phone's hard-iron offset (calibration/mag_offset_store.h): not there yet
// reads as nothing, a bad file is an error naming it; the session is the store's newest run; the
// running estimate is written every
// interval of data while it is known (not before, the count restarted when it is lost or time
// goes back), into folders created as needed; a folder that cannot be made is an error returned,
// not thrown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pdr_fusion/calibration/mag_offset_file.h"
#include "pdr_fusion/calibration/mag_offset_store.h"

namespace pdr_fusion {
namespace calibration {
namespace {

namespace fs = std::filesystem;

std::string freshFolder(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "mag_offset_store_" + name;
  fs::remove_all(dir);
  return dir;
}

TEST(MagOffsetStore, AStoreNotThereYetReadsAsNothingAndABadOneNamesItself) {
  const std::string dir = freshFolder("read");
  const MagOffsetStore store(dir + "/phone.yaml", 30.0, "a test");
  EXPECT_FALSE(store.read());
  EXPECT_FALSE(fs::exists(dir));  // reading creates nothing
  fs::create_directories(dir);
  std::ofstream(dir + "/phone.yaml") << "heading:\n  mag_offset: [1.0e-5, 2.0e-5]\n";
  try {
    store.read();
    FAIL() << "a bad store was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir +
                                         "/phone.yaml: field 'heading.mag_offset' (line 2) is "
                                         "not a list of 3 numbers");
  }
  EXPECT_THROW(MagOffsetStore(dir + "/x.yaml", 0.0, "a test"), std::invalid_argument);
  EXPECT_THROW(MagOffsetStore(dir + "/x.yaml", -1.0, "a test"), std::invalid_argument);
}

TEST(MagOffsetStore, TheEstimateIsWrittenEveryIntervalOfDataWhileItIsKnown) {
  const std::string dir = freshFolder("interval");
  const std::string path = dir + "/new/folder/phone.yaml";
  MagOffsetStore store(path, 10.0, "a test");
  const Eigen::Vector3d a(1e-5, -2e-5, 3e-6), b(4e-6, 5e-6, -6e-6);
  std::string error;
  const auto feed = [&](double from, double to, const std::optional<Eigen::Vector3d>& h) {
    for (double t = from; t <= to + 1e-9; t += 0.5)
      ASSERT_TRUE(store.update(t, h, &error)) << error;
  };
  {
    // Written before any sample (a start given, the node stopped at once): said so.
    MagOffsetStore early(dir + "/early.yaml", 10.0, "a test");
    ASSERT_TRUE(early.write(a, &error)) << error;
    std::ifstream in(dir + "/early.yaml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("the running estimate of a test before any sample"), std::string::npos)
        << text;
  }
  feed(0.0, 20.0, std::nullopt);  // not known: nothing to keep
  EXPECT_FALSE(fs::exists(path));
  feed(20.5, 30.0, a);  // known from 20.5 s: 9.5 s of it
  EXPECT_FALSE(fs::exists(path));
  feed(30.5, 30.5, a);  // 10 s
  EXPECT_EQ(store.writes(), 1u);
  ASSERT_TRUE(store.read());
  EXPECT_LT((store.read()->offset - a).norm(), 1e-11);
  feed(31.0, 40.0, b);
  EXPECT_EQ(store.writes(), 1u);
  feed(40.5, 41.0, b);  // 40.5: 10 s after the last write
  EXPECT_EQ(store.writes(), 2u);
  EXPECT_LT((store.read()->offset - b).norm(), 1e-11);
  // Lost (a reset without a start) and known again: counted from then on.
  feed(41.5, 45.0, std::nullopt);
  feed(45.5, 55.0, a);
  EXPECT_EQ(store.writes(), 2u);
  feed(55.5, 55.5, a);
  EXPECT_EQ(store.writes(), 3u);
  // Time back (a bag looping): the count restarts at the jump.
  feed(0.0, 9.5, b);
  EXPECT_EQ(store.writes(), 3u);
  feed(10.0, 10.0, b);
  EXPECT_EQ(store.writes(), 4u);
  // The end of the run: written whatever the count, the comment says by whom and when.
  ASSERT_TRUE(store.write(a, &error)) << error;
  EXPECT_EQ(store.writes(), 5u);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("the running estimate of a test at the sample stamped 10.0 s"),
            std::string::npos)
      << text;
  // Nothing but the store in its folder (the temporary files renamed).
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir + "/new/folder")) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "phone.yaml");
  }
  EXPECT_EQ(files, 1);
}

TEST(MagOffsetStore, TheSessionIsTheStoresNewestRun) {
  // A store of two earlier runs: the session's estimate is added as the third, each write
  // replacing it (not adding another), the offset their component-wise median; a store of three
  // loses its oldest run to the session's.
  const std::string dir = freshFolder("runs");
  fs::create_directories(dir);
  const std::string path = dir + "/phone.yaml";
  const Eigen::Vector3d r1(1e-6, 10e-6, 0.0), r2(3e-6, 12e-6, 0.0);
  writeMagOffsetFile(path, MagOffsetFile{r2, {r1, r2}}, "two runs");
  MagOffsetStore store(path, 10.0, "a test");
  std::string error;
  ASSERT_TRUE(store.write(Eigen::Vector3d(2e-6, 20e-6, 0.0), &error)) << error;
  ASSERT_TRUE(store.write(Eigen::Vector3d(9e-6, 11e-6, 0.0), &error)) << error;
  const MagOffsetFile after = *store.read();
  ASSERT_EQ(after.runs.size(), 3u);
  EXPECT_LT((after.runs[2] - Eigen::Vector3d(9e-6, 11e-6, 0.0)).norm(), 1e-11);
  EXPECT_LT((after.offset - Eigen::Vector3d(3e-6, 11e-6, 0.0)).norm(), 1e-11);
  MagOffsetStore next(path, 10.0, "a test");  // the next session
  ASSERT_TRUE(next.write(Eigen::Vector3d(4e-6, 13e-6, 0.0), &error)) << error;
  const MagOffsetFile later = *next.read();
  ASSERT_EQ(later.runs.size(), 3u);
  EXPECT_LT((later.runs[0] - r2).norm(), 1e-11);
  EXPECT_LT((later.offset - Eigen::Vector3d(4e-6, 12e-6, 0.0)).norm(), 1e-11);
}

TEST(MagOffsetStore, AFolderThatCannotBeMadeIsAnErrorReturnedAtWriteTime) {
  const std::string dir = freshFolder("blocked");
  fs::create_directories(dir);
  std::ofstream(dir + "/file") << "x";
  MagOffsetStore store(dir + "/file/sub/phone.yaml", 1.0, "a test");
  EXPECT_FALSE(store.read());
  std::string error;
  ASSERT_TRUE(store.update(0.0, Eigen::Vector3d::Zero(), &error));
  EXPECT_FALSE(store.update(1.0, Eigen::Vector3d::Zero(), &error));
  EXPECT_NE(error.find(dir + "/file/sub: cannot create the folder"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(store.write(Eigen::Vector3d::Zero(), &error));
  EXPECT_NE(error.find(dir + "/file/sub: cannot create the folder"), std::string::npos) << error;
  EXPECT_EQ(store.writes(), 0u);
}

}  // namespace
}  // namespace calibration
}  // namespace pdr_fusion

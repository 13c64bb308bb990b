// building.yaml: the writer's file read back exactly, and each bad input refused with the file
// and the field named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "pdr_localization/io/building_yaml.h"

namespace pdr_localization {
namespace io {
namespace {

class BuildingYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("building_yaml_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / "building.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  // The error readBuildingYaml gives for `text` (empty when it reads).
  std::string error(const std::string& text) {
    try {
      readBuildingYaml(write(text));
    } catch (const BuildingFileError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

const char* kValid =
    "walks: 12\n"
    "placement: handheld\n"
    "step_method: vertical_acceleration\n"
    "step_model: kim\n"
    "step_constant: 0.4725\n"
    "step_scale: 0.782\n"
    "heading_offset_mean: 0.05\n"
    "heading_offset_sigma: 0.3\n"
    "mag_north_yaw: 1.62\n"
    "mag_sigma: 0.5\n";

TEST_F(BuildingYaml, WrittenFileReadsBackExactly) {
  BuildingFile b;
  b.placement = "handheld";
  b.step_method = "vertical_acceleration";
  b.step_model = "kim";
  b.step_constant = 0.604 * 0.78123456789012345;
  b.has_field = true;
  b.mag_sigma = 0.5;
  b.mag_hard_iron = "walk";
  BuildingConstants& c = b.constants;
  c.walks = 105;
  c.heading_offset_mean = 0.0512345678901234567;
  c.heading_offset_sigma = 0.2998765432109876;
  c.rotation_deviation_median = 0.19;
  c.mag_north_yaw = -3.1;
  c.mag_north_spread = 0.21;
  c.field_walks = 104;
  c.step_scale = 0.78123456789012345;
  c.step_scale_p10 = 0.66;
  c.step_scale_p90 = 0.93;
  c.scale_walks = 105;
  const std::string path = (dir_ / "building.yaml").string();
  writeBuildingYaml(path, b);
  const BuildingFile r = readBuildingYaml(path);
  EXPECT_EQ(r.placement, b.placement);
  EXPECT_EQ(r.step_method, b.step_method);
  EXPECT_EQ(r.step_model, b.step_model);
  EXPECT_EQ(r.step_constant, b.step_constant);
  EXPECT_TRUE(r.has_field);
  EXPECT_EQ(r.mag_sigma, b.mag_sigma);
  EXPECT_EQ(r.mag_hard_iron, "walk");
  EXPECT_EQ(r.constants.walks, c.walks);
  EXPECT_EQ(r.constants.heading_offset_mean, c.heading_offset_mean);
  EXPECT_EQ(r.constants.heading_offset_sigma, c.heading_offset_sigma);
  EXPECT_EQ(r.constants.rotation_deviation_median, c.rotation_deviation_median);
  EXPECT_EQ(r.constants.mag_north_yaw, c.mag_north_yaw);
  EXPECT_EQ(r.constants.mag_north_spread, c.mag_north_spread);
  EXPECT_EQ(r.constants.field_walks, c.field_walks);
  EXPECT_EQ(r.constants.step_scale, c.step_scale);
  EXPECT_EQ(r.constants.step_scale_p10, c.step_scale_p10);
  EXPECT_EQ(r.constants.step_scale_p90, c.step_scale_p90);
  EXPECT_EQ(r.constants.scale_walks, c.scale_walks);
  // Without the field, no mag_ lines, and it reads back as none.
  b.has_field = false;
  writeBuildingYaml(path, b);
  EXPECT_FALSE(readBuildingYaml(path).has_field);
  EXPECT_TRUE(std::isnan(readBuildingYaml(path).constants.mag_north_yaw));
}

TEST_F(BuildingYaml, ValidFileReads) {
  EXPECT_EQ(error(kValid), "");
  const BuildingFile b = readBuildingYaml(write(kValid));
  EXPECT_EQ(b.constants.walks, 12u);
  EXPECT_DOUBLE_EQ(b.step_constant, 0.4725);
  EXPECT_DOUBLE_EQ(b.constants.mag_north_yaw, 1.62);
  // A file from before mag_hard_iron: its walks' field was read as recorded.
  EXPECT_EQ(b.mag_hard_iron, "none");
  EXPECT_EQ(readBuildingYaml(write(std::string(kValid) + "mag_hard_iron: walk\n")).mag_hard_iron,
            "walk");
}

TEST_F(BuildingYaml, BadInputsNameFileAndField) {
  const std::string path = (dir_ / "building.yaml").string();
  struct Case {
    std::string text, field, what;
  };
  const std::string v = kValid;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = v;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const Case cases[] = {
      {v + "step_constant: 0.5\n", "step_constant", "given twice (again at line 11)"},
      {v + "heading_offset: 0.1\n", "heading_offset", "is not a building.yaml field"},
      {replace("walks: 12\n", ""), "walks", "is missing"},
      {replace("walks: 12", "walks: 1"), "walks", "outside"},
      {replace("walks: 12", "walks: 2.5"), "walks", "not a whole number"},
      {replace("step_constant: 0.4725", "step_constant: abc"), "step_constant",
       "is not a number (line 5)"},
      {replace("step_constant: 0.4725", "step_constant: 0"), "step_constant", "outside (0"},
      {replace("step_constant: 0.4725", "step_constant: .nan"), "step_constant", "not finite"},
      {replace("heading_offset_mean: 0.05", "heading_offset_mean: 4"), "heading_offset_mean",
       "outside"},
      {replace("heading_offset_sigma: 0.3", "heading_offset_sigma: 0"), "heading_offset_sigma",
       "outside"},
      {replace("mag_north_yaw: 1.62\n", ""), "mag_sigma", "without mag_north_yaw"},
      {replace("mag_sigma: 0.5\n", ""), "mag_sigma", "is missing"},
      {replace("placement: handheld", "placement: pocket"), "placement", "not waist or handheld"},
      {replace("step_model: kim", "step_model: fuzzy"), "step_model", "not kim, weinberg"},
      {replace("step_model: kim", "step_model: [kim]"), "step_model", "is not a word"},
      {replace("step_method: vertical_acceleration", "step_method: peaks"), "step_method",
       "= 'peaks' is not one of: forward_velocity, vertical_acceleration, combined"},
      {v + "mag_hard_iron: fitted\n", "mag_hard_iron", "= 'fitted' is not none, walk or running"},
      {v + "mag_hard_iron: 1\nmag_hard_iron: walk\n", "mag_hard_iron", "given twice"},
  };
  for (const Case& c : cases) {
    const std::string e = error(c.text);
    EXPECT_NE(e.find(path + ": field '" + c.field + "' "), std::string::npos) << e;
    EXPECT_NE(e.find(c.what), std::string::npos) << e;
  }
  EXPECT_NE(error("walks: [1\n").find(path + ": bad YAML at line"), std::string::npos);
  EXPECT_NE(error("- 1\n- 2\n").find(path + ": bad YAML: not a mapping"), std::string::npos);
  EXPECT_THROW(readBuildingYaml((dir_ / "absent.yaml").string()), BuildingFileError);
  EXPECT_THROW(readBuildingYaml(dir_.string()), BuildingFileError);
  EXPECT_THROW(writeBuildingYaml((dir_ / "no" / "such" / "b.yaml").string(), BuildingFile()),
               BuildingFileError);
}

}  // namespace
}  // namespace io
}  // namespace pdr_localization

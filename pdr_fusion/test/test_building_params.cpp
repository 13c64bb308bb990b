// buildingParams: which node parameters a building file sets, by model and with or without the
// field; agrees() and the conflict message.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "pdr_fusion/building/building_params.h"

namespace pdr_fusion {
namespace building {
namespace {

BuildingFile kimFile() {
  BuildingFile b;
  b.placement = "handheld";
  b.step_method = "vertical_acceleration";
  b.step_model = "kim";
  b.step_constant = 0.4725;
  b.constants.heading_offset_mean = 0.05;
  b.constants.heading_offset_sigma = 0.3;
  b.has_field = true;
  b.constants.mag_north_yaw = 1.62;
  b.mag_sigma = 0.5;
  return b;
}

// name -> value text, for one component.
std::map<std::string, std::string> byName(const BuildingFile& b, Component c) {
  std::map<std::string, std::string> m;
  for (const BuildingParam& p : buildingParams(b, c)) {
    EXPECT_EQ(m.count(p.name), 0u) << p.name << " twice";
    m[p.name] = p.valueText();
  }
  return m;
}

TEST(BuildingParams, EachComponentGetsItsOwn) {
  BuildingFile b = kimFile();
  const std::map<std::string, std::string> fusion = {{"placement", "handheld"},
                                                     {"steps/method", "vertical_acceleration"},
                                                     {"heading/use_magnetometer", "true"},
                                                     {"heading/mag_initial_yaw", "true"},
                                                     {"heading/mag_gain", "0"},
                                                     {"heading/mag_hard_iron", "none"}};
  EXPECT_EQ(byName(b, Component::Fusion), fusion);
  b.mag_hard_iron = "walk";  // the walks' own offset removed: the nodes must read it so too
  EXPECT_EQ(byName(b, Component::Fusion).at("heading/mag_hard_iron"), "walk");
  const std::map<std::string, std::string> steps = {
      {"model", "kim"}, {"kim_k", "0.4725"}, {"walker_height", "0"}};
  EXPECT_EQ(byName(b, Component::StepLength), steps);
  const std::map<std::string, std::string> filter = {
      {"heading_offset_prior", "true"}, {"heading_offset_mean", "0.05"},
      {"heading_offset_sigma", "0.3"},  {"mag_observation", "true"},
      {"mag_north_yaw", "1.62"},        {"mag_sigma", "0.5"}};
  EXPECT_EQ(byName(b, Component::ParticleFilter), filter);
  EXPECT_EQ(buildingParams(b).size(), fusion.size() + steps.size() + filter.size());
}

TEST(BuildingParams, ConstantGoesToTheModelsParameter) {
  BuildingFile b = kimFile();
  const std::pair<std::string, std::string> models[] = {{"weinberg", "weinberg_k"},
                                                        {"constant", "constant_length"}};
  for (const auto& [model, name] : models) {
    b.step_model = model;
    const auto m = byName(b, Component::StepLength);
    EXPECT_EQ(m.at(name), "0.4725") << model;
    EXPECT_EQ(m.at("walker_height"), "0") << model;
    EXPECT_EQ(m.size(), 3u) << model;
  }
  // The height model's constant is the walker height itself.
  b.step_model = "height";
  b.step_constant = 1.81;
  const std::map<std::string, std::string> height = {{"model", "height"},
                                                     {"walker_height", "1.81"}};
  EXPECT_EQ(byName(b, Component::StepLength), height);
}

TEST(BuildingParams, NoFieldNoObservation) {
  BuildingFile b = kimFile();
  b.has_field = false;
  b.constants.mag_north_yaw = NAN;
  const auto m = byName(b, Component::ParticleFilter);
  EXPECT_EQ(m.size(), 3u);
  EXPECT_EQ(m.count("mag_observation"), 0u);
}

TEST(BuildingParams, AgreesAndValueText) {
  BuildingFile b = kimFile();
  b.step_constant = 0.604 * 0.78123456789012345;  // needs 17 digits
  const BuildingParam k = buildingParams(b, Component::StepLength)[1];
  ASSERT_EQ(k.name, "kim_k");
  EXPECT_EQ(std::stod(k.valueText()), k.number);
  EXPECT_TRUE(agrees(k, k.number));
  EXPECT_TRUE(agrees(k, std::stod(k.valueText().substr(0, 14))));  // 12 digits typed
  EXPECT_FALSE(agrees(k, k.number + 1e-6));
  EXPECT_FALSE(agrees(k, std::string("0.47")));  // another type never agrees
  EXPECT_FALSE(agrees(k, true));
  const BuildingParam& placement = buildingParams(b, Component::Fusion)[0];
  EXPECT_TRUE(agrees(placement, std::string("handheld")));
  EXPECT_FALSE(agrees(placement, std::string("waist")));
  EXPECT_EQ(conflictMessage(placement, "/attitude/placement", "'waist'", "b.yaml"),
            "parameter /attitude/placement = 'waist' conflicts with building file b.yaml, whose "
            "placement sets it to handheld (leave the parameter out, or give it the file's "
            "value)");
}

}  // namespace
}  // namespace building
}  // namespace pdr_fusion

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "pdr_fusion/sensor_error_model.h"

namespace pdr_fusion {
namespace {

// The accelerometer parameters of the paper's Table 1.
SensorErrorModel table1() {
  SensorErrorModel m;
  m.scale = {0.9968, 0.9991, 1.0025};
  m.bias = {0.0506, 0.0006, 0.0019};
  m.nonorthogonality = {-0.0207, 0.0004, -0.0505};
  return m;
}

TEST(SensorErrorModel, IdentityLeavesValuesUnchanged) {
  const Eigen::Vector3d u(1.0, -2.0, 9.81);
  EXPECT_TRUE(SensorErrorModel::identity().distort(u).isApprox(u));
  EXPECT_TRUE(SensorErrorModel::identity().correct(u).isApprox(u));
}

TEST(SensorErrorModel, MisalignmentMatrixHasThePapersLayout) {
  const Eigen::Matrix3d t = table1().misalignmentMatrix();
  // eq. 3: [[1,0,0],[az,1,0],[-ay,ax,1]]
  EXPECT_DOUBLE_EQ(t(1, 0), -0.0505);
  EXPECT_DOUBLE_EQ(t(2, 0), -0.0004);
  EXPECT_DOUBLE_EQ(t(2, 1), -0.0207);
  EXPECT_DOUBLE_EQ(t(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(t(0, 2), 0.0);
  EXPECT_DOUBLE_EQ(t(1, 2), 0.0);
}

TEST(SensorErrorModel, DistortMatchesHandComputedValue) {
  const SensorErrorModel m = table1();
  const Eigen::Vector3d u(0.0, 0.0, 9.80665);
  // Only the z column of K T acts: K T e_z = (0, 0, kz).
  const Eigen::Vector3d y = m.distort(u);
  EXPECT_NEAR(y.x(), 0.0506, 1e-12);
  EXPECT_NEAR(y.y(), 0.0006, 1e-12);
  EXPECT_NEAR(y.z(), 1.0025 * 9.80665 + 0.0019, 1e-12);
  // An x input leaks into y through az and into z through -ay.
  const Eigen::Vector3d yx = m.distort(Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_NEAR(yx.y(), 0.9991 * -0.0505 + 0.0006, 1e-12);
  EXPECT_NEAR(yx.z(), 1.0025 * -0.0004 + 0.0019, 1e-12);
}

TEST(SensorErrorModel, CorrectInvertsDistort) {
  const SensorErrorModel m = table1();
  for (const Eigen::Vector3d& u : {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-9.8, 0.3, 0.1),
                                   Eigen::Vector3d(0.001, -50, 7)}) {
    EXPECT_LT((m.correct(m.distort(u)) - u).norm(), 1e-12);
  }
  // And agrees with the explicit inverse of K T.
  const Eigen::Vector3d y(3.0, -1.0, 10.0);
  const Eigen::Vector3d expected = m.linearPart().inverse() * (y - m.bias);
  EXPECT_LT((m.correct(y) - expected).norm(), 1e-12);
}

TEST(SensorErrorModel, ValidityRejectsZeroScaleAndNaN) {
  SensorErrorModel m = table1();
  EXPECT_TRUE(m.isValid());
  m.scale.y() = 0.0;
  EXPECT_FALSE(m.isValid());
  m = table1();
  m.bias.z() = std::nan("");
  EXPECT_FALSE(m.isValid());
}

}  // namespace
}  // namespace pdr_fusion

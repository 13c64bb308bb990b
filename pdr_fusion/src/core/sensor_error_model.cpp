#include "pdr_fusion/sensor_error_model.h"

#include <Eigen/LU>
#include <cmath>

namespace pdr_fusion {

Eigen::Matrix3d SensorErrorModel::misalignmentMatrix() const {
  const Eigen::Vector3d& a = nonorthogonality;
  Eigen::Matrix3d t;
  t << 1.0, 0.0, 0.0,   //
      a.z(), 1.0, 0.0,  //
      -a.y(), a.x(), 1.0;
  return t;
}

Eigen::Matrix3d SensorErrorModel::linearPart() const {
  return scale.asDiagonal() * misalignmentMatrix();
}

Eigen::Vector3d SensorErrorModel::distort(const Eigen::Vector3d& u) const {
  return linearPart() * u + bias;
}

Eigen::Vector3d SensorErrorModel::correct(const Eigen::Vector3d& y) const {
  // T is unit lower-triangular and K diagonal: solve by substitution instead of inverting.
  const Eigen::Vector3d v = (y - bias).cwiseQuotient(scale);  // v = T u
  const Eigen::Vector3d& a = nonorthogonality;
  Eigen::Vector3d u;
  u.x() = v.x();
  u.y() = v.y() - a.z() * u.x();
  u.z() = v.z() + a.y() * u.x() - a.x() * u.y();
  return u;
}

bool SensorErrorModel::isValid() const {
  return scale.allFinite() && bias.allFinite() && nonorthogonality.allFinite() &&
         (scale.array() != 0.0).all();
}

}  // namespace pdr_fusion

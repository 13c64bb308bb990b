#include "pdr_fusion/calibration/calibration_types.h"

#include <cmath>
#include <sstream>

namespace pdr_fusion {
namespace calibration {

StaticInterval summarizeInterval(const TriadSeries& series, std::size_t begin, std::size_t end) {
  StaticInterval s;
  s.begin = begin;
  s.end = end;
  if (begin >= end || end > series.size()) return s;
  s.t_begin = series[begin].t;
  s.t_end = series[end - 1].t;
  s.min = s.max = series[begin].y;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = begin; i < end; ++i) {
    sum += series[i].y;
    s.min = s.min.cwiseMin(series[i].y);
    s.max = s.max.cwiseMax(series[i].y);
  }
  const double n = static_cast<double>(end - begin);
  s.mean = sum / n;
  Eigen::Vector3d sq = Eigen::Vector3d::Zero();
  for (std::size_t i = begin; i < end; ++i) sq += (series[i].y - s.mean).cwiseAbs2();
  s.variance = n > 1 ? Eigen::Vector3d(sq / (n - 1.0)) : Eigen::Vector3d::Zero();
  return s;
}

bool findNonFinite(const TriadSeries& series, const std::string& what, CalibrationError* error) {
  static const char* kAxis[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < series.size(); ++i) {
    const char* field = nullptr;
    if (!std::isfinite(series[i].t)) {
      field = "time";
    } else {
      for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(series[i].y[a])) {
          field = kAxis[a];
          break;
        }
      }
    }
    if (field) {
      std::ostringstream msg;
      msg << what << " sample " << i << " (t=" << series[i].t << " s) has a non-finite " << field
          << " value; remove or repair it before calibrating";
      if (error) *error = makeError(CalibrationErrorCode::kNonFinite, msg.str());
      return true;
    }
  }
  return false;
}

}  // namespace calibration
}  // namespace pdr_fusion

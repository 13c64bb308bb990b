#include "pdr_fusion/step_field.h"

#include <cmath>

namespace pdr_fusion {

void StepField::add(double t, const Eigen::Quaterniond& body_to_world,
                    const Eigen::Vector3d& field_body) {
  const Eigen::Vector3d w = body_to_world * field_body;
  const double h = std::hypot(w.x(), w.y());
  if (!(h > 0.0) || !std::isfinite(h)) return;
  sum_x_ += w.x() / h;
  sum_y_ += w.y() / h;
  sums_.pushBack({t, sum_x_, sum_y_});
  while (sums_.size() > 1 && sums_.front().t < t - horizon_) {
    dropped_ = sums_.front();
    sums_.popFront();
  }
}

bool StepField::sumAt(double t, double* sum_x, double* sum_y) const {
  if (t < dropped_.t) return false;
  if (sums_.empty() || t < sums_.front().t) {
    *sum_x = dropped_.sum_x;
    *sum_y = dropped_.sum_y;
    return true;
  }
  // The last entry with time <= t (the first is one).
  std::size_t lo = 0, hi = sums_.size();
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (sums_[mid].t <= t) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  *sum_x = sums_[lo].sum_x;
  *sum_y = sums_[lo].sum_y;
  return true;
}

double StepField::yawBetween(double t_begin, double t_end) const {
  double bx = 0.0, by = 0.0, ex = 0.0, ey = 0.0;
  if (!(t_end > t_begin) || !sumAt(t_begin, &bx, &by) || !sumAt(t_end, &ex, &ey)) return NAN;
  const double x = ex - bx, y = ey - by;
  // No sample in the interval: the sums are equal (exactly: the same entry).
  if (x == 0.0 && y == 0.0) return NAN;
  return std::atan2(y, x);
}

void StepField::reset() {
  sums_.clear();
  sum_x_ = sum_y_ = 0.0;
  dropped_ = {-std::numeric_limits<double>::infinity(), 0.0, 0.0};
}

}  // namespace pdr_fusion

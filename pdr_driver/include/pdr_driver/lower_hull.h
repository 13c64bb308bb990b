// The lower convex hull of points added in ascending x, and the slope of its edge at a given x:
// the line below every point that lies closest to them there. For (sample clock, host receive
// time) pairs this is the minimum-delay estimate of the clocks' relation (Moon, Skelly and
// Towsley, 1999): a delivery is never early, so the least-delayed pairs lie on the hull and late
// ones (jitter, a delivered backlog) above it, where they do not tilt it. ROS-free.
#pragma once

#include <vector>

namespace pdr_driver {

class LowerHull {
 public:
  void clear() { hull_.clear(); }
  // x must not decrease from one call to the next.
  void add(double x, double y) {
    while (hull_.size() >= 2) {
      const Point& o = hull_[hull_.size() - 2];
      const Point& a = hull_.back();
      if ((a.x - o.x) * (y - o.y) - (a.y - o.y) * (x - o.x) > 0) break;
      hull_.pop_back();
    }
    hull_.push_back({x, y});
  }
  // The slope of the first edge that ends at or beyond x; false when there is none with a
  // positive width.
  bool slopeAt(double x, double& slope) const {
    for (std::size_t k = 0; k + 1 < hull_.size(); ++k) {
      if (hull_[k + 1].x >= x) {
        const double dx = hull_[k + 1].x - hull_[k].x;
        if (dx <= 0) return false;
        slope = (hull_[k + 1].y - hull_[k].y) / dx;
        return true;
      }
    }
    return false;
  }

 private:
  struct Point {
    double x, y;
  };
  std::vector<Point> hull_;
};

}  // namespace pdr_driver

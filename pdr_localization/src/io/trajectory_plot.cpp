#include "pdr_localization/io/trajectory_plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pdr_localization {
namespace io {

OccupancyGrid plotWindow(const OccupancyGrid& map, const std::vector<Eigen::Vector2d>& points,
                         double margin) {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw std::invalid_argument("plotWindow: margin " + std::to_string(margin) +
                                " m is not a finite non-negative number");
  if (points.empty()) return map;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("plotWindow: a point is not finite");
    const Eigen::Vector2d g = map.worldToGrid(p);
    lo = lo.cwiseMin(g);
    hi = hi.cwiseMax(g);
  }
  const double m = margin / map.resolution();
  const int i0 = static_cast<int>(std::clamp(std::floor(lo.x() - m), 0.0, double(map.width())));
  const int j0 = static_cast<int>(std::clamp(std::floor(lo.y() - m), 0.0, double(map.height())));
  const int i1 = static_cast<int>(std::clamp(std::ceil(hi.x() + m), 0.0, double(map.width())));
  const int j1 = static_cast<int>(std::clamp(std::ceil(hi.y() + m), 0.0, double(map.height())));
  if (i1 <= i0 || j1 <= j0) return map;  // every point off the map: nothing of it to show
  GridInfo info = map.info();
  info.width = i1 - i0;
  info.height = j1 - j0;
  const Eigen::Vector2d origin = map.gridToWorld(Eigen::Vector2d(i0, j0));
  info.origin_x = origin.x();
  info.origin_y = origin.y();
  OccupancyGrid window(info);
  for (int j = 0; j < info.height; ++j)
    for (int i = 0; i < info.width; ++i) window.set(i, j, map.at(i0 + i, j0 + j));
  return window;
}

TrajectoryPlot::TrajectoryPlot(const OccupancyGrid& map, int scale)
    : map_(map), scale_(std::clamp(scale, 1, 8)) {
  image_.width = map.width() * scale_;
  image_.height = map.height() * scale_;
  image_.channels = 3;
  image_.pixels.assign(static_cast<std::size_t>(image_.width) * image_.height * 3, 0);
  for (int y = 0; y < image_.height; ++y) {
    const int j = map.height() - 1 - y / scale_;  // image rows top to bottom, grid rows upwards
    for (int x = 0; x < image_.width; ++x) {
      const int8_t v = map.at(x / scale_, j);
      const uint8_t grey = v == OccupancyGrid::kUnknown ? 205 : (v >= 50 ? 0 : 255);
      uint8_t* p = &image_.pixels[(static_cast<std::size_t>(y) * image_.width + x) * 3];
      p[0] = p[1] = p[2] = grey;
    }
  }
}

Eigen::Vector2d TrajectoryPlot::toPixel(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d g = map_.worldToGrid(world);  // in cells, x right, y up
  return {g.x() * scale_, image_.height - g.y() * scale_};
}

void TrajectoryPlot::disc(double px, double py, double radius, const Rgb& colour) {
  const int x0 = static_cast<int>(std::floor(px - radius)),
            x1 = static_cast<int>(std::ceil(px + radius));
  const int y0 = static_cast<int>(std::floor(py - radius)),
            y1 = static_cast<int>(std::ceil(py + radius));
  for (int y = std::max(y0, 0); y <= std::min(y1, image_.height - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, image_.width - 1); ++x) {
      const double dx = x + 0.5 - px, dy = y + 0.5 - py;
      if (dx * dx + dy * dy > radius * radius) continue;
      uint8_t* p = &image_.pixels[(static_cast<std::size_t>(y) * image_.width + x) * 3];
      p[0] = colour[0];
      p[1] = colour[1];
      p[2] = colour[2];
    }
  }
}

void TrajectoryPlot::drawPath(const std::vector<Eigen::Vector2d>& points, const Rgb& colour,
                              int width) {
  const double r = 0.5 * std::max(width, 1);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d a = toPixel(points[i]), b = toPixel(points[i + 1]);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm())));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      disc(p.x(), p.y(), r, colour);
    }
  }
  if (points.size() == 1) drawPoints(points, colour, width);
}

void TrajectoryPlot::drawPoints(const std::vector<Eigen::Vector2d>& points, const Rgb& colour,
                                int radius) {
  for (const Eigen::Vector2d& w : points) {
    const Eigen::Vector2d p = toPixel(w);
    disc(p.x(), p.y(), std::max(radius, 1), colour);
  }
}

void TrajectoryPlot::drawMarker(const Eigen::Vector2d& point, const Rgb& colour, int radius) {
  const Eigen::Vector2d p = toPixel(point);
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * M_PI * k / 64.0;
    disc(p.x() + radius * std::cos(a), p.y() + radius * std::sin(a), 1.0, colour);
  }
}

}  // namespace io
}  // namespace pdr_localization

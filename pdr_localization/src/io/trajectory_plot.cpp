#include "pdr_localization/io/trajectory_plot.h"

#include <algorithm>
#include <cmath>

namespace pdr_localization {
namespace io {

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

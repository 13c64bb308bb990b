#include "pdr_launch/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "pdr_launch/bitmap_font.h"

namespace pdr_launch {
namespace {

using pdr_localization::RasterImage;

constexpr int kLeft = 90, kRight = 20, kTop = 34, kBottom = 14, kAxisBand = 40;
const Rgb kFrame{60, 60, 60}, kGrid{225, 225, 225}, kText{30, 30, 30};

void put(RasterImage& im, int x, int y, const Rgb& c) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  uint8_t* p = &im.pixels[(static_cast<std::size_t>(y) * im.width + x) * 3];
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

void square(RasterImage& im, int x, int y, int size, const Rgb& c) {
  for (int dy = 0; dy < size; ++dy)
    for (int dx = 0; dx < size; ++dx) put(im, x + dx - size / 2, y + dy - size / 2, c);
}

// Bresenham, `size` pixels thick.
void line(RasterImage& im, int x0, int y0, int x1, int y1, const Rgb& c, int size) {
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    square(im, x0, y0, size, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // Empty or flat ranges get a visible span around their value.
  void settle(double pad_fraction) {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-9 * (1.0 + std::abs(hi))) lo -= 0.5, hi += 0.5;
    const double pad = pad_fraction * (hi - lo);
    lo -= pad;
    hi += pad;
  }
};

// The multiples of step in [lo, hi], each computed from its index (a sum of steps drifts and can
// drop the last tick).
std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k) out.push_back(static_cast<double>(k) * step);
  return out;
}

std::string tickLabel(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v);
  return buf;
}

}  // namespace

double niceTickStep(double span, int count) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, count);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

int textWidth(const std::string& text, int scale) {
  return static_cast<int>(text.size()) * kGlyphAdvance * scale - scale;
}

void drawText(RasterImage& image, int x, int y, const std::string& text, const Rgb& colour,
              int scale) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto& g = glyph5x7(text[i]);
    const int gx = x + static_cast<int>(i) * kGlyphAdvance * scale;
    for (int r = 0; r < kGlyphHeight; ++r) {
      for (int c = 0; c < kGlyphWidth; ++c) {
        if (!(g[r] & (1u << (4 - c)))) continue;
        for (int sy = 0; sy < scale; ++sy)
          for (int sx = 0; sx < scale; ++sx)
            put(image, gx + c * scale + sx, y + r * scale + sy, colour);
      }
    }
  }
}

Chart::Chart(std::string x_label, int width, int panel_height)
    : x_label_(std::move(x_label)), width_(width), panel_height_(panel_height) {}

RasterImage Chart::render() const {
  RasterImage im;
  im.width = width_;
  im.height = static_cast<int>(panels_.size()) * panel_height_ + kAxisBand;
  im.channels = 3;
  im.pixels.assign(static_cast<std::size_t>(im.width) * im.height * 3, 255);

  Range xr;
  for (const Panel& p : panels_) {
    for (const Series& s : p.series)
      for (double v : s.x) xr.add(v);
    for (double e : p.events) xr.add(e);
  }
  xr.settle(0.0);
  const double xstep = niceTickStep(xr.hi - xr.lo, 8);
  const int plot_w = width_ - kLeft - kRight;
  auto px = [&](double x) {
    return kLeft + static_cast<int>(std::lround((x - xr.lo) / (xr.hi - xr.lo) * plot_w));
  };

  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const Panel& p = panels_[k];
    const int top = static_cast<int>(k) * panel_height_ + kTop;
    const int bottom = static_cast<int>(k + 1) * panel_height_ - kBottom;
    Range yr;
    for (const Series& s : p.series)
      for (double v : s.y) yr.add(v);
    yr.settle(0.08);
    const double ystep = niceTickStep(yr.hi - yr.lo, 5);
    auto py = [&](double y) {
      return bottom - static_cast<int>(std::lround((y - yr.lo) / (yr.hi - yr.lo) * (bottom - top)));
    };
    // Grid and tick labels.
    for (double y : ticks(yr.lo, yr.hi, ystep)) {
      line(im, kLeft, py(y), kLeft + plot_w, py(y), kGrid, 1);
      const std::string label = tickLabel(y, ystep);
      drawText(im, kLeft - 8 - textWidth(label), py(y) - kGlyphHeight, label, kText);
    }
    for (double x : ticks(xr.lo, xr.hi, xstep)) {
      line(im, px(x), top, px(x), bottom, kGrid, 1);
    }
    for (double e : p.events) line(im, px(e), top, px(e), bottom, p.event_colour, 1);
    // Series.
    for (const Series& s : p.series) {
      bool have_prev = false;
      int lx = 0, ly = 0;
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          have_prev = false;
          continue;
        }
        const int x = px(s.x[i]), y = py(s.y[i]);
        if (s.dots) {
          square(im, x, y, 5, s.colour);
        } else if (have_prev) {
          line(im, lx, ly, x, y, s.colour, 2);
        }
        lx = x;
        ly = y;
        have_prev = true;
      }
    }
    // Frame, title, legend.
    line(im, kLeft, top, kLeft + plot_w, top, kFrame, 1);
    line(im, kLeft, bottom, kLeft + plot_w, bottom, kFrame, 1);
    line(im, kLeft, top, kLeft, bottom, kFrame, 1);
    line(im, kLeft + plot_w, top, kLeft + plot_w, bottom, kFrame, 1);
    drawText(im, kLeft, top - 22, p.title, kText);
    int lx = kLeft + plot_w;
    for (auto it = p.series.rbegin(); it != p.series.rend(); ++it) {
      if (it->label.empty()) continue;
      lx -= textWidth(it->label) + 24;
      line(im, lx - 14, top - 15, lx - 4, top - 15, it->colour, 3);
      drawText(im, lx, top - 22, it->label, it->colour);
    }
  }
  // Shared x axis under the last panel.
  const int axis_y = static_cast<int>(panels_.size()) * panel_height_ - kBottom;
  for (double x : ticks(xr.lo, xr.hi, xstep)) {
    const std::string label = tickLabel(x, xstep);
    line(im, px(x), axis_y, px(x), axis_y + 5, kFrame, 1);
    drawText(im, px(x) - textWidth(label) / 2, axis_y + 8, label, kText);
  }
  drawText(im, kLeft + plot_w - textWidth(x_label_), axis_y + 24, x_label_, kText);
  return im;
}

}  // namespace pdr_launch

#include "pdr_fusion/calibration/norm_error_plot.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace pdr_fusion {
namespace calibration {
namespace {

struct Rgb {
  unsigned char r, g, b;
};

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<std::size_t>(w) * h, Rgb{255, 255, 255}) {}
  void set(int x, int y, Rgb c) {
    if (x >= 0 && y >= 0 && x < w_ && y < h_) px_[static_cast<std::size_t>(y) * w_ + x] = c;
  }
  void rect(int x0, int y0, int x1, int y1, Rgb c) {
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, c);
  }
  // 3x5 pixel glyphs for digits and a few signs, scaled by s.
  void text(int x, int y, const std::string& s, int scale, Rgb c) {
    for (char ch : s) {
      const unsigned short* g = glyph(ch);
      if (g) {
        for (int row = 0; row < 5; ++row)
          for (int col = 0; col < 3; ++col)
            if (g[row] & (4 >> col))
              rect(x + col * scale, y + row * scale, x + col * scale + scale - 1,
                   y + row * scale + scale - 1, c);
      }
      x += 4 * scale;
    }
  }
  bool save(const std::string& path) const {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, info ? &info : nullptr);
      std::fclose(f);
      return false;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, w_, h_, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h_; ++y)
      png_write_row(png, reinterpret_cast<png_const_bytep>(&px_[static_cast<std::size_t>(y) * w_]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return std::fclose(f) == 0;
  }

 private:
  static const unsigned short* glyph(char c) {
    static const unsigned short kDigits[10][5] = {
        {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
        {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}};
    static const unsigned short kMinus[5] = {0, 0, 7, 0, 0};
    static const unsigned short kDot[5] = {0, 0, 0, 0, 2};
    static const unsigned short kPlus[5] = {0, 2, 7, 2, 0};
    static const unsigned short kE[5] = {7, 4, 6, 4, 7};
    if (c >= '0' && c <= '9') return kDigits[c - '0'];
    if (c == '-') return kMinus;
    if (c == '.') return kDot;
    if (c == '+') return kPlus;
    if (c == 'e') return kE;
    return nullptr;
  }
  int w_, h_;
  std::vector<Rgb> px_;
};

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

void panel(Canvas& c, int top, int height, int left, int width, const std::vector<double>& v,
           Rgb color) {
  double m = 0.0;
  for (double e : v) m = std::max(m, std::abs(e));
  if (!(m > 0.0)) m = 1.0;
  m *= 1.1;
  const int mid = top + height / 2;
  const int half = height / 2;  // whole pixels above and below the axis
  auto ypix = [&](double e) { return mid - static_cast<int>(std::lround(e / m * half)); };
  const Rgb grid{210, 210, 210}, axis{0, 0, 0};
  for (int k = -2; k <= 2; ++k) {
    const double val = k * m / 2.2;
    const int y = ypix(val);
    c.rect(left, y, left + width, y, k == 0 ? axis : grid);
    c.text(4, y - 5, label(val), 2, axis);
  }
  c.rect(left, top, left, top + height, axis);
  const double slot = static_cast<double>(width) / std::max<std::size_t>(1, v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const int x0 = left + static_cast<int>(i * slot + 0.2 * slot);
    const int x1 = left + static_cast<int>((i + 1) * slot - 0.2 * slot);
    c.rect(x0, mid, std::max(x0, x1), ypix(v[i]), color);
  }
}

}  // namespace

Outcome<bool> writeNormErrorPlot(const std::string& path, const TriadCalibration& cal,
                                 double reference) {
  std::vector<double> before, after;
  const double f = reference > 0.0 ? 100.0 / reference : 180.0 / M_PI;
  for (const IntervalResidual& r : cal.per_interval) {
    before.push_back(f * r.error_before);
    after.push_back(f * r.error_after);
  }
  const int w = 900, h = 520, left = 80, ph = 220;
  Canvas c(w, h);
  panel(c, 20, ph, left, w - left - 20, before, Rgb{200, 40, 40});
  panel(c, 40 + ph + 20, ph, left, w - left - 20, after, Rgb{40, 70, 200});
  // Interval numbers every 5 along the bottom.
  const double slot = static_cast<double>(w - left - 20) / std::max<std::size_t>(1, after.size());
  for (std::size_t i = 0; i < after.size(); i += 5)
    c.text(left + static_cast<int>((i + 0.3) * slot), h - 14, std::to_string(i), 2, Rgb{0, 0, 0});
  if (!c.save(path)) {
    return makeError(CalibrationErrorCode::kBadFile, path + ": cannot write the PNG");
  }
  return true;
}

}  // namespace calibration
}  // namespace pdr_fusion

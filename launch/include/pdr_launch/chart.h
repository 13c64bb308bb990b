// Time-series figures for the report (like the paper's Figures 9-12): panels stacked over one
// shared x axis, each with its own y range, labelled ticks, lines or dots per series, vertical
// event marks (detected steps) and a legend. Renders into an RGB RasterImage; ROS-free, no
// plotting library.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pdr_localization/map_image.h"

namespace pdr_launch {

using Rgb = std::array<uint8_t, 3>;

struct Series {
  std::string label;
  Rgb colour{0, 0, 0};
  std::vector<double> x, y;  // same length; non-finite points are gaps
  bool dots = false;         // dots instead of a line
};

struct Panel {
  std::string title;  // e.g. "ROLL AND PITCH [DEG]"
  std::vector<Series> series;
  std::vector<double> events;  // x positions drawn as thin vertical marks
  Rgb event_colour{150, 150, 150};
};

// A rounded tick spacing (1, 2 or 5 times a power of ten) giving about `count` ticks over span.
double niceTickStep(double span, int count = 5);

class Chart {
 public:
  Chart(std::string x_label, int width = 1000, int panel_height = 240);
  void addPanel(Panel panel) { panels_.push_back(std::move(panel)); }
  bool empty() const { return panels_.empty(); }
  pdr_localization::RasterImage render() const;

 private:
  std::string x_label_;
  int width_, panel_height_;
  std::vector<Panel> panels_;
};

// Text in the 5x7 font, scaled by `scale`, top-left corner at (x, y) pixels.
void drawText(pdr_localization::RasterImage& image, int x, int y, const std::string& text,
              const Rgb& colour, int scale = 2);
int textWidth(const std::string& text, int scale = 2);

}  // namespace pdr_launch

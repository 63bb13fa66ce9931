// Plot frames: a rectangle of the page that maps a data range to pixels, axes with
// "nice" ticks (1, 2, 5 x 10^k), axis labels, a title and a legend.
#pragma once

#include <string>
#include <vector>

#include "svg/svg_writer.hpp"

namespace runbot::svg {

struct Range {
  double lo = 0.0;
  double hi = 1.0;
};

// The finite min/max of the values (NaN and inf skipped); {0,1} when there are none.
// A flat range is widened so that it can still be drawn.
Range data_range(const std::vector<double>& values);
Range merge(Range a, Range b);
// Widens the range by `fraction` of its span on each side.
Range padded(Range r, double fraction);

// Ticks at 1/2/5 x 10^k inside [lo, hi], about `target_count` of them.
std::vector<double> nice_ticks(Range r, int target_count = 6);
// The spacing nice_ticks chose (for formatting the labels with enough decimals).
double nice_step(Range r, int target_count = 6);

struct PlotArea {
  double left_px = 60.0;   // the data rectangle on the page
  double top_px = 30.0;
  double width_px = 600.0;
  double height_px = 300.0;
  Range x;
  Range y;

  double px(double x_data) const;  // data -> page pixels
  double py(double y_data) const;
  Point at(double x_data, double y_data) const { return {px(x_data), py(y_data)}; }
};

struct AxesLabels {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool x_tick_labels = true;  // off for stacked panels that share the bottom axis
  bool grid = true;
};

// Frame, grid, ticks and labels for `area`.
void draw_axes(Writer& w, const PlotArea& area, const AxesLabels& labels);

struct LegendEntry {
  std::string label;
  std::string color;
  std::string dash;          // as Style::dash
  bool filled_box = false;   // a shaded box instead of a line (for bands)
};

// A legend box with its top-left corner at `top_left`.
void draw_legend(Writer& w, Point top_left, const std::vector<LegendEntry>& entries);
// Its width in px (to place it against a right edge).
double legend_width_px(const std::vector<LegendEntry>& entries);

// A palette of distinguishable colours, cycled by index.
const std::string& palette_color(std::size_t index);

}  // namespace runbot::svg

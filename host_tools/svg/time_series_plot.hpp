// Time-series figures from plain columns: one time column and named series, drawn in
// one panel or stacked panels sharing the time axis. Used for `runbot sim` figures
// (motor voltages like thesis fig. 2.8, joint angles) and for `runbot plot` of recorded
// telemetry CSV. Stable seam: change only by adding fields with defaults.
#pragma once

#include <string>
#include <vector>

#include "svg/plot_axes.hpp"

namespace runbot::svg {

struct NamedSeries {
  std::string name;             // legend label (with unit, e.g. "hip_left (deg)")
  std::vector<double> values;   // same length as the time column; NaN = gap
  std::string color;            // empty: taken from the palette
  int panel = 0;                // series with the same panel index share a panel;
                                // panels are drawn top to bottom in ascending index
  std::string dash;             // as Style::dash
};

// A shaded time interval (e.g. the passive phases of fig. 2.8, drawn grey).
struct TimeBand {
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
};

struct TimeSeriesOptions {
  std::string title;
  std::string time_label = "time (s)";
  std::vector<std::string> panel_y_labels;  // by panel order; missing = none
  double width_px = 900.0;
  double panel_height_px = 160.0;
  double t_begin_s = 0.0;         // time window; begin >= end means all of the data
  double t_end_s = 0.0;
  std::vector<TimeBand> bands;
  std::string band_label;         // legend text for the bands (empty: no legend entry)
  std::string band_color = "#bbbbbb";
  // Each series is thinned to at most this many min/max pairs (one per pixel column keeps
  // the shape of a 1 kHz trace while keeping the file small).
  std::size_t max_points_per_series = 2000;
  bool legend = true;
  std::string comment;            // written into the file (e.g. the command line)
};

// The SVG document; series whose length differs from t are drawn up to the shorter one.
std::string time_series_svg(const std::vector<double>& t, const std::vector<NamedSeries>& series,
                            const TimeSeriesOptions& options);

// Writes time_series_svg(...) to `path`; false and *error on failure.
bool write_time_series_svg(const std::string& path, const std::vector<double>& t,
                           const std::vector<NamedSeries>& series,
                           const TimeSeriesOptions& options, std::string* error = nullptr);

// Keeps the shape of a dense signal with far fewer points: per bucket of indices, its
// first, min and max, and last samples in time order. Exposed for tests and for other plots.
std::vector<std::size_t> thin_indices(const std::vector<double>& values, std::size_t begin,
                                      std::size_t end, std::size_t buckets);

}  // namespace runbot::svg

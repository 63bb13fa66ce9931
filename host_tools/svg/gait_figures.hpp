// The simulator's figures, drawn from a sim::Trace:
//   stick diagram of the gait (figs. 2.9 B, 3.5, 3.8, 3.9: snapshots every N ms, stance leg
//   dark, swing leg light, ground, slope and obstacle drawn),
//   hip-knee phase plot of one leg (fig. 2.10),
//   the four motor voltages with the passive phases shaded (fig. 2.8),
//   joint angles and foot signals over time (fig. 3.7 B).
#pragma once

#include <string>
#include <vector>

#include "sim/trace.hpp"

namespace runbot::svg {

// The ground as drawn (a copy of the scenario's terrain so figures need no plant library):
// a straight slope through the origin (+ = uphill in the walking direction) and an optional
// rectangular block standing on it.
struct GroundProfile {
  double slope_rad = 0.0;
  double obstacle_x_m = -1.0;  // < 0: none
  double obstacle_height_m = 0.0;
  double obstacle_length_m = 0.0;
};

struct StickDiagramOptions {
  double interval_s = 0.067;       // between snapshots (figs. 2.9 B, 3.9: 67 ms; 3.8: 100 ms)
  double t_begin_s = 0.0;
  double t_end_s = -1.0;           // < t_begin: to the end of the trace
  double px_per_m = 600.0;
  double max_width_px = 6000.0;    // a longer window is drawn at a smaller scale
  GroundProfile ground;
  std::string title;
  std::string comment;
  std::vector<double> mark_times_s;  // vertical markers (e.g. a parameter change), labelled
  std::string mark_label = "change";
};

struct PhaseSegment {
  double t_begin_s = 0.0;
  double t_end_s = -1.0;  // < t_begin: to the end
  std::string label;      // legend text
};

struct PhasePlotOptions {
  int side = 0;                          // 0 left, 1 right
  std::vector<PhaseSegment> segments;    // empty: the whole trace in one colour
  std::string title;
  std::string comment;
};

struct VoltagePlotOptions {
  double t_begin_s = 0.0;
  double t_end_s = -1.0;
  double passive_threshold_v = 0.05;     // all four |V| below: shaded as passive (fig. 2.8)
  std::string title;
  std::string comment;
};

struct AnglePlotOptions {
  double t_begin_s = 0.0;
  double t_end_s = -1.0;
  std::string title;
  std::string comment;
  std::vector<double> mark_times_s;
  std::string mark_label = "parameter change";
};

std::string stick_diagram_svg(const sim::Trace& trace, const StickDiagramOptions& options);
std::string phase_plot_svg(const sim::Trace& trace, const PhasePlotOptions& options);
std::string motor_voltages_svg(const sim::Trace& trace, const VoltagePlotOptions& options);
std::string joint_angles_svg(const sim::Trace& trace, const AnglePlotOptions& options);

// Stance foot per record: the foot in contact (the one pressing harder when both are),
// the previous stance foot while neither touches.
std::vector<int> stance_side_per_tick(const sim::Trace& trace);

// Intervals where all four |V| stay below the threshold.
struct Interval {
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
};
std::vector<Interval> passive_intervals(const sim::Trace& trace, double threshold_v);

// Writes a document to a file; false and *error on failure.
bool write_text_file(const std::string& path, const std::string& text, std::string* error);

}  // namespace runbot::svg

#include "svg/gait_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "svg/plot_axes.hpp"
#include "svg/svg_writer.hpp"
#include "svg/time_series_plot.hpp"

namespace runbot::svg {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Index range [i0, i1) of the records inside [t_begin, t_end] (t_end < t_begin: to the end).
std::pair<std::size_t, std::size_t> window(const sim::Trace& trace, double t_begin, double t_end) {
  const auto& ticks = trace.ticks;
  std::size_t i0 = 0;
  while (i0 < ticks.size() && ticks[i0].t_s < t_begin) ++i0;
  std::size_t i1 = i0;
  while (i1 < ticks.size() && (t_end < t_begin || ticks[i1].t_s <= t_end)) ++i1;
  return {i0, i1};
}

double slope_y(const GroundProfile& g, double x) { return x * std::tan(g.slope_rad); }

}  // namespace

bool write_text_file(const std::string& path, const std::string& text, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    if (error) *error = "cannot open '" + path + "' for writing";
    return false;
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    if (error) *error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

std::vector<int> stance_side_per_tick(const sim::Trace& trace) {
  std::vector<int> out(trace.ticks.size(), 0);
  int stance = 0;
  for (std::size_t i = 0; i < trace.ticks.size(); ++i) {
    const auto& r = trace.ticks[i];
    if (r.foot_contact[0] && r.foot_contact[1])
      stance = r.foot_normal_force_n[1] > r.foot_normal_force_n[0] ? 1 : 0;
    else if (r.foot_contact[0])
      stance = 0;
    else if (r.foot_contact[1])
      stance = 1;
    out[i] = stance;
  }
  return out;
}

std::vector<Interval> passive_intervals(const sim::Trace& trace, double threshold_v) {
  std::vector<Interval> out;
  bool open = false;
  for (const auto& r : trace.ticks) {
    const bool passive = std::all_of(r.joint_voltage_v.begin(), r.joint_voltage_v.end(),
                                     [&](double v) { return std::fabs(v) < threshold_v; });
    if (passive && !open) {
      out.push_back({r.t_s, r.t_s});
      open = true;
    } else if (passive) {
      out.back().t_end_s = r.t_s;
    } else {
      open = false;
    }
  }
  return out;
}

std::string stick_diagram_svg(const sim::Trace& trace, const StickDiagramOptions& o) {
  const auto [i0, i1] = window(trace, o.t_begin_s, o.t_end_s);
  const auto& ticks = trace.ticks;
  // World extent of what is drawn.
  double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 0.3;
  if (i1 > i0) {
    x_lo = x_hi = ticks[i0].hip.x_m;
    y_lo = y_hi = ticks[i0].hip.y_m;
    for (std::size_t i = i0; i < i1; ++i) {
      const auto& r = ticks[i];
      for (const sim::Point2 p : {r.hip, r.knee[0], r.knee[1], r.ankle[0], r.ankle[1], r.sole[0],
                                  r.sole[1], r.trunk_com}) {
        x_lo = std::min(x_lo, p.x_m);
        x_hi = std::max(x_hi, p.x_m);
        y_lo = std::min(y_lo, p.y_m);
        y_hi = std::max(y_hi, p.y_m);
      }
    }
  }
  x_lo -= 0.1;
  x_hi += 0.1;
  for (const double x : {x_lo, x_hi}) {
    y_lo = std::min(y_lo, slope_y(o.ground, x));
    y_hi = std::max(y_hi, slope_y(o.ground, x));
  }
  y_hi += 0.12;  // trunk drawn above the hip
  y_lo -= 0.02;
  double scale = o.px_per_m;
  if ((x_hi - x_lo) * scale > o.max_width_px) scale = o.max_width_px / (x_hi - x_lo);
  const double margin = 40.0;
  const double top = o.title.empty() ? 20.0 : 40.0;
  const double width = (x_hi - x_lo) * scale + 2.0 * margin;
  const double height = (y_hi - y_lo) * scale + top + 64.0;
  auto P = [&](sim::Point2 p) {
    return Point{margin + (p.x_m - x_lo) * scale, top + (y_hi - p.y_m) * scale};
  };
  auto PW = [&](double x, double y) { return P(sim::Point2{x, y}); };

  Writer w(width, height);
  if (!o.comment.empty()) w.comment(o.comment);
  if (!o.title.empty()) {
    TextStyle ts;
    ts.size_px = 14.0;
    ts.bold = true;
    w.text({margin, 22.0}, o.title, ts);
  }
  // Ground: the slope line, hatched below, and the block.
  const Style ground{"#5a4a3a", 2.0, "none", 1.0, ""};
  w.polygon({PW(x_lo, slope_y(o.ground, x_lo)), PW(x_hi, slope_y(o.ground, x_hi)),
             PW(x_hi, slope_y(o.ground, x_hi) - 0.02), PW(x_lo, slope_y(o.ground, x_lo) - 0.02)},
            Style{"none", 0.0, "#d8cfc4", 1.0, ""});
  w.line(PW(x_lo, slope_y(o.ground, x_lo)), PW(x_hi, slope_y(o.ground, x_hi)), ground);
  if (o.ground.obstacle_x_m >= 0.0 && o.ground.obstacle_height_m > 0.0) {
    const double a = o.ground.obstacle_x_m;
    const double b = a + o.ground.obstacle_length_m;
    const double h = o.ground.obstacle_height_m;
    w.polygon({PW(a, slope_y(o.ground, a)), PW(a, slope_y(o.ground, a) + h),
               PW(b, slope_y(o.ground, b) + h), PW(b, slope_y(o.ground, b))},
              Style{"#5a4a3a", 1.0, "#8c7a66", 1.0, ""});
    TextStyle ts;
    ts.size_px = 10.0;
    w.text(PW(a, slope_y(o.ground, a) + h + 0.01),
           "obstacle " + format_number(h * 1000.0, 1) + " mm", ts);
  }
  if (o.ground.slope_rad != 0.0) {
    TextStyle ts;
    ts.size_px = 11.0;
    ts.anchor = "end";
    const double deg = o.ground.slope_rad * 180.0 / kPi;
    w.text(PW(x_hi, slope_y(o.ground, x_hi) + 0.02),
           "slope " + format_number(deg, 2) + " deg (" + format_number(o.ground.slope_rad, 3) +
               " rad)",
           ts);
  }
  // Distance ticks along the bottom.
  {
    const double yb = height - 36.0;
    const Style tick{"#000000", 1.0, "none", 1.0, ""};
    w.line({margin, yb}, {width - margin, yb}, tick);
    TextStyle ts;
    ts.size_px = 10.0;
    ts.anchor = "middle";
    const Range xr{x_lo, x_hi};
    for (const double v : nice_ticks(xr, std::max(2, static_cast<int>((x_hi - x_lo) * 5.0)))) {
      const double xp = margin + (v - x_lo) * scale;
      w.line({xp, yb}, {xp, yb + 4.0}, tick);
      w.text({xp, yb + 15.0}, format_number(v, 2), ts);
    }
    ts.anchor = "end";
    w.text({width - margin, yb - 4.0}, "x (m)", ts);
  }
  for (const double tm : o.mark_times_s) {
    const auto it = std::lower_bound(ticks.begin(), ticks.end(), tm,
                                     [](const sim::TickRecord& r, double t) { return r.t_s < t; });
    if (it == ticks.end()) continue;
    const Point p = P(it->hip);
    w.line({p.x, top}, {p.x, height - 30.0}, Style{"#d62728", 1.0, "none", 1.0, "5 3"});
    TextStyle ts;
    ts.size_px = 10.0;
    ts.color = "#d62728";
    w.text({p.x + 3.0, top + 10.0}, o.mark_label + " t=" + format_number(tm, 2) + " s", ts);
  }

  const auto stance = stance_side_per_tick(trace);
  const Style dark{"#1a1a1a", 2.0, "none", 1.0, ""};
  const Style light{"#9a9a9a", 1.4, "none", 1.0, ""};
  const Style trunk{"#1f4e9a", 2.2, "none", 1.0, ""};
  double next_t = o.t_begin_s;
  int snapshots = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const auto& r = ticks[i];
    if (r.t_s + 1e-9 < next_t) continue;
    next_t = r.t_s + o.interval_s;
    ++snapshots;
    const int st = stance[i];
    for (int pass = 0; pass < 2; ++pass) {  // swing leg first so the stance leg is on top
      const int side = pass == 0 ? 1 - st : st;
      const auto s = static_cast<std::size_t>(side);
      w.polyline({P(r.hip), P(r.knee[s]), P(r.ankle[s]), P(r.sole[s])}, side == st ? dark : light);
    }
    // The trunk as a line along its axis (shows the pitch, the dominant fall) and its COM.
    const double len = 0.08;
    w.line(P(r.hip),
           P({r.hip.x_m + len * std::sin(r.trunk_pitch_rad), r.hip.y_m + len * std::cos(r.trunk_pitch_rad)}),
           trunk);
    w.circle(P(r.trunk_com), 2.0, Style{"none", 0.0, "#1f4e9a", 1.0, ""});
  }
  TextStyle ts;
  ts.size_px = 10.0;
  ts.color = "#555555";
  w.text({margin, height - 4.0},
         std::to_string(snapshots) + " snapshots every " + format_number(o.interval_s * 1000.0, 0) +
             " ms; stance leg dark, swing leg light, trunk axis blue with its COM dot",
         ts);
  return w.str();
}

std::string phase_plot_svg(const sim::Trace& trace, const PhasePlotOptions& o) {
  std::vector<PhaseSegment> segments = o.segments;
  if (segments.empty()) segments.push_back({0.0, -1.0, "whole run"});
  const auto s = static_cast<std::size_t>(o.side == 1 ? 1 : 0);
  std::vector<double> hips, knees;
  for (const auto& seg : segments) {
    const auto [i0, i1] = window(trace, seg.t_begin_s, seg.t_end_s);
    for (std::size_t i = i0; i < i1; ++i) {
      hips.push_back(trace.ticks[i].joint_angle_deg[2 * s]);
      knees.push_back(trace.ticks[i].joint_angle_deg[2 * s + 1]);
    }
  }
  const double W = 560.0, H = 480.0;
  PlotArea area;
  area.left_px = 70.0;
  area.top_px = 40.0;
  area.width_px = W - 100.0;
  area.height_px = H - 100.0;
  area.x = padded(data_range(hips), 0.05);
  area.y = padded(data_range(knees), 0.05);
  Writer w(W, H);
  if (!o.comment.empty()) w.comment(o.comment);
  AxesLabels labels;
  labels.title = o.title.empty() ? std::string("hip-knee phase plot, ") +
                                       (s == 0 ? "left" : "right") + " leg (cf. fig. 2.10)"
                                 : o.title;
  labels.x_label = "hip angle (deg, trunk coordinates)";
  labels.y_label = "knee angle (deg)";
  draw_axes(w, area, labels);
  std::vector<LegendEntry> legend;
  w.begin_clipped_group(area.left_px, area.top_px, area.width_px, area.height_px);
  std::size_t c = 0;
  for (const auto& seg : segments) {
    const auto [i0, i1] = window(trace, seg.t_begin_s, seg.t_end_s);
    std::vector<Point> pts;
    // Thin to at most ~4000 points: the orbit repeats, so every k-th sample keeps its shape.
    const std::size_t n = i1 > i0 ? i1 - i0 : 0;
    const std::size_t stride = std::max<std::size_t>(1, n / 4000);
    for (std::size_t i = i0; i < i1; i += stride)
      pts.push_back(area.at(trace.ticks[i].joint_angle_deg[2 * s],
                            trace.ticks[i].joint_angle_deg[2 * s + 1]));
    const std::string& color = palette_color(c++);
    w.polyline(pts, Style{color, 1.0, "none", 0.8, ""});
    legend.push_back({seg.label, color, "", false});
  }
  w.end_group();
  draw_legend(w, {area.left_px + 8.0, area.top_px + 8.0}, legend);
  return w.str();
}

std::string motor_voltages_svg(const sim::Trace& trace, const VoltagePlotOptions& o) {
  const auto [i0, i1] = window(trace, o.t_begin_s, o.t_end_s);
  std::vector<double> t;
  std::vector<NamedSeries> series(4);
  // Panel order of fig. 2.8: (A) left hip, (B) right hip, (C) left knee, (D) right knee.
  const int joint_of_panel[4] = {0, 2, 1, 3};
  const char* names[4] = {"left hip (V)", "right hip (V)", "left knee (V)", "right knee (V)"};
  for (int p = 0; p < 4; ++p) {
    series[static_cast<std::size_t>(p)].name = names[p];
    series[static_cast<std::size_t>(p)].panel = p;
  }
  for (std::size_t i = i0; i < i1; ++i) {
    t.push_back(trace.ticks[i].t_s);
    for (int p = 0; p < 4; ++p)
      series[static_cast<std::size_t>(p)].values.push_back(
          trace.ticks[i].joint_voltage_v[static_cast<std::size_t>(joint_of_panel[p])]);
  }
  TimeSeriesOptions ts;
  ts.title = o.title.empty() ? "motor voltages of the four joints (cf. fig. 2.8)" : o.title;
  ts.panel_y_labels = {"A  V (V)", "B  V (V)", "C  V (V)", "D  V (V)"};
  ts.panel_height_px = 120.0;
  ts.comment = o.comment;
  for (const Interval& iv : passive_intervals(trace, o.passive_threshold_v))
    ts.bands.push_back({iv.t_begin_s, iv.t_end_s});
  ts.band_label = "all |V| < " + format_number(o.passive_threshold_v, 3) + " V (passive)";
  return time_series_svg(t, series, ts);
}

std::string joint_angles_svg(const sim::Trace& trace, const AnglePlotOptions& o) {
  const auto [i0, i1] = window(trace, o.t_begin_s, o.t_end_s);
  std::vector<double> t;
  std::vector<NamedSeries> series = {
      {"left hip (deg)", {}, "#1f77b4", 0, ""},  {"right hip (deg)", {}, "#d62728", 0, ""},
      {"left knee (deg)", {}, "#1f77b4", 1, ""}, {"right knee (deg)", {}, "#d62728", 1, ""},
      {"left piezo (V)", {}, "#1f77b4", 2, ""},  {"right piezo (V)", {}, "#d62728", 2, ""}};
  for (std::size_t i = i0; i < i1; ++i) {
    const auto& r = trace.ticks[i];
    t.push_back(r.t_s);
    series[0].values.push_back(r.joint_angle_deg[0]);
    series[1].values.push_back(r.joint_angle_deg[2]);
    series[2].values.push_back(r.joint_angle_deg[1]);
    series[3].values.push_back(r.joint_angle_deg[3]);
    series[4].values.push_back(r.piezo_v[0]);
    series[5].values.push_back(r.piezo_v[1]);
  }
  TimeSeriesOptions ts;
  ts.title = o.title.empty() ? "joint angles (trunk coordinates, cf. fig. 3.7 B) and foot piezos"
                             : o.title;
  ts.panel_y_labels = {"hip (deg)", "knee (deg)", "piezo (V)"};
  ts.comment = o.comment;
  for (const double m : o.mark_times_s) ts.bands.push_back({m, m + 0.01});
  if (!o.mark_times_s.empty()) ts.band_label = o.mark_label;
  ts.band_color = "#d62728";
  return time_series_svg(t, series, ts);
}

}  // namespace runbot::svg

// `runbot plot run.csv --svg out.svg`: recorded telemetry (the CSV `runbot telemetry`
// writes) as figures, drawn with the shared SVG library (host_tools/svg):
//   out.svg        joint angles, motor voltages, foot piezo voltages and contacts over time
//   out-phase.svg  hip-knee phase plot of one leg (thesis fig. 2.10), when the CSV has angles
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "sim/trace.hpp"
#include "svg/gait_figures.hpp"
#include "svg/time_series_plot.hpp"

namespace runbot::cli {

namespace {

struct Csv {
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> data;
  std::size_t rows = 0;
  bool has(const std::string& c) const { return data.count(c) != 0; }
};

bool read_csv(const std::string& path, Csv& csv, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = "cannot read " + path;
    return false;
  }
  std::string line;
  if (!std::getline(f, line)) {
    error = path + " is empty";
    return false;
  }
  std::stringstream hs(line);
  std::string name;
  while (std::getline(hs, name, ',')) {
    if (!name.empty() && name.back() == '\r') name.pop_back();
    csv.columns.push_back(name);
    csv.data[name];
  }
  if (!csv.has("t_s")) {
    error = path + ": no t_s column (expected a CSV from 'runbot telemetry')";
    return false;
  }
  for (int n = 2; std::getline(f, line); ++n) {
    if (line.empty()) continue;
    std::stringstream ls(line);
    std::string cell;
    std::size_t c = 0;
    while (std::getline(ls, cell, ',') && c < csv.columns.size()) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);  // also reads 0x... fault bits
      csv.data[csv.columns[c]].push_back(end != cell.c_str() ? v : std::nan(""));
      ++c;
    }
    if (c != csv.columns.size()) {
      error = path + ":" + std::to_string(n) + ": " + std::to_string(c) + " cells, header has " +
              std::to_string(csv.columns.size());
      return false;
    }
    ++csv.rows;
  }
  if (csv.rows == 0) {
    error = path + " has a header but no rows";
    return false;
  }
  return true;
}

const char* const kJoints[4] = {"hip_left", "knee_left", "hip_right", "knee_right"};

// The recorded run as a simulator trace, so the gait figures of the SVG library draw it.
sim::Trace to_trace(const Csv& csv) {
  sim::Trace t;
  t.ticks.resize(csv.rows);
  auto col = [&csv](const std::string& n) -> const std::vector<double>* {
    const auto it = csv.data.find(n);
    return it == csv.data.end() ? nullptr : &it->second;
  };
  const auto* ts = col("t_s");
  for (std::size_t i = 0; i < csv.rows; ++i) {
    sim::TickRecord& r = t.ticks[i];
    r.t_s = (*ts)[i];
    for (int j = 0; j < 4; ++j) {
      if (const auto* a = col(std::string(kJoints[j]) + "_deg")) r.joint_angle_deg[static_cast<std::size_t>(j)] = (*a)[i];
      if (const auto* v = col(std::string("motor_") + kJoints[j] + "_v")) r.joint_voltage_v[static_cast<std::size_t>(j)] = (*v)[i];
      if (const auto* e = col(std::string("n_EM_") + kJoints[j])) r.u_extensor[static_cast<std::size_t>(j)] = (*e)[i];
      if (const auto* fl = col(std::string("n_FM_") + kJoints[j])) r.u_flexor[static_cast<std::size_t>(j)] = (*fl)[i];
    }
    const char* feet[2] = {"left", "right"};
    for (int s = 0; s < 2; ++s) {
      if (const auto* c = col(std::string("contact_") + feet[s])) r.foot_contact[static_cast<std::size_t>(s)] = (*c)[i] > 0.5;
      if (const auto* p = col(std::string("piezo_") + feet[s] + "_v")) r.piezo_v[static_cast<std::size_t>(s)] = (*p)[i];
    }
    if (const auto* b = col("boom_speed_mps")) r.boom_speed_mps = (*b)[i];
  }
  return t;
}

}  // namespace

int cmd_plot(const GlobalOptions&, const Args& args) {
  std::string csv_path, svg_path, phase_path;
  int side = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::printf("usage: runbot plot RUN.csv --svg OUT.svg [--phase-svg PHASE.svg] [--side left|right]\n"
                  "Draws recorded telemetry ('runbot telemetry --csv'): joint angles, motor\n"
                  "voltages, foot piezo voltages and contacts over time into OUT.svg, and the\n"
                  "hip-knee phase plot of one leg (thesis fig. 2.10) into PHASE.svg (default:\n"
                  "OUT-phase.svg). Columns missing from the CSV are left out.\n");
      return kExitOk;
    } else if (a == "--svg") {
      if (!value(svg_path)) return kExitUsage;
    } else if (a == "--phase-svg") {
      if (!value(phase_path)) return kExitUsage;
    } else if (a == "--side") {
      std::string s;
      if (!value(s) || (s != "left" && s != "right")) {
        std::fprintf(stderr, "runbot plot: --side left|right\n");
        return kExitUsage;
      }
      side = s == "right" ? 1 : 0;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "runbot plot: unknown option '%s'\n", a.c_str());
      return kExitUsage;
    } else if (csv_path.empty()) {
      csv_path = a;
    } else {
      std::fprintf(stderr, "runbot plot: one CSV file only\n");
      return kExitUsage;
    }
  }
  if (csv_path.empty() || svg_path.empty()) {
    std::fprintf(stderr, "usage: runbot plot RUN.csv --svg OUT.svg (see runbot plot --help)\n");
    return kExitUsage;
  }
  if (phase_path.empty()) {
    const auto dot = svg_path.rfind(".svg");
    phase_path = (dot == std::string::npos ? svg_path : svg_path.substr(0, dot)) + "-phase.svg";
  }
  Csv csv;
  std::string error;
  if (!read_csv(csv_path, csv, error)) {
    std::fprintf(stderr, "runbot plot: %s\n", error.c_str());
    return kExitIo;
  }
  std::vector<svg::NamedSeries> series;
  std::vector<std::string> panel_labels;
  auto add_panel = [&](const std::vector<std::pair<std::string, std::string>>& cols, const std::string& label) {
    const int panel = static_cast<int>(panel_labels.size());
    bool any = false;
    for (const auto& [column, legend] : cols) {
      if (!csv.has(column)) continue;
      series.push_back({legend, csv.data[column], "", panel, ""});
      any = true;
    }
    if (any) panel_labels.push_back(label);
  };
  std::vector<std::pair<std::string, std::string>> angles, volts;
  for (const char* j : kJoints) {
    angles.emplace_back(std::string(j) + "_deg", j);
    volts.emplace_back(std::string("motor_") + j + "_v", j);
  }
  add_panel(angles, "joint angle (deg)");
  add_panel(volts, "motor voltage (V)");
  add_panel({{"piezo_left_v", "piezo left"}, {"piezo_right_v", "piezo right"}}, "foot piezo (V)");
  add_panel({{"contact_left", "contact left"}, {"contact_right", "contact right"}}, "ground contact");
  add_panel({{"boom_speed_mps", "boom speed"}}, "speed (m/s)");
  if (series.empty()) {
    std::fprintf(stderr, "runbot plot: %s has none of the plotted columns\n", csv_path.c_str());
    return kExitFailure;
  }
  svg::TimeSeriesOptions opt;
  opt.title = "RunBot telemetry: " + csv_path;
  opt.panel_y_labels = panel_labels;
  opt.comment = "runbot plot " + csv_path;
  if (!svg::write_time_series_svg(svg_path, csv.data["t_s"], series, opt, &error)) {
    std::fprintf(stderr, "runbot plot: %s\n", error.c_str());
    return kExitIo;
  }
  std::fprintf(stderr, "wrote %s (%zu records, %zu series)\n", svg_path.c_str(), csv.rows, series.size());
  const std::string hip = std::string(kJoints[side * 2]) + "_deg";
  const std::string knee = std::string(kJoints[side * 2 + 1]) + "_deg";
  if (csv.has(hip) && csv.has(knee)) {
    svg::PhasePlotOptions po;
    po.side = side;
    const std::string doc = svg::phase_plot_svg(to_trace(csv), po);
    if (!svg::write_text_file(phase_path, doc, &error)) {
      std::fprintf(stderr, "runbot plot: %s\n", error.c_str());
      return kExitIo;
    }
    std::fprintf(stderr, "wrote %s (hip-knee phase plot, %s leg)\n", phase_path.c_str(), side ? "right" : "left");
  } else {
    std::fprintf(stderr, "runbot plot: no joint angles in %s, no phase plot\n", csv_path.c_str());
  }
  return kExitOk;
}

}  // namespace runbot::cli

#include "reference/replay.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/controller.hpp"
#include "core/parameters.hpp"

namespace runbot::reference {

using core::ParamId;

namespace {

const char* const kJointNames[4] = {"hip_left", "knee_left", "hip_right", "knee_right"};
const char* const kFootNames[2] = {"left", "right"};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end != nullptr && *end == '\0' && std::isfinite(value);
}

// A value source: column index and whether it holds raw counts (adc) or physical units.
struct Column {
  int index = -1;
  bool counts = false;
};

int find_column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// physical (deg or V) -> counts with the inverse of the current calibration
std::uint16_t to_counts(double physical, double offset, double gain, bool reversed) {
  double c = (physical - offset) / gain;
  if (reversed) c = 4095.0 - c;
  if (c < 0.0) c = 0.0;
  if (c > 4095.0) c = 4095.0;
  return static_cast<std::uint16_t>(std::lround(c));
}

std::uint16_t clamp_counts(double c) {
  if (c < 0.0) c = 0.0;
  if (c > 4095.0) c = 4095.0;
  return static_cast<std::uint16_t>(std::lround(c));
}

ReplayResult fail(ReplayStatus status, std::string message) {
  ReplayResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

ReplayResult run_replay(const ReplayOptions& o) {
  // ---- parameters: --network / --actuation first, then every --set in order ----
  core::ParamSet params;
  if (!o.network.empty()) {
    if (o.network != "runbot" && o.network != "early") {
      return fail(ReplayStatus::usage, "--network must be runbot or early, not '" + o.network + "'");
    }
    params.set(ParamId::control_network, o.network == "early" ? 1.0f : 0.0f, false);
  }
  if (!o.actuation.empty()) {
    if (o.actuation != "direct" && o.actuation != "muscle") {
      return fail(ReplayStatus::usage, "--actuation must be direct or muscle, not '" + o.actuation + "'");
    }
    params.set(ParamId::control_actuation, o.actuation == "muscle" ? 1.0f : 0.0f, false);
  }
  for (const auto& [name, text] : o.sets) {
    const core::ParamInfo* info = core::find_param(name.c_str());
    if (info == nullptr) return fail(ReplayStatus::usage, "unknown parameter '" + name + "' (see runbot params)");
    double v = 0.0;
    if (!parse_number(text, v)) {
      return fail(ReplayStatus::usage, "--set " + name + ": '" + text + "' is not a number");
    }
    const core::SetStatus s = params.set(info->id, static_cast<float>(v), false);
    if (s != core::SetStatus::ok) {
      std::ostringstream m;
      m << "--set " << name << "=" << text << " refused: " << core::set_status_name(s);
      if (s == core::SetStatus::out_of_range) {
        m << " (" << info->min << " .. " << info->max << (info->unit[0] ? " " : "") << info->unit << ")";
      }
      return fail(ReplayStatus::refused, m.str());
    }
  }

  // ---- input ----
  std::ifstream in(o.in_path);
  if (!in) return fail(ReplayStatus::io, "cannot open '" + o.in_path + "' for reading");
  std::string line;
  long line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    header = split(t);
    break;
  }
  if (header.empty()) return fail(ReplayStatus::io, o.in_path + ": no header row");

  const std::string where = o.in_path + ": ";
  int time_col = find_column(header, "time_s");
  if (time_col < 0) time_col = find_column(header, "time");
  if (time_col < 0) return fail(ReplayStatus::io, where + "missing column 'time_s' (or 'time')");
  auto pick = [&](const std::string& base, const char* unit, Column& c, std::string& err) {
    const int phys = find_column(header, base + "_" + unit);
    const int adc = find_column(header, base + "_adc");
    if (phys >= 0 && adc >= 0) {
      err = where + "both '" + base + "_" + unit + "' and '" + base + "_adc' given; keep one";
      return false;
    }
    if (phys < 0 && adc < 0) {
      err = where + "missing column '" + base + "_" + unit + "' (or '" + base + "_adc')";
      return false;
    }
    c.index = phys >= 0 ? phys : adc;
    c.counts = adc >= 0;
    return true;
  };
  Column joint[4], piezo[2], supply;
  std::string err;
  for (int j = 0; j < 4; ++j) {
    if (!pick(kJointNames[j], "deg", joint[j], err)) return fail(ReplayStatus::io, err);
  }
  for (int f = 0; f < 2; ++f) {
    if (!pick(std::string("piezo_") + kFootNames[f], "v", piezo[f], err)) return fail(ReplayStatus::io, err);
  }
  const int supply_v = find_column(header, "supply_v"), supply_adc = find_column(header, "supply_adc");
  supply.index = supply_adc >= 0 ? supply_adc : supply_v;
  supply.counts = supply_adc >= 0;
  const int boom_col = find_column(header, "boom_count");

  // ---- output ----
  std::ofstream file;
  std::ostream* out = &std::cout;
  if (o.out_path != "-") {
    file.open(o.out_path);
    if (!file) return fail(ReplayStatus::io, "cannot open '" + o.out_path + "' for writing");
    out = &file;
  }
  *out << "time_s";
  for (const char* j : kJointNames) *out << ',' << j << "_deg," << j << "_u_e," << j << "_u_f," << j << "_v";
  *out << ",rho_a_left,rho_a_right,rho_g_left,rho_g_right,fault_bits\n";

  static constexpr ParamId cal_offset[4] = {ParamId::cal_hip_left_offset_deg, ParamId::cal_knee_left_offset_deg,
                                            ParamId::cal_hip_right_offset_deg, ParamId::cal_knee_right_offset_deg};
  static constexpr ParamId cal_gain[4] = {ParamId::cal_hip_left_gain_deg_per_count, ParamId::cal_knee_left_gain_deg_per_count,
                                          ParamId::cal_hip_right_gain_deg_per_count, ParamId::cal_knee_right_gain_deg_per_count};
  static constexpr ParamId cal_rev[4] = {ParamId::cal_hip_left_reversed, ParamId::cal_knee_left_reversed,
                                         ParamId::cal_hip_right_reversed, ParamId::cal_knee_right_reversed};
  const ParamId piezo_offset[2] = {ParamId::cal_piezo_left_offset_v, ParamId::cal_piezo_right_offset_v};
  const ParamId piezo_gain[2] = {ParamId::cal_piezo_left_gain_v_per_count, ParamId::cal_piezo_right_gain_v_per_count};
  auto param = [&](ParamId id) { return static_cast<double>(params.get(id)); };

  core::Controller controller(core::compile_config(params));
  controller.set_armed(true);
  ReplayResult result;
  double previous_time = 0.0;
  double dt_sum = 0.0;
  long dt_count = 0;
  char buf[64];
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    auto cell = [&](int index, const char* what, double& v) -> bool {
      if (index >= static_cast<int>(cells.size())) {
        err = o.in_path + ":" + std::to_string(line_no) + ": missing value for '" + what + "'";
        return false;
      }
      if (!parse_number(cells[static_cast<std::size_t>(index)], v)) {
        err = o.in_path + ":" + std::to_string(line_no) + ": column '" + what + "': bad number '" +
              cells[static_cast<std::size_t>(index)] + "'";
        return false;
      }
      return true;
    };
    double time = 0.0;
    if (!cell(time_col, header[static_cast<std::size_t>(time_col)].c_str(), time)) return fail(ReplayStatus::io, err);
    core::SensorSample s{};
    for (int j = 0; j < 4; ++j) {
      double v = 0.0;
      if (!cell(joint[j].index, header[static_cast<std::size_t>(joint[j].index)].c_str(), v)) return fail(ReplayStatus::io, err);
      s.joint_adc[j] = joint[j].counts ? clamp_counts(v)
                                       : to_counts(v, param(cal_offset[j]), param(cal_gain[j]), param(cal_rev[j]) != 0.0);
    }
    for (int f = 0; f < 2; ++f) {
      double v = 0.0;
      if (!cell(piezo[f].index, header[static_cast<std::size_t>(piezo[f].index)].c_str(), v)) return fail(ReplayStatus::io, err);
      s.piezo_adc[f] = piezo[f].counts ? clamp_counts(v) : to_counts(v, param(piezo_offset[f]), param(piezo_gain[f]), false);
    }
    double sv = 12.0;
    if (supply.index >= 0) {
      if (!cell(supply.index, header[static_cast<std::size_t>(supply.index)].c_str(), sv)) return fail(ReplayStatus::io, err);
    }
    s.supply_adc = supply.counts ? clamp_counts(sv) : to_counts(sv, 0.0, param(ParamId::cal_supply_gain_v_per_count), false);
    if (boom_col >= 0) {
      double b = 0.0;
      if (!cell(boom_col, "boom_count", b)) return fail(ReplayStatus::io, err);
      s.boom_encoder_count = static_cast<std::int32_t>(static_cast<std::int64_t>(std::llround(b)));
    }
    if (result.ticks > 0) {
      dt_sum += time - previous_time;
      ++dt_count;
    }
    previous_time = time;

    const core::TickOutput& r = controller.tick(s);
    std::snprintf(buf, sizeof buf, "%.6f", time);
    *out << buf;
    for (int j = 0; j < 4; ++j) {
      std::snprintf(buf, sizeof buf, ",%.4f,%.5f,%.5f,%.3f", core::angle_deg(r, j), core::u_extensor(r, j),
                    core::u_flexor(r, j), core::voltage_v(r, j));
      *out << buf;
    }
    std::snprintf(buf, sizeof buf, ",%.5f,%.5f,%.5f,%.5f,%u", core::q_to_double(r.neuron[core::slot(core::kSlotA, 0)]),
                  core::q_to_double(r.neuron[core::slot(core::kSlotA, 1)]),
                  core::q_to_double(r.neuron[core::slot(core::kSlotG, 0)]),
                  core::q_to_double(r.neuron[core::slot(core::kSlotG, 1)]), r.fault_bits);
    *out << buf << '\n';
    ++result.ticks;
  }
  if (!*out) return fail(ReplayStatus::io, "write to '" + o.out_path + "' failed");
  if (dt_count > 0) {
    const double dt_mean = dt_sum / static_cast<double>(dt_count);
    const double dt_tick = 1.0 / param(ParamId::control_tick_rate_hz);
    if (std::fabs(dt_mean - dt_tick) > 0.01 * dt_tick) {
      std::snprintf(buf, sizeof buf, "%.6g s", dt_mean);
      result.message = std::string("warning: the trace's mean time step is ") + buf +
                       ", the controller ticks every " + std::to_string(dt_tick) +
                       " s (control.tick_rate_hz); each row is one tick";
    }
  }
  return result;
}

}  // namespace runbot::reference

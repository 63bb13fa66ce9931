#include "gait/trace_csv.hpp"

namespace runbot::gait {

namespace {
const char* const kJoint[4] = {"hip_left", "knee_left", "hip_right", "knee_right"};
const char* const kSide[2] = {"left", "right"};
}  // namespace

std::string trace_csv_header() {
  std::string h = "t_s,hip_x_m,hip_y_m,trunk_pitch_rad,hip_velocity_x_mps";
  for (const char* j : kJoint) h += std::string(",") + j + "_deg";
  for (const char* j : kJoint) h += std::string(",") + j + "_dps";
  for (const char* j : kJoint) h += std::string(",") + j + "_v";
  for (const char* s : kSide) h += std::string(",foot_") + s + "_normal_force_n";
  for (const char* s : kSide) h += std::string(",foot_") + s + "_contact";
  for (const char* s : kSide) h += std::string(",piezo_") + s + "_v";
  h += ",boom_speed_mps";
  for (const char* j : kJoint) h += std::string(",") + j + "_u_extensor";
  for (const char* j : kJoint) h += std::string(",") + j + "_u_flexor";
  for (const char* part : {"knee", "ankle", "sole"})
    for (const char* s : kSide) {
      h += std::string(",") + part + "_" + s + "_x_m";
      h += std::string(",") + part + "_" + s + "_y_m";
    }
  h += ",trunk_com_x_m,trunk_com_y_m";
  return h;
}

bool write_trace_csv(std::FILE* out, const sim::Trace& trace) {
  std::fprintf(out, "%s\n", trace_csv_header().c_str());
  for (const sim::TickRecord& r : trace.ticks) {
    std::fprintf(out, "%.4f,%.6f,%.6f,%.6f,%.5f", r.t_s, r.hip.x_m, r.hip.y_m, r.trunk_pitch_rad,
                 r.hip_velocity_x_mps);
    for (const double v : r.joint_angle_deg) std::fprintf(out, ",%.4f", v);
    for (const double v : r.joint_velocity_dps) std::fprintf(out, ",%.3f", v);
    for (const double v : r.joint_voltage_v) std::fprintf(out, ",%.4f", v);
    for (const double v : r.foot_normal_force_n) std::fprintf(out, ",%.4f", v);
    for (const bool c : r.foot_contact) std::fprintf(out, ",%d", c ? 1 : 0);
    for (const double v : r.piezo_v) std::fprintf(out, ",%.4f", v);
    std::fprintf(out, ",%.5f", r.boom_speed_mps);
    for (const double v : r.u_extensor) std::fprintf(out, ",%.5f", v);
    for (const double v : r.u_flexor) std::fprintf(out, ",%.5f", v);
    for (const auto* pts : {&r.knee, &r.ankle, &r.sole})
      for (const sim::Point2& p : *pts) std::fprintf(out, ",%.6f,%.6f", p.x_m, p.y_m);
    std::fprintf(out, ",%.6f,%.6f\n", r.trunk_com.x_m, r.trunk_com.y_m);
  }
  return std::ferror(out) == 0;
}

bool write_trace_csv_file(const std::string& path, const sim::Trace& trace, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    if (error) *error = "cannot open '" + path + "' for writing";
    return false;
  }
  const bool ok = write_trace_csv(f, trace);
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    if (error) *error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace runbot::gait

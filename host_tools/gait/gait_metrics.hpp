// Gait metrics computed from a sim::Trace only (thesis §2.4, §3.4, §3.7-3.8): mean speed
// (m/s, leg lengths/s, Froude number eq. 3.7), step period and length, passive fraction
// (all four motors off, fig. 2.8), double support per step (§2.5.1), fall and why.
#pragma once

#include <string>
#include <vector>

#include "gait/gait_settings.hpp"
#include "gait/heel_strikes.hpp"
#include "sim/trace.hpp"

namespace runbot::gait {

// One step: from a heel strike to the next one (of the other foot).
struct StepRecord {
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  int landing_side = 0;       // the foot that lands at t_end_s
  double period_s = 0.0;
  double length_m = 0.0;      // advance of the landing foot's sole over the previous landing
  double hip_speed_mps = 0.0; // hip advance / period
};

struct GaitMetrics {
  double analysed_from_s = 0.0;
  double analysed_to_s = 0.0;
  // Mean forward speed of the hip over whole steps in the window (over the window when it
  // holds no whole step but lasts 1 s or more; else 0). Horizontal speed: on the 5 degree
  // slope the speed along the ground is 0.4 % higher (1 / cos 5 deg), below what matters here.
  double speed_mps = 0.0;
  double speed_leg_lengths_per_s = 0.0;  // relative speed, §3.7
  double froude = 0.0;                   // Fr = v^2 / (g l), eq. 3.7
  int steps = 0;
  double step_period_s = 0.0;            // mean over the steps
  double step_length_m = 0.0;
  double passive_fraction = 0.0;         // share of time with all |V| below the threshold
  double double_support_s = 0.0;         // mean time per step with both feet on the ground
  bool fell = false;
  double fall_time_s = -1.0;
  std::string fall_reason;
  std::vector<StepRecord> step_list;     // the steps inside the window
};

GaitMetrics analyse_gait(const sim::Trace& trace, const GaitSettings& settings = {});

// Froude number eq. 3.7.
double froude_number(double speed_mps, double leg_length_m, double gravity_mps2 = kGravity_mps2);

}  // namespace runbot::gait

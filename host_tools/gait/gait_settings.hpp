// Settings of the gait analysis: every threshold the metrics depend on, named once.
#pragma once

namespace runbot::gait {

// RunBot's leg length, foot to hip axis (thesis §3.2: "23 cm high, foot to hip joint axis"),
// the l of the relative speed (§3.7) and of the Froude number (eq. 3.7).
inline constexpr double kRunbotLegLength_m = 0.23;
inline constexpr double kGravity_mps2 = 9.81;
// "All four motor voltages remain zero" (fig. 2.8): a motor counts as off below this.
// Chosen: 0.05 V, 1 % of the 4.8 V servo supply; small enough that a motor-neuron output
// that is merely idling (u of a few 1e-3 times M G) still counts as passive.
inline constexpr double kPassiveVoltageThreshold_v = 0.05;

struct GaitSettings {
  // Analysis starts here: the first steps from the initial posture are not the limit cycle.
  double transient_s = 2.0;
  // Analysis ends here (<= transient_s: the end of the trace, or the fall).
  double end_s = 0.0;
  double leg_length_m = kRunbotLegLength_m;
  double gravity_mps2 = kGravity_mps2;
  double passive_threshold_v = kPassiveVoltageThreshold_v;
  // Contact signals chatter at landing: a foot's contact state changes only after the new
  // value has held this long. Chosen 15 ms: well above the bounce seen in simulation
  // (a few ms) and well below a step (> 200 ms).
  double contact_debounce_s = 0.015;
  // Steps shorter than this are not steps (a double bounce that the debounce let through).
  double min_step_period_s = 0.08;
};

}  // namespace runbot::gait

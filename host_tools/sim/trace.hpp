// What one simulated control tick leaves behind: the plant's state as a researcher
// wants to see it (thesis angle conventions), the board's signals and the controller's
// outputs. Gait analysis, CSV, SVG figures and scenario checks read only this.
#pragma once

#include <array>
#include <vector>

namespace runbot::sim {

struct Point2 {
  double x_m = 0.0;  // forward along the ground (world frame, x to the walking direction)
  double y_m = 0.0;  // up
};

// Joint order as core::Joint: hip_left, knee_left, hip_right, knee_right.
// Angles in the thesis convention (fig. 3.4): hip in trunk coordinates, 90 deg = thigh
// along the trunk axis, larger = thigh forward (extensor direction); knee 180 deg = straight,
// smaller = flexed. Positive joint voltage drives the angle up (extensor direction).
struct TickRecord {
  double t_s = 0.0;
  // floating base
  Point2 hip;                      // hip joint position
  double trunk_pitch_rad = 0.0;    // 0 = trunk upright, positive = pitched forward
  double hip_velocity_x_mps = 0.0; // forward speed of the hip
  // joints
  std::array<double, 4> joint_angle_deg{};      // true angles
  std::array<double, 4> joint_velocity_dps{};   // true angular velocities
  std::array<double, 4> joint_voltage_v{};      // voltage applied to each motor (after hold)
  // feet (0 = left, 1 = right)
  std::array<double, 2> foot_normal_force_n{};
  std::array<bool, 2> foot_contact{};           // true when the foot touches the ground
  std::array<double, 2> piezo_v{};              // piezo conditioning output as the ADC sees it
  // boom encoder speed signal as the learner would see it (m/s along the walking direction)
  double boom_speed_mps = 0.0;
  // stick-figure points (world frame): knees, ankles (shank ends), foot arc contact points
  std::array<Point2, 2> knee{};
  std::array<Point2, 2> ankle{};
  std::array<Point2, 2> sole{};                 // lowest point of each foot arc
  Point2 trunk_com;
  // controller (motor-neuron outputs u in [0,1], as floats for plotting)
  std::array<double, 4> u_extensor{};
  std::array<double, 4> u_flexor{};
};

enum class EventKind { heel_strike, knee_strike, fall };

struct Event {
  EventKind kind;
  double t_s;
  int side;          // 0 left, 1 right, -1 none
  const char* why;   // for a fall: "trunk pitched forward", "hip below ...", ...
};

struct Trace {
  std::vector<TickRecord> ticks;   // one record per control tick (or per decimated tick)
  std::vector<Event> events;
};

}  // namespace runbot::sim

// The complete state of the simulated robot: everything needed to continue a run exactly
// (save with Simulation::state(), restore with set_state(); Poincare maps start here).
#pragma once

#include <array>

namespace runbot::sim {

// Generalised coordinates, all planar, world x forward along the ground, y up:
//   q[0] hip x (m), q[1] hip y (m), q[2] trunk angle (rad, counter-clockwise, = -pitch),
//   q[3] hip_left, q[4] knee_left, q[5] hip_right, q[6] knee_right: joint angles relative
//   to the thesis zero (hip: thesis_deg - 90, knee: thesis_deg - 180), in rad, positive =
//   extensor direction (forward), which is counter-clockwise in this frame.
inline constexpr int kDof = 7;
inline constexpr int kBaseX = 0, kBaseY = 1, kTrunk = 2;
inline constexpr int joint_dof(int joint) { return 3 + joint; }  // joint in core::Joint order

// Tangential contact "anchor": the stretch of the spring between the foot material point and
// where it first touched the ground (slides when the Coulomb limit is reached).
struct FootContactState {
  bool touching = false;
  double tangential_stretch_m = 0.0;
};

struct PlantState {
  double t_s = 0.0;
  std::array<double, kDof> q{};
  std::array<double, kDof> qd{};
  std::array<FootContactState, 2> foot{};  // 0 left, 1 right
};

}  // namespace runbot::sim

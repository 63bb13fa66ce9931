// Where a rigid foot arc touches the terrain: the deepest penetration of the arc (or of its
// heel/toe ends) into the slope line, the top of the obstacle block or its edges.
#pragma once

#include "sim/multibody.hpp"
#include "sim/terrain.hpp"

namespace runbot::sim {

struct ContactGeometry {
  bool touching = false;
  double depth_m = 0.0;  // penetration along the normal (> 0 when touching)
  Vec2 point;            // the foot's material point in contact (world)
  Vec2 normal;           // unit, out of the ground
};

// The arc: centre `centre`, radius R, covering directions down(shank_angle + beta) for
// beta in [-heel/R, +toe/R] (positive beta = towards the toe, forward).
ContactGeometry foot_contact(const PlantParams& p, const Terrain& terrain, Vec2 centre,
                             double shank_angle_rad);

// The same with the slope's and the arc ends' sines and cosines computed once, and the
// shank's down axis from the kinematics (the plant's inner loop: no trigonometry).
struct ContactFrame {
  double sin_s = 0.0, cos_s = 1.0;        // slope
  double sin_heel = 0.0, cos_heel = 1.0;  // heel end, -foot_heel_arc_m / R (sine < 0)
  double sin_toe = 0.0, cos_toe = 1.0;    // toe end, +foot_toe_arc_m / R
};
ContactFrame contact_frame(const PlantParams& p, const Terrain& terrain);
ContactGeometry foot_contact(const PlantParams& p, const Terrain& terrain, const ContactFrame& frame,
                             Vec2 centre, Vec2 shank_down);

}  // namespace runbot::sim

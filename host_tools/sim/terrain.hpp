// The ground the robot walks on: a straight slope through the origin and an optional
// rectangular step (obstacle) on it. Scenario parameters, not plant constants.
#pragma once

namespace runbot::sim {

struct Terrain {
  double slope_rad = 0.0;          // + = uphill in the walking direction
  double obstacle_x_m = -1.0;      // front edge of the block along x; < 0: no obstacle
  double obstacle_height_m = 0.0;  // e.g. 0.009 for fig. 3.8
  double obstacle_length_m = 0.3;
};

// Height of the slope line (without the obstacle) at x.
double slope_height_m(const Terrain& terrain, double x_m);
// Height of the walkable surface at x (slope plus block top where the block is).
double ground_height_m(const Terrain& terrain, double x_m);

}  // namespace runbot::sim

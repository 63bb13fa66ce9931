#include "sim/terrain.hpp"

#include <cmath>

namespace runbot::sim {

double slope_height_m(const Terrain& terrain, double x_m) {
  return x_m * std::tan(terrain.slope_rad);
}

double ground_height_m(const Terrain& terrain, double x_m) {
  double h = slope_height_m(terrain, x_m);
  if (terrain.obstacle_x_m >= 0.0 && x_m >= terrain.obstacle_x_m &&
      x_m <= terrain.obstacle_x_m + terrain.obstacle_length_m * std::cos(terrain.slope_rad))
    h += terrain.obstacle_height_m / std::cos(terrain.slope_rad);
  return h;
}

}  // namespace runbot::sim

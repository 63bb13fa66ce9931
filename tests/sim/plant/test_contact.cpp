// Ground contact on the foot arcs: standing still the normal forces carry the weight with
// the spring's static sink; dropped, the robot does not bounce back up (inelastic heel
// strike, sec. 2.5.1); a foot touching a raised block or a slope feels it.
#include <cmath>

#include "check.hpp"
#include "plant_test_rig.hpp"
#include "sim/foot_contact.hpp"

using namespace runbot::sim;

namespace {
PlantParams balanced_plant() {
  PlantParams p = plant_defaults(Robot::runbot);
  p.trunk_com_forward_m = 0.0;  // COM over the hip: standing on straight legs is an equilibrium
  p.trunk_com_up_m = 0.0;
  return p;
}
}  // namespace

TEST_CASE("standing on two straight legs: normal forces sum to the weight") {
  const PlantParams p = balanced_plant();
  Plant plant(p, Terrain{}, Integrator::semi_implicit_euler);
  PlantState s;
  const double weight = total_mass_kg(p) * p.gravity_mps2;
  const double sink = weight / (2.0 * p.ground_stiffness_n_per_m);
  s.q = {0.0, leg_length_m(p) - sink, 0.0, 0.0, 0.0, 0.0, 0.0};
  plant.set_state(s);
  for (int i = 0; i < 1000; ++i) plant.step(5e-4, PlantInputs{});
  const auto& c = plant.contacts();
  CHECK(c.touching[0]);
  CHECK(c.touching[1]);
  CHECK_NEAR(c.normal_force_n[0] + c.normal_force_n[1], weight, 0.01 * weight);
  CHECK_NEAR(c.normal_force_n[0], c.normal_force_n[1], 0.01 * weight);
  CHECK_NEAR(plant.state().q[1], leg_length_m(p) - sink, 1e-4);
  CHECK_LT(std::fabs(c.tangential_force_n[0]), 1e-3);
}

TEST_CASE("dropped from 2 cm the robot lands and does not bounce back up") {
  const PlantParams p = balanced_plant();
  Plant plant(p, Terrain{}, Integrator::semi_implicit_euler);
  PlantState s;
  s.q = {0.0, leg_length_m(p) + 0.02, 0.0, 0.0, 0.0, 0.0, 0.0};
  plant.set_state(s);
  bool landed = false;
  double highest_after_landing = -1.0, peak_force = 0.0;
  for (int i = 0; i < 1000; ++i) {
    plant.step(5e-4, PlantInputs{});
    const auto& c = plant.contacts();
    peak_force = std::fmax(peak_force, c.normal_force_n[0] + c.normal_force_n[1]);
    if (c.touching[0]) landed = true;
    if (landed) highest_after_landing = std::fmax(highest_after_landing, plant.state().q[1]);
  }
  CHECK(landed);
  CHECK_LT(highest_after_landing - leg_length_m(p), 0.02 * 0.2);  // rebound < 20 % of the drop
  CHECK_GT(peak_force, 2.0 * total_mass_kg(p) * p.gravity_mps2);  // an impact, not a touch
}

TEST_CASE("foot arc geometry: slope, heel/toe ends and a 9 mm block") {
  const PlantParams p = plant_defaults(Robot::runbot);
  const double R = p.foot_radius_m;
  // shank vertical, arc centre R - 1 mm above flat ground: the sole point sinks 1 mm
  ContactGeometry g = foot_contact(p, Terrain{}, Vec2{0.3, R - 0.001}, 0.0);
  CHECK(g.touching);
  CHECK_NEAR(g.depth_m, 0.001, 1e-9);
  CHECK_NEAR(g.point.x, 0.3, 1e-9);
  // shank tilted far forward (0.5 rad): the lowest point of the circle lies behind the heel
  // end, so the heel end is what touches (it is higher than the circle's bottom)
  g = foot_contact(p, Terrain{}, Vec2{0.3, R - 0.001}, 0.5);
  CHECK(!g.touching);
  // a 5 degree down slope (slope -5 deg): the foot over x = 1 m meets the ground lower
  Terrain down;
  down.slope_rad = -5.0 * 3.14159265358979323846 / 180.0;
  g = foot_contact(p, down, Vec2{1.0, R - 0.001}, 0.0);
  CHECK(!g.touching);
  g = foot_contact(p, down, Vec2{1.0, std::tan(down.slope_rad) + R - 0.001}, 0.0);
  CHECK(g.touching);
  CHECK_NEAR(g.normal.x, std::sin(5.0 * 3.14159265358979323846 / 180.0), 1e-9);
  // a 9 mm block from x = 0.5: a foot above it is held 9 mm higher than on the floor
  Terrain block;
  block.obstacle_x_m = 0.5;
  block.obstacle_height_m = 0.009;
  g = foot_contact(p, block, Vec2{0.6, R + 0.008}, 0.0);
  CHECK(g.touching);
  CHECK_NEAR(g.depth_m, 0.001, 1e-9);
  g = foot_contact(p, block, Vec2{0.4, R + 0.008}, 0.0);
  CHECK(!g.touching);
  // the toe swinging into the block's front edge hits it
  g = foot_contact(p, block, Vec2{0.5 - 0.02, R + 0.001}, 0.0);
  CHECK(g.touching);
  CHECK_LT(g.normal.x, 0.0);  // pushed back, against the walking direction
}

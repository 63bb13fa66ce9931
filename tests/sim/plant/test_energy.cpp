// With motors, friction, knee stops and contact off, the link chain must conserve energy:
// a wrong Coriolis/centripetal term or an H that does not match it shows up as drift.
#include <cmath>
#include <cstdio>

#include "check.hpp"
#include "plant_test_rig.hpp"

using namespace runbot::sim;

namespace {

double max_relative_drift(Plant& plant, double duration_s, double dt_s, double scale_j) {
  const double e0 = test::total_energy_j(plant);
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < steps; ++i) {
    plant.step(dt_s, PlantInputs{});
    if (i % 100 == 0) worst = std::fmax(worst, std::fabs(test::total_energy_j(plant) - e0));
  }
  worst = std::fmax(worst, std::fabs(test::total_energy_j(plant) - e0));
  return worst / scale_j;
}

}  // namespace

TEST_CASE("fixed stand: both legs swing as double pendulums, energy drift < 1e-6 in 10 s") {
  const PlantParams p = test::conservative_plant(true);
  Plant plant(p, Terrain{}, Integrator::rk4);
  PlantState s;
  s.q = {0.0, 0.5, 0.1, 0.9, -0.6, -0.5, 0.4};  // large, unequal swings (chaotic motion)
  s.qd = {0.0, 0.0, 0.0, 1.0, -2.0, 0.5, 3.0};
  plant.set_state(s);
  // energy above the hanging rest position, so the scale is the swing's own energy
  PlantState rest = s;
  rest.q = {0.0, 0.5, 0.1, -0.1, 0.0, -0.1, 0.0};  // thighs hang: absolute angle 0
  rest.qd.fill(0.0);
  Plant rest_plant(p, Terrain{}, Integrator::rk4);
  rest_plant.set_state(rest);
  const double scale = test::total_energy_j(plant) - test::total_energy_j(rest_plant);
  REQUIRE(scale > 1e-3);
  const double drift = max_relative_drift(plant, 10.0, 1e-4, scale);
  std::printf("  fixed stand, RK4 0.1 ms, 10 s: relative energy drift %.2e\n", drift);
  CHECK_LT(drift, 1e-6);
  // and it really moved: the motion is not a trivial rest
  CHECK_GT(std::fabs(plant.state().q[3] - s.q[3]) + std::fabs(plant.state().q[6] - s.q[6]), 1e-3);
}

TEST_CASE("floating robot tumbling in free space: energy drift < 1e-6 in 10 s") {
  PlantParams p = test::conservative_plant(false);
  p.gravity_mps2 = 0.0;  // free fall removes gravity from the relative motion anyway
  Plant plant(p, Terrain{}, Integrator::rk4);
  PlantState s;
  s.q = {0.0, 0.3, 0.2, 0.5, -0.8, -0.3, -0.2};
  s.qd = {0.3, -0.2, 2.0, -3.0, 4.0, 2.5, -1.5};
  plant.set_state(s);
  const double e0 = test::total_energy_j(plant);
  REQUIRE(e0 > 1e-4);
  const double drift = max_relative_drift(plant, 10.0, 1e-4, e0);
  std::printf("  floating, RK4 0.1 ms, 10 s: relative energy drift %.2e\n", drift);
  CHECK_LT(drift, 1e-6);
}

TEST_CASE("floating robot in gravity: energy conserved while it falls") {
  const PlantParams p = test::conservative_plant(false);
  Plant plant(p, Terrain{}, Integrator::rk4);
  PlantState s;
  s.q = {0.0, 0.3, -0.1, 0.4, -0.5, -0.4, -0.1};
  s.qd = {0.5, 0.0, 1.0, -2.0, 1.0, 2.0, -1.0};
  plant.set_state(s);
  const double t0 = plant.kinetic_energy_j();
  const double drift = max_relative_drift(plant, 1.0, 1e-4, t0);
  CHECK_LT(drift, 1e-6);
  // free fall: after 1 s the hip has dropped g t^2 / 2 (the COM exactly; the hip nearly)
  CHECK_NEAR(plant.state().q[1], 0.3 - 0.5 * p.gravity_mps2, 0.1);
}

TEST_CASE("semi-implicit Euler keeps energy bounded (no secular growth) at the default step") {
  const PlantParams p = test::conservative_plant(true);
  Plant plant(p, Terrain{}, Integrator::semi_implicit_euler);
  PlantState s;
  s.q = {0.0, 0.5, 0.0, 0.5, -0.3, -0.4, 0.2};
  plant.set_state(s);
  PlantState rest = s;
  rest.q = {0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0};
  Plant rest_plant(p, Terrain{}, Integrator::rk4);
  rest_plant.set_state(rest);
  const double scale = test::total_energy_j(plant) - test::total_energy_j(rest_plant);
  CHECK_LT(max_relative_drift(plant, 10.0, 5e-4, scale), 0.02);
}

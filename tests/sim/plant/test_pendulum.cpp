// A passive leg on the fixed stand swings at the frequency the textbook formulas give:
//  - a thigh alone (shank made negligible): physical pendulum w^2 = m g c / (I_c + m c^2 + I_r)
//  - thigh + shank, started in the first normal mode of the linearised double pendulum whose
//    2x2 mass and stiffness matrices are derived here by hand, independent of the simulator.
#include <cmath>

#include "check.hpp"
#include "plant_test_rig.hpp"

using namespace runbot::sim;

namespace {

// Period from the mean spacing of upward zero crossings of the left hip angle.
double measured_period_s(Plant& plant, double dt_s, double duration_s) {
  double last_cross = -1.0, first_cross = -1.0;
  int crossings = 0;
  double prev = plant.state().q[3];
  const int steps = static_cast<int>(duration_s / dt_s);
  for (int i = 0; i < steps; ++i) {
    plant.step(dt_s, PlantInputs{});
    const double now = plant.state().q[3];
    if (prev < 0.0 && now >= 0.0) {
      const double t = plant.state().t_s - dt_s * now / (now - prev);
      if (first_cross < 0.0) first_cross = t;
      last_cross = t;
      ++crossings;
    }
    prev = now;
  }
  if (crossings < 2) return -1.0;
  return (last_cross - first_cross) / (crossings - 1);
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST_CASE("thigh alone swings at the physical-pendulum frequency") {
  PlantParams p = test::conservative_plant(true);
  p.shank_mass_kg = 1e-7;
  p.shank_inertia_kgm2 = 1e-12;
  p.knee_motor.rotor_inertia_kgm2 = 0.0;
  const double m = p.thigh_mass_kg, c = p.thigh_com_below_hip_m;
  const double J = p.thigh_inertia_kgm2 + m * c * c + p.hip_motor.rotor_inertia_kgm2;
  const double expected = 2.0 * kPi / std::sqrt(m * p.gravity_mps2 * c / J);
  Plant plant(p, Terrain{}, Integrator::rk4);
  PlantState s;
  s.q = {0.0, 0.5, 0.0, -0.02, 0.0, 0.0, 0.0};  // 1 degree: small-angle regime
  plant.set_state(s);
  const double period = measured_period_s(plant, 2e-4, 8.0 * expected);
  CHECK_NEAR(period, expected, 1e-3 * expected);
  // the rotor inertia matters: without it the period would be much shorter
  CHECK_GT(expected, 1.5 * 2.0 * kPi / std::sqrt(p.gravity_mps2 * c / (c * c + p.thigh_inertia_kgm2 / m)));
}

TEST_CASE("whole leg swings in its first normal mode at the double-pendulum frequency") {
  const PlantParams p = test::conservative_plant(true);
  const double g = p.gravity_mps2;
  const double m1 = p.thigh_mass_kg, c1 = p.thigh_com_below_hip_m, l1 = p.thigh_length_m;
  const double m2 = p.shank_mass_kg, c2 = p.shank_com_below_knee_m;
  const double I1 = p.thigh_inertia_kgm2 + p.hip_motor.rotor_inertia_kgm2;
  const double I2 = p.shank_inertia_kgm2;
  const double Ir2 = p.knee_motor.rotor_inertia_kgm2;
  // coordinates: a = thigh angle (= hip joint, trunk fixed upright), b = knee joint
  // T = 1/2 [I1 a'^2 + m1 c1^2 a'^2 + I2 (a'+b')^2 + m2 |v2|^2 + Ir2 b'^2]
  // |v2|^2 at the hanging pose = (l1 a' + c2 (a'+b'))^2
  const double M11 = I1 + m1 * c1 * c1 + I2 + m2 * (l1 + c2) * (l1 + c2);
  const double M12 = I2 + m2 * c2 * (l1 + c2);
  const double M22 = I2 + m2 * c2 * c2 + Ir2;
  // V = -g [m1 c1 cos a + m2 (l1 cos a + c2 cos(a+b))]
  const double K11 = g * (m1 * c1 + m2 * (l1 + c2));
  const double K12 = g * m2 * c2;
  const double K22 = g * m2 * c2;
  // det(K - w^2 M) = 0
  const double A = M11 * M22 - M12 * M12;
  const double B = -(K11 * M22 + K22 * M11 - 2.0 * K12 * M12);
  const double C = K11 * K22 - K12 * K12;
  const double w2 = (-B - std::sqrt(B * B - 4.0 * A * C)) / (2.0 * A);  // lower mode
  const double ratio = -(K11 - w2 * M11) / (K12 - w2 * M12);           // b/a in that mode
  const double expected = 2.0 * kPi / std::sqrt(w2);

  Plant plant(p, Terrain{}, Integrator::rk4);
  PlantState s;
  s.q = {0.0, 0.5, 0.0, -0.01, -0.01 * ratio, 0.0, 0.0};
  plant.set_state(s);
  const double period = measured_period_s(plant, 2e-4, 6.0 * expected);
  CHECK_NEAR(period, expected, 2e-3 * expected);
  // a pure mode stays a pure mode: the knee keeps its ratio to the hip
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    plant.step(2e-4, PlantInputs{});
    const double a = plant.state().q[3], b = plant.state().q[4];
    if (std::fabs(a) > 0.005) worst = std::fmax(worst, std::fabs(b / a - ratio));
  }
  CHECK_LT(worst, 0.05 * std::fabs(ratio) + 1e-3);
}

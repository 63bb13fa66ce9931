// Results converge: halving the plant's time step changes the mean walking speed by less
// than 1 % (the controller still ticks at 1 kHz with the same sensor noise stream).
#include <cmath>

#include "check.hpp"
#include "sim/simulation.hpp"

using namespace runbot::sim;

namespace {
double mean_speed(double plant_dt_s, Integrator integrator) {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 30.0;
  c.plant_dt_s = plant_dt_s;
  c.integrator = integrator;
  const SimResult r = run_simulation(c);
  REQUIRE(!r.fell);
  return r.mean_speed_mps;
}
}  // namespace

TEST_CASE("halving the default plant step changes the mean speed by < 1 %") {
  const SimConfig d = default_config(Robot::runbot);
  const double v1 = mean_speed(d.plant_dt_s, d.integrator);
  const double v2 = mean_speed(d.plant_dt_s / 2.0, d.integrator);
  CHECK_LT(std::fabs(v1 - v2) / v2, 0.01);
}

TEST_CASE("the default integrator agrees with RK4 at a quarter of the step within 1 %") {
  const SimConfig d = default_config(Robot::runbot);
  const double v1 = mean_speed(d.plant_dt_s, d.integrator);
  const double v_ref = mean_speed(d.plant_dt_s / 4.0, Integrator::rk4);
  CHECK_LT(std::fabs(v1 - v_ref) / v_ref, 0.01);
}

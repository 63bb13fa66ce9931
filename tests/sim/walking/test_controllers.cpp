// Software in the loop with either controller: the firmware core's fixed-point tick and the
// float reference walk the same robot at mean speeds within 1 % of each other.
#include <cmath>

#include "check.hpp"
#include "sim/simulation.hpp"

using namespace runbot::sim;

namespace {
SimResult walk(ControllerKind kind, float theta_es, float gain) {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 30.0;
  c.controller = kind;
  set_theta_es_hip(c.params, theta_es);
  set_gain_hip(c.params, gain);
  return run_simulation(c);
}
}  // namespace

TEST_CASE("fixed-point core and float reference: mean speeds within 1 % at the defaults") {
  const SimConfig d = default_config(Robot::runbot);
  const float es = d.params.get(runbot::core::ParamId::hip_theta_es_deg);
  const float g = d.params.get(runbot::core::ParamId::hip_gain);
  const SimResult fixed = walk(ControllerKind::fixed_point, es, g);
  const SimResult ref = walk(ControllerKind::float_reference, es, g);
  REQUIRE(!fixed.fell);
  REQUIRE(!ref.fell);
  CHECK_LT(std::fabs(fixed.mean_speed_mps - ref.mean_speed_mps) / ref.mean_speed_mps, 0.01);
}

TEST_CASE("fixed-point core and float reference agree at a second gait point") {
  const SimResult fixed = walk(ControllerKind::fixed_point, 130.0f, 3.45f);
  const SimResult ref = walk(ControllerKind::float_reference, 130.0f, 3.45f);
  REQUIRE(!fixed.fell);
  REQUIRE(!ref.fell);
  CHECK_LT(std::fabs(fixed.mean_speed_mps - ref.mean_speed_mps) / ref.mean_speed_mps, 0.01);
}

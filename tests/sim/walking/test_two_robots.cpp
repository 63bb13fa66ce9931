// Two robots: RunBot (ch. 3) with its network and the earlier robot (ch. 2, App. A) with
// the ch. 2 network, each walking at its own defaults.
#include "check.hpp"
#include "sim/simulation.hpp"

using namespace runbot;
using namespace runbot::sim;

TEST_CASE("each robot runs its own network by default") {
  CHECK_EQ(default_config(Robot::runbot).params.get(core::ParamId::control_network), 0.0f);
  CHECK_EQ(default_config(Robot::early).params.get(core::ParamId::control_network), 1.0f);
  const PlantParams runbot = plant_defaults(Robot::runbot);
  const PlantParams early = plant_defaults(Robot::early);
  CHECK_NEAR(runbot.trunk_mass_kg, 0.13, 1e-12);   // sec. 3.2
  CHECK_NEAR(early.trunk_mass_kg, 0.12, 1e-12);    // App. A
  CHECK_NEAR(early.shank_mass_kg, 0.03, 1e-12);    // App. A
  CHECK_NEAR(early.foot_radius_m, 0.12, 1e-12);    // App. A's r (see plant_params.cpp)
  CHECK_NEAR(leg_length_m(runbot), 0.23, 1e-12);   // 23 cm foot to hip
}

TEST_CASE("the earlier robot walks 60 s at its defaults") {
  SimConfig c = default_config(Robot::early);
  c.duration_s = 60.0;
  const SimResult r = run_simulation(c);
  CHECK(!r.fell);
  CHECK_GT(r.mean_speed_mps, 0.3);
  CHECK_LT(r.mean_speed_mps, 0.9);
}

TEST_CASE("outside its stable region (G 2.9) the earlier robot falls and says why") {
  SimConfig c = default_config(Robot::early);
  c.duration_s = 20.0;
  REQUIRE(set_gain_hip(c.params, 2.9f));
  const SimResult r = run_simulation(c);
  CHECK(r.fell);
  CHECK(!r.fall_reason.empty());
}

// Scenario inputs act on the physics: a 9 mm step is stood on, a 5 degree down slope is
// walked down (the hip descends with the ground), a push on the trunk speeds the robot up,
// and a parameter change on the fly changes the gait. (The sim CLI's scenario tests judge
// the thesis outcomes; these check that the plant and loop carry them.)
#include <cmath>

#include "check.hpp"
#include "sim/simulation.hpp"

using namespace runbot;
using namespace runbot::sim;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

TEST_CASE("a 9 mm obstacle: the feet stand on its top while the robot crosses it") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 12.0;
  c.record_every_ticks = 1;
  c.terrain.obstacle_x_m = 2.0;
  c.terrain.obstacle_height_m = 0.009;
  c.terrain.obstacle_length_m = 0.3;
  const SimResult r = run_simulation(c);
  int on_top = 0;
  for (const TickRecord& t : r.trace.ticks)
    for (int f = 0; f < 2; ++f)
      if (t.foot_contact[static_cast<std::size_t>(f)] && t.sole[static_cast<std::size_t>(f)].x_m > 2.0 &&
          t.sole[static_cast<std::size_t>(f)].x_m < 2.3)
        on_top += std::fabs(t.sole[static_cast<std::size_t>(f)].y_m - 0.009) < 0.002 ? 1 : 0;
  CHECK_GT(on_top, 50);  // tens of milliseconds of stance on the block
  // it got there (crossed the block's front edge) before anything else happened
  CHECK_GT(r.trace.ticks.back().hip.x_m, 2.0);
}

TEST_CASE("a 5 degree down slope: the hip follows the ground down") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 8.0;
  c.record_every_ticks = 1;
  c.terrain.slope_rad = -5.0 * kDeg;
  const SimResult r = run_simulation(c);
  const TickRecord& last = r.trace.ticks.back();
  REQUIRE(last.hip.x_m > 1.0);
  const double ground = slope_height_m(c.terrain, last.hip.x_m);
  CHECK_LT(ground, -0.08);                         // it went well down the slope
  CHECK_NEAR(last.hip.y_m - ground, 0.22, 0.03);   // and the hip stayed a leg above it
}

TEST_CASE("a forward push on the trunk speeds the hip up at once") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 4.1;
  c.record_every_ticks = 1;
  c.sensor_noise = false;
  SimConfig pushed = c;
  pushed.pushes.push_back(Push{4.0, 0.1, 2.0});
  const SimResult a = run_simulation(c);
  const SimResult b = run_simulation(pushed);
  REQUIRE(!a.fell);
  const double dx = b.trace.ticks.back().hip.x_m - a.trace.ticks.back().hip.x_m;
  CHECK_GT(dx, 0.002);  // 2 N for 0.1 s on 0.19 kg: ~ +1 m/s impulse share, mm at once
  // before the push both runs were identical
  CHECK_EQ(a.trace.ticks[3000].hip.x_m, b.trace.ticks[3000].hip.x_m);
}

TEST_CASE("a parameter change on the fly changes the gait (schedule)") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 16.0;
  SimConfig changed = c;
  const float other = c.params.get(core::ParamId::hip_theta_es_deg) > 127.0f ? 125.0f : 135.0f;
  changed.schedule.push_back(ParamChange{4.0, core::ParamId::hip_theta_es_deg, other});
  const SimResult a = run_simulation(c);
  const SimResult b = run_simulation(changed);
  REQUIRE(!a.fell);
  CHECK(std::fabs(a.mean_speed_mps - b.mean_speed_mps) > 0.02);
  CHECK_EQ(b.refused_param_changes, 0);
}

TEST_CASE("a change the controller refuses is counted and changes nothing") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 6.0;
  SimConfig refused = c;
  refused.schedule.push_back(ParamChange{3.0, core::ParamId::hip_gain, 9.0f});          // above 3.45
  refused.schedule.push_back(ParamChange{3.0, core::ParamId::control_network, 1.0f});   // not live
  const SimResult a = run_simulation(c);
  const SimResult b = run_simulation(refused);
  CHECK_EQ(b.refused_param_changes, 2);
  CHECK_EQ(a.mean_speed_mps, b.mean_speed_mps);
}

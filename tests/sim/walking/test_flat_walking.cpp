// At the defaults the simulated RunBot, driven by the firmware core's own fixed-point
// controller through the board's sensors, walks 60 s on flat ground at 0.3-0.9 m/s with an
// alternating gait and a passive phase; outside the stable region it falls and says why.
#include <cmath>
#include <cstring>

#include "check.hpp"
#include "sim/simulation.hpp"

using namespace runbot;
using namespace runbot::sim;

TEST_CASE("RunBot at the defaults walks 60 s on flat ground at 0.3-0.9 m/s") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 60.0;
  c.record_every_ticks = 1;
  const SimResult r = run_simulation(c);
  CHECK(!r.fell);
  CHECK_NEAR(r.sim_seconds, 60.0, 1e-6);
  CHECK_GT(r.mean_speed_mps, 0.3);
  CHECK_LT(r.mean_speed_mps, 0.9);
  // the hip really travelled that far, and stayed at walking height
  const TickRecord& last = r.trace.ticks.back();
  CHECK_GT(last.hip.x_m, 0.3 * 58.0);
  CHECK_GT(last.hip.y_m, 0.8 * leg_length_m(c.plant));
  // heel strikes alternate left/right (no two landings of the same foot in a row)
  int same_side = 0, strikes = 0, prev = -1;
  for (const Event& e : r.trace.events) {
    if (e.kind != EventKind::heel_strike) continue;
    if (e.side == prev) ++same_side;
    prev = e.side;
    ++strikes;
  }
  CHECK_GT(strikes, 60);            // at least one step per second
  CHECK_LT(same_side, strikes / 20);  // landings alternate (a rare bounce at most)
  // the thesis's passive phase: part of the time every motor voltage is (near) zero
  int quiet = 0;
  for (const TickRecord& t : r.trace.ticks) {
    bool all = true;
    for (double v : t.joint_voltage_v) all = all && std::fabs(v) < 0.1;
    quiet += all ? 1 : 0;
  }
  const double passive = static_cast<double>(quiet) / static_cast<double>(r.trace.ticks.size());
  CHECK_GT(passive, 0.05);
  CHECK_LT(passive, 0.6);
}

TEST_CASE("outside the stable region the robot falls and the result says why and when") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 20.0;
  set_theta_es_hip(c.params, 95.0f);  // swing leg stops barely ahead of the trunk axis
  set_gain_hip(c.params, 1.5f);
  const SimResult r = run_simulation(c);
  CHECK(r.fell);
  CHECK_GT(r.fall_time_s, 0.0);
  CHECK_LT(r.fall_time_s, 20.0);
  CHECK_NEAR(r.sim_seconds, r.fall_time_s, 0.0011);  // stop_on_fall: the run ends there
  CHECK(!r.fall_reason.empty());
  bool fall_event = false;
  for (const Event& e : r.trace.events)
    if (e.kind == EventKind::fall) fall_event = std::strcmp(e.why, r.fall_reason.c_str()) == 0;
  CHECK(fall_event);
}

TEST_CASE("with the motors unpowered (gain 0) the robot collapses") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 10.0;
  set_gain_hip(c.params, 0.0f);
  const SimResult r = run_simulation(c);
  CHECK(r.fell);
  CHECK_LT(r.fall_time_s, 3.0);
}

TEST_CASE("stop_on_fall = false keeps simulating after the fall") {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 3.0;
  c.stop_on_fall = false;
  set_gain_hip(c.params, 0.0f);
  const SimResult r = run_simulation(c);
  CHECK(r.fell);
  CHECK_NEAR(r.sim_seconds, 3.0, 1e-6);
}

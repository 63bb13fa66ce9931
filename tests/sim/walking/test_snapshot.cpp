// The plant interface for what comes next: a run is deterministic, a snapshot continues
// exactly, a plant state can be set (Poincare maps), and simulations share no state.
#include <cmath>

#include "check.hpp"
#include "sim/foot_contact.hpp"
#include "sim/multibody.hpp"
#include "sim/simulation.hpp"

using namespace runbot::sim;

namespace {
SimConfig short_config(double duration_s) {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = duration_s;
  c.record_every_ticks = 0;
  return c;
}
void run_for(Simulation& sim, double seconds) {
  const double end = sim.time_s() + seconds;
  while (sim.time_s() < end - 1e-9 && sim.step_tick()) {
  }
}
}  // namespace

TEST_CASE("same config, same seed: identical runs; another seed: a different run") {
  const SimResult a = run_simulation(short_config(5.0));
  const SimResult b = run_simulation(short_config(5.0));
  CHECK_EQ(a.mean_speed_mps, b.mean_speed_mps);
  SimConfig c = short_config(5.0);
  c.noise_seed = 7;
  const SimResult d = run_simulation(c);
  CHECK_NE(a.mean_speed_mps, d.mean_speed_mps);
}

TEST_CASE("snapshot and restore continue exactly as the original run") {
  Simulation sim(short_config(10.0));
  run_for(sim, 2.0);
  const auto snap = sim.snapshot();
  REQUIRE(snap != nullptr);
  run_for(sim, 1.5);
  const PlantState first = sim.state();
  const int strikes_first = sim.heel_strikes();
  sim.restore(*snap);
  CHECK_NEAR(sim.time_s(), 2.0, 1e-9);
  run_for(sim, 1.5);
  const PlantState second = sim.state();
  for (std::size_t i = 0; i < kDof; ++i) {
    CHECK_EQ(first.q[i], second.q[i]);
    CHECK_EQ(first.qd[i], second.qd[i]);
  }
  CHECK_EQ(strikes_first, sim.heel_strikes());
}

TEST_CASE("two simulations stepped interleaved match two run alone (no shared state)") {
  Simulation a(short_config(3.0));
  SimConfig other = short_config(3.0);
  set_theta_es_hip(other.params, 130.0f);
  Simulation b(other);
  while (a.step_tick() && b.step_tick()) {
  }
  while (a.step_tick()) {
  }
  Simulation alone(short_config(3.0));
  alone.run();
  CHECK_EQ(a.state().q[kBaseX], alone.state().q[kBaseX]);
  CHECK_EQ(a.state().q[kTrunk], alone.state().q[kTrunk]);
  CHECK_NE(a.state().q[kBaseX], b.state().q[kBaseX]);
}

TEST_CASE("set_state starts from a given plant state") {
  Simulation sim(short_config(10.0));
  run_for(sim, 1.0);
  PlantState s = sim.state();
  s.q[kBaseX] += 5.0;  // the same posture 5 m further on
  s.t_s = 4.0;
  sim.set_state(s);
  CHECK_NEAR(sim.state().q[kBaseX], s.q[kBaseX], 0.0);
  CHECK_NEAR(sim.time_s(), 4.0, 0.0);
  run_for(sim, 0.5);
  CHECK_GT(sim.state().q[kBaseX], s.q[kBaseX]);  // still walking forward from there
}

TEST_CASE("run_until stops at the next heel strike and gives the state at the impact") {
  Simulation sim(short_config(20.0));
  run_for(sim, 3.0);
  REQUIRE(sim.run_until(EventKind::heel_strike, 0, 2.0));
  const PlantState at = sim.state_at_last_event();
  const Event& e = sim.trace().events.back();
  CHECK(e.kind == EventKind::heel_strike);
  CHECK_EQ(e.side, 0);
  CHECK_NEAR(at.t_s, e.t_s, 1e-12);
  CHECK_LE(sim.time_s() - at.t_s, 0.001 + 1e-9);  // within the tick that found it
  // at that state the left foot has just reached the ground: touching, barely sunk in
  const SimConfig c = short_config(20.0);
  Kinematics k;
  forward_kinematics(c.plant, at.q, k);
  const ContactGeometry g = foot_contact(c.plant, c.terrain, k.foot_centre[0], k.angle[shank_body(0)]);
  CHECK(g.touching);
  CHECK_LT(g.depth_m, 0.001);
  // the next left heel strike comes one gait cycle later (two steps)
  REQUIRE(sim.run_until(EventKind::heel_strike, 0, 2.0));
  const double cycle = sim.state_at_last_event().t_s - at.t_s;
  CHECK_GT(cycle, 0.3);
  CHECK_LT(cycle, 1.5);
  // and a fall is never reached at the defaults
  CHECK(!sim.run_until(EventKind::fall, -1, 1.0));
}

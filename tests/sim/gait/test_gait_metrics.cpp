// Gait metrics on synthetic traces whose speed, period, passive share and double support
// are known by construction.
#include <cmath>

#include "check.hpp"
#include "gait/gait_metrics.hpp"
#include "synthetic_gait.hpp"

using runbot::gait::analyse_gait;
using runbot::gait::detect_heel_strikes;
using runbot::gait::GaitSettings;
using runbot::testing::make_synthetic_trace;
using runbot::testing::SyntheticGait;

TEST_CASE("known speed, period and step length are measured") {
  SyntheticGait g;
  g.speed_mps = 0.6;
  g.period_s = 0.3;
  const auto m = analyse_gait(make_synthetic_trace(g));
  CHECK_NEAR(m.speed_mps, 0.6, 1e-6);
  CHECK_NEAR(m.step_period_s, 0.3, 1e-6);
  CHECK_NEAR(m.step_length_m, 0.18, 1e-6);
  CHECK_NEAR(m.speed_leg_lengths_per_s, 0.6 / 0.23, 1e-5);
  CHECK_NEAR(m.froude, 0.36 / (9.81 * 0.23), 1e-6);
  // Window 2..10 s holds strikes at 2.1, 2.4, ..., 9.9 -> 26 steps.
  CHECK_EQ(m.steps, 26);
  CHECK(!m.fell);
  for (const auto& s : m.step_list) CHECK_NEAR(s.hip_speed_mps, 0.6, 1e-6);
}

TEST_CASE("Froude number of the thesis's fastest RunBot gait (fig. 3.16: 0.8 m/s -> 0.28)") {
  CHECK_NEAR(runbot::gait::froude_number(0.8, 0.23), 0.28, 0.005);
  CHECK_NEAR(0.8 / runbot::gait::kRunbotLegLength_m, 3.5, 0.03);
}

TEST_CASE("chattering contact at landing adds no steps") {
  SyntheticGait g;
  g.chatter_s = 0.010;  // 10 ms of 2 ms off / 2 ms on bouncing at every landing
  const auto trace = make_synthetic_trace(g);
  GaitSettings s;
  s.transient_s = 0.0;
  const auto strikes = detect_heel_strikes(trace, s);
  // Landings at 0.3, 0.6, ..., 9.9 s (the initial posture is no landing) -> 33
  CHECK_EQ(strikes.size(), std::size_t{33});
  for (std::size_t i = 0; i < strikes.size(); ++i) {
    CHECK_NEAR(strikes[i].t_s, 0.3 * static_cast<double>(i + 1), 1e-9);
    CHECK_EQ(strikes[i].side, static_cast<int>((i + 1) % 2));
  }
  const auto m = analyse_gait(trace);
  CHECK_NEAR(m.step_period_s, 0.3, 1e-6);
}

TEST_CASE("without the debounce the same chatter would be counted (the test can fail)") {
  SyntheticGait g;
  g.chatter_s = 0.010;
  g.double_support_s = 0.0;
  GaitSettings s;
  s.transient_s = 0.0;
  s.contact_debounce_s = 0.0;
  s.min_step_period_s = 0.0;
  // With no double support the bouncing stance foot alternates with nothing, so alternation
  // alone still counts one step per landing: chatter is removed by alternation ...
  const auto strikes = detect_heel_strikes(make_synthetic_trace(g), s);
  CHECK_EQ(strikes.size(), std::size_t{33});
  // ... and the debounced contact itself is clean: one rising edge per landing.
  GaitSettings d;
  const auto contact = runbot::gait::debounced_contact(make_synthetic_trace(g), d.contact_debounce_s);
  int rising_left = 0;
  for (std::size_t i = 1; i < contact.size(); ++i)
    if (contact[i][0] && !contact[i - 1][0]) ++rising_left;
  CHECK_EQ(rising_left, 16);  // left lands at 0.6, 1.2, ..., 9.6 s
}

TEST_CASE("a foot that lands twice in a row is one step") {
  SyntheticGait g;
  g.double_support_s = 0.0;
  auto trace = make_synthetic_trace(g);
  // Lift the right foot (stance during 2.1..2.4 s) off for 30 ms in the middle of its stance
  // and put it down again: debounced this is a second touchdown of the same foot.
  for (auto& r : trace.ticks)
    if (r.t_s >= 2.20 && r.t_s < 2.23) r.foot_contact[1] = false;
  GaitSettings s;
  s.transient_s = 0.0;
  const auto strikes = detect_heel_strikes(trace, s);
  CHECK_EQ(strikes.size(), std::size_t{33});
}

TEST_CASE("passive fraction: share of time with all four voltages below 0.05 V") {
  SyntheticGait g;
  g.passive_from = 0.4;
  g.passive_to = 0.733;  // one third of every step
  const auto m = analyse_gait(make_synthetic_trace(g));
  CHECK_NEAR(m.passive_fraction, 0.333, 0.01);
  // With a higher threshold than the active voltages everything is passive.
  GaitSettings s;
  s.passive_threshold_v = 5.0;
  CHECK_NEAR(analyse_gait(make_synthetic_trace(g), s).passive_fraction, 1.0, 1e-9);
}

TEST_CASE("double support per step") {
  SyntheticGait g;
  g.double_support_s = 0.025;
  auto m = analyse_gait(make_synthetic_trace(g));
  CHECK_NEAR(m.double_support_s, 0.025, 0.002);
  g.double_support_s = 0.0;
  m = analyse_gait(make_synthetic_trace(g));
  CHECK_NEAR(m.double_support_s, 0.0, 0.0015);
}

TEST_CASE("the initial transient is skipped") {
  SyntheticGait g;
  g.slow_until_s = 3.0;
  g.slow_speed_mps = 0.2;
  g.speed_mps = 0.7;
  GaitSettings s;
  s.transient_s = 3.5;
  CHECK_NEAR(analyse_gait(make_synthetic_trace(g), s).speed_mps, 0.7, 1e-6);
  s.transient_s = 0.0;  // from the start the slow phase pulls the mean down
  CHECK_LT(analyse_gait(make_synthetic_trace(g), s).speed_mps, 0.6);
}

TEST_CASE("a fall is reported with its time and reason and ends the analysis") {
  SyntheticGait g;
  auto trace = make_synthetic_trace(g);
  trace.events.push_back({runbot::sim::EventKind::heel_strike, 0.3, 1, nullptr});
  trace.events.push_back({runbot::sim::EventKind::fall, 6.05, -1, "trunk pitched forward"});
  const auto m = analyse_gait(trace);
  CHECK(m.fell);
  CHECK_NEAR(m.fall_time_s, 6.05, 1e-12);
  CHECK_EQ(m.fall_reason, std::string("trunk pitched forward"));
  CHECK_NEAR(m.analysed_to_s, 6.05, 1e-12);
  // steps 2.1 .. 6.0 -> 13
  CHECK_EQ(m.steps, 13);
}

TEST_CASE("a trace shorter than the transient gives no steps and no nonsense") {
  SyntheticGait g;
  g.duration_s = 1.0;
  const auto m = analyse_gait(make_synthetic_trace(g));
  CHECK_EQ(m.steps, 0);
  CHECK(std::isfinite(m.speed_mps));
  CHECK(std::isfinite(m.froude));
  const auto empty = analyse_gait(runbot::sim::Trace{});
  CHECK_EQ(empty.steps, 0);
  CHECK_EQ(empty.speed_mps, 0.0);
}

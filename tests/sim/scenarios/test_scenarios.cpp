// Every scenario of issue 4 item 6 run on the simulated RunBot with the firmware's fixed-point
// controller, each with an assertion on its outcome that a broken plant, controller or
// preset would fail. Short simulated times (8-12 s each).
#include <string>

#include "check.hpp"
#include "core/parameters.hpp"
#include "gait/gait_metrics.hpp"
#include "scenarios/scenario_outcome.hpp"
#include "scenarios/scenarios.hpp"
#include "sim/simulation.hpp"

using namespace runbot;
using scenarios::ScenarioId;

namespace {

struct Ran {
  scenarios::Scenario scenario;
  sim::SimResult result;
  gait::GaitMetrics metrics;
  scenarios::ScenarioOutcome outcome;
};

Ran run(ScenarioId id, double duration_s = 0.0) {
  Ran r;
  r.scenario = scenarios::make_scenario(id, sim::Robot::runbot, duration_s);
  r.result = sim::run_simulation(r.scenario.config);
  r.metrics = gait::analyse_gait(r.result.trace, scenarios::gait_settings_for(r.scenario));
  r.outcome = scenarios::judge_scenario(r.scenario, r.result, r.metrics);
  std::printf("  %s: %s\n", scenarios::scenario_info(id).name, r.outcome.summary.c_str());
  return r;
}

}  // namespace

TEST_CASE("every scenario has a unique name and is found by it") {
  const auto& all = scenarios::all_scenarios();
  CHECK_EQ(all.size(), std::size_t{6});
  for (const auto& s : all) {
    const auto id = scenarios::find_scenario(s.name);
    REQUIRE(id.has_value());
    CHECK(*id == s.id);
  }
  CHECK(!scenarios::find_scenario("moon").has_value());
}

TEST_CASE("presets set what they say (a refused value would silently keep the default)") {
  const auto sc = scenarios::make_scenario(ScenarioId::speed_change, sim::Robot::runbot);
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_theta_es_deg), 135.0f);
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_gain), 2.0f);
  REQUIRE(sc.config.schedule.size() == std::size_t{2});
  for (const auto& ch : sc.config.schedule) {
    CHECK_NEAR(ch.t_s, sc.event_t_s, 1e-12);
    core::ParamSet probe;
    CHECK(probe.set(ch.id, ch.value, true) == core::SetStatus::ok);  // live and in range
  }
  const auto up = scenarios::make_scenario(ScenarioId::slope_up, sim::Robot::runbot);
  CHECK_EQ(up.config.params.get(core::ParamId::control_actuation), 1.0f);
  CHECK_EQ(up.config.params.get(core::ParamId::hip_theta_es_deg), 105.0f);
  CHECK_EQ(up.config.params.get(core::ParamId::hip_eq41_symmetric), 1.0f);
  CHECK_EQ(up.config.params.get(core::ParamId::muscle_hip_alpha), 46.0f);
  CHECK_EQ(up.config.params.get(core::ParamId::muscle_knee_delta), 0.005f);
  CHECK_NEAR(up.config.terrain.slope_rad, 0.05, 1e-12);
  const auto down = scenarios::make_scenario(ScenarioId::slope_down, sim::Robot::runbot);
  CHECK_NEAR(down.config.terrain.slope_rad * 180.0 / 3.14159265358979323846, -5.0, 1e-9);
  const auto ob = scenarios::make_scenario(ScenarioId::obstacle, sim::Robot::runbot);
  CHECK_NEAR(ob.config.terrain.obstacle_height_m, 0.009, 1e-12);
  const auto push = scenarios::make_scenario(ScenarioId::push, sim::Robot::runbot);
  REQUIRE(push.config.pushes.size() == std::size_t{1});
  CHECK(push.config.pushes[0].force_x_n != 0.0);
  CHECK_NEAR(scenarios::make_scenario(ScenarioId::flat, sim::Robot::runbot, 3.0).config.duration_s, 3.0, 1e-12);
}

TEST_CASE("flat: walks at 0.3-0.9 m/s with passive phases and short double support") {
  const Ran r = run(ScenarioId::flat);
  CHECK(!r.result.fell);
  CHECK(r.outcome.as_expected);
  CHECK_GE(r.metrics.speed_mps, 0.3);
  CHECK_LE(r.metrics.speed_mps, 0.9);
  CHECK_GE(r.metrics.steps, 15);
  CHECK_GT(r.metrics.passive_fraction, 0.05);   // fig. 2.8: all four motors off for a while
  CHECK_LT(r.metrics.double_support_s, 0.040);  // §2.5.1: "usually less than 40 ms"
}

TEST_CASE("speed-change: from S to F on the fly, faster by at least 15 %, no fall (fig. 3.7)") {
  const Ran r = run(ScenarioId::speed_change);
  CHECK_EQ(r.result.refused_param_changes, 0);  // the switch to F really happened
  CHECK(!r.result.fell);
  CHECK_GT(r.outcome.speed_before_mps, 0.2);
  CHECK_GE(r.outcome.speed_gain, scenarios::kSpeedChangeMinGain);
  CHECK(r.outcome.as_expected);
}

TEST_CASE("obstacle: steps onto and over the 9 mm block without falling (fig. 3.8)") {
  const Ran r = run(ScenarioId::obstacle);
  CHECK(!r.result.fell);
  CHECK_GE(r.outcome.landings_on_obstacle, 1);
  CHECK_GE(r.outcome.obstacle_margin_m, 0.0);
  CHECK(r.outcome.as_expected);
}

TEST_CASE("slope-down: walks down the 5 degree slope without falling (fig. 3.9)") {
  const Ran r = run(ScenarioId::slope_down);
  CHECK(!r.result.fell);
  CHECK_GE(r.outcome.steps_on_slope, scenarios::kSlopeMinSteps);
  CHECK(r.outcome.as_expected);
}

TEST_CASE("slope-up: walks up 0.05 rad with muscle actuation (fig. 4.5)") {
  const Ran r = run(ScenarioId::slope_up);
  CHECK(!r.result.fell);
  CHECK_GE(r.outcome.steps_on_slope, scenarios::kSlopeMinSteps);
  CHECK(r.outcome.as_expected);
}

TEST_CASE("push: felt, no fall, and back on the limit cycle within 10 % (return measured)") {
  const Ran r = run(ScenarioId::push);
  CHECK(!r.result.fell);
  CHECK_GT(r.outcome.pre_push_step_speed_mps, 0.2);
  CHECK_GE(r.outcome.max_push_deviation, 0.10);  // the push really disturbed the gait
  CHECK_GE(r.outcome.push_return_s, 0.0);
  CHECK_LE(r.outcome.push_return_s, scenarios::kPushMaxReturn_s);
  CHECK(r.outcome.as_expected);
}

TEST_CASE("outside the stable region the robot falls and the judgement says so") {
  auto sc = scenarios::make_scenario(ScenarioId::flat, sim::Robot::runbot, 6.0);
  // Low Theta_ES,h with a low gain: measured to fall within a second (the trunk pitches over).
  REQUIRE(sc.config.params.set(core::ParamId::hip_theta_es_deg, 105.0f, false) == core::SetStatus::ok);
  REQUIRE(sc.config.params.set(core::ParamId::hip_gain, 1.5f, false) == core::SetStatus::ok);
  const auto result = sim::run_simulation(sc.config);
  const auto m = gait::analyse_gait(result.trace, scenarios::gait_settings_for(sc));
  const auto o = scenarios::judge_scenario(sc, result, m);
  CHECK(result.fell);
  CHECK(m.fell);
  CHECK(!o.as_expected);
  CHECK(o.summary.find("fell at t =") != std::string::npos);
  CHECK(!m.fall_reason.empty());
}

// The priority rules of section 3.3.1: reported (flag), not refused, and why they matter.
#include <cmath>

#include "check.hpp"
#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "test_support_core.hpp"

using namespace runbot::core;

TEST_CASE("thesis values satisfy all three rules exactly (Theta_M = 1, 10/15/30)") {
  ParamSet p;
  CHECK_EQ(priority_rule_violations(p), 0u);
  CHECK_EQ(compile_config(p).config_fault_bits, 0u);
}

TEST_CASE("breaking a rule by a weight or Theta_M is accepted but flagged per rule") {
  ParamSet p;
  CHECK(p.set(ParamId::motor_theta_m, 1.5f, true) == SetStatus::ok);  // 5 >= 5.5 fails twice
  CHECK_EQ(priority_rule_violations(p), 6u);
  p.reset_to_defaults();
  CHECK(p.set(ParamId::weight_w_gm, 4.0f, true) == SetStatus::ok);
  CHECK_EQ(priority_rule_violations(p), 1u);
  p.reset_to_defaults();
  CHECK(p.set(ParamId::weight_w_sm, 29.0f, true) == SetStatus::ok);
  CHECK_EQ(priority_rule_violations(p), 4u);
  p.reset_to_defaults();
  CHECK(p.set(ParamId::motor_theta_m, 5.0f, true) == SetStatus::ok);  // the prototype's value
  CHECK_EQ(priority_rule_violations(p), 6u);
  CHECK(p.set(ParamId::weight_w_am, 25.0f, true) == SetStatus::ok);   // 25-10 >= 9
  CHECK(p.set(ParamId::weight_w_sm, 45.0f, true) == SetStatus::ok);   // 45-25-10 >= 9
  CHECK_EQ(priority_rule_violations(p), 0u);
}

TEST_CASE("a flagged config shows in fault_bits but does not stop the motors") {
  ParamSet p;
  REQUIRE(p.set(ParamId::weight_w_sm, 20.0f, true) == SetStatus::ok);
  Controller c(compile_config(p));
  c.set_armed(true);
  const TickOutput& o = c.tick(testing::make_sample(100, 150, 100, 150, 3.0, 0.1));
  CHECK_EQ(o.fault_bits, static_cast<std::uint32_t>(kFaultPriorityRules));
  CHECK_NE(o.joint_voltage_mv[0], 0);
  REQUIRE(p.set(ParamId::control_network, 1.0f, false) == SetStatus::ok);
  CHECK_EQ(compile_config(p).config_fault_bits, 0u);  // the rules are the RunBot network's
}

TEST_CASE("why: with rule 3 broken the knee extensor keeps pushing past Theta_ES,k") {
  // left knee beyond Theta_ES,k while the stretch receptor and ground contact both excite
  // its extensor: -W_SM + W_AM + W_GM decides
  const SensorSample s = testing::make_sample(120, 179, 100, 150, 3.0, 0.1);
  ParamSet good;
  ParamSet broken;
  // The rules are stated for the absolute output u of eq. 3.4 (the thesis's form).
  // Theta_ES,h = 110 puts the left hip (120) past its AEA, so the stretch receptor fires.
  for (ParamSet* p : {&good, &broken}) {
    REQUIRE(p->set(ParamId::control_output_form, 0.0f, false) == SetStatus::ok);
    REQUIRE(p->set(ParamId::hip_theta_es_deg, 110.0f, false) == SetStatus::ok);
  }
  REQUIRE(broken.set(ParamId::weight_w_sm, 20.0f, true) == SetStatus::ok);
  Controller a(compile_config(good)), b(compile_config(broken));
  for (int i = 0; i < 200; ++i) {
    a.tick(s);
    b.tick(s);
  }
  CHECK_LT(u_extensor(a.last(), 1), 0.05);  // -30 + 15 + 10 = -5: angle sensor wins
  CHECK_GT(u_extensor(b.last(), 1), 0.9);   // -20 + 15 + 10 = +5: it does not
}

// Each neuron type against its equation at hand-computed points, the exact discretisation
// y += (1 - exp(-dt/tau)) (x - y), and the reflex logic of fig.2.4 / fig.3.5.
#include <cmath>

#include "check.hpp"
#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "test_support_core.hpp"

using namespace runbot::core;
using runbot::core::testing::logistic;

namespace {
constexpr int HL = 0, KL = 1, HR = 2, KR = 3;

// 0.1 deg per count and 1 mV per count: raw counts then read as round numbers
ParamSet round_number_calibration() {
  ParamSet p = testing::thesis_params();
  for (const char* n : {"cal.hip_left.gain_deg_per_count", "cal.knee_left.gain_deg_per_count",
                        "cal.hip_right.gain_deg_per_count", "cal.knee_right.gain_deg_per_count"}) {
    REQUIRE(p.set(n, 0.1f, false) == SetStatus::ok);
  }
  REQUIRE(p.set("cal.piezo_left.gain_v_per_count", 0.001f, false) == SetStatus::ok);
  REQUIRE(p.set("cal.piezo_right.gain_v_per_count", 0.001f, false) == SetStatus::ok);
  // the hand-computed points below are at the thesis's Theta_ES,h = 110 (the table's
  // default is the simulator's tuned 135)
  REQUIRE(p.set("hip.theta_es_deg", 110.0f, false) == SetStatus::ok);
  return p;
}

SensorSample raw(std::uint16_t hl, std::uint16_t kl, std::uint16_t hr, std::uint16_t kr, std::uint16_t pl,
                 std::uint16_t pr) {
  SensorSample s{};
  s.joint_adc[0] = hl;
  s.joint_adc[1] = kl;
  s.joint_adc[2] = hr;
  s.joint_adc[3] = kr;
  s.piezo_adc[0] = pl;
  s.piezo_adc[1] = pr;
  s.supply_adc = 1489;  // 13.2 V with the default supply calibration
  return s;
}

double neuron(const TickOutput& o, int s) { return q_to_double(o.neuron[s]); }
}  // namespace

TEST_CASE("RunBot sensor neurons and receptors at hand-computed points (eqs.3.1, 3.2, 2.3, 2.5)") {
  Controller c(compile_config(round_number_calibration()));
  // hip L 110.0 = Theta_ES,h; knee L 110.0 = Theta_FS,k; hip R 111.0; knee R 174.5; V_L 2.5, V_R 0
  const TickOutput& o = c.tick(raw(1100, 1100, 1110, 1745, 2500, 0));
  CHECK_NEAR(angle_deg(o, HL), 110.0, 1e-3);
  CHECK_NEAR(neuron(o, slot(kSlotES, HL)), 0.5, 1e-4);                 // at threshold
  CHECK_NEAR(neuron(o, slot(kSlotES, HR)), logistic(2.0), 1e-4);       // alpha 2, 1 deg above
  CHECK_NEAR(neuron(o, slot(kSlotFS, HL)), 0.0, 1e-4);                 // 25 deg above Theta_FS
  CHECK_NEAR(neuron(o, slot(kSlotFS, KL)), 0.5, 1e-4);
  CHECK_NEAR(neuron(o, slot(kSlotES, KR)), logistic(-1.0), 1e-4);      // 0.5 deg below 175
  CHECK_NEAR(neuron(o, slot(kSlotA, 0)), 0.5, 1e-4);                   // Theta_A = Theta_ES,h
  CHECK_NEAR(neuron(o, slot(kSlotA, 1)), logistic(2.0), 1e-4);
  CHECK_NEAR(neuron(o, slot(kSlotG, 0)), logistic(2.0 * (2.5 - 2.0)), 1e-4);  // eq.2.5
  CHECK_NEAR(neuron(o, slot(kSlotG, 1)), logistic(2.0 * (-2.5 - 2.0)), 1e-4); // eq.2.6
}

TEST_CASE("early-network sensor neurons: ES active below, FS active above (eqs.2.7, 2.8)") {
  ParamSet p = round_number_calibration();
  REQUIRE(p.set(ParamId::control_network, 1.0f, false) == SetStatus::ok);
  Controller c(compile_config(p));
  // hip L 114 (1 below Theta_ES 115, alpha 4); hip R 71 (1 above Theta_FS 70, alpha 1)
  const TickOutput& o = c.tick(raw(1140, 1790, 710, 1010, 0, 3000));
  CHECK_NEAR(neuron(o, slot(kSlotES, HL)), logistic(4.0), 1e-4);
  CHECK_NEAR(neuron(o, slot(kSlotFS, HR)), logistic(1.0), 1e-4);
  CHECK_NEAR(neuron(o, slot(kSlotES, KL)), logistic(4.0), 1e-4);   // knee 179, Theta_ES 180
  CHECK_NEAR(neuron(o, slot(kSlotFS, KR)), logistic(4.0), 1e-4);   // knee 101, Theta_FS 100
  CHECK_NEAR(neuron(o, slot(kSlotA, 0)), logistic(-4.0), 1e-4);    // Theta_A = 115 (table 2.3)
  CHECK_NEAR(neuron(o, slot(kSlotG, 1)), logistic(4.0 * (3.0 - 2.0)), 1e-4);
}

TEST_CASE("leaky integrator: exact discretisation y_n = x (1 - exp(-n dt/tau)), u = sigma(y - Theta)") {
  for (float tau : {0.010f, 0.005f, 0.0023f}) {
    ControllerConfig cfg = compile_config(testing::thesis_params());
    // one sensor neuron with alpha 0 (rho = 0.5 always) feeding one motor neuron with w = 4
    cfg.sensor_count = 1;
    cfg.sensors[0] = SensorNeuronConfig{kInputAngle, 0, 0};  // sensor neuron 0 = slot ES hip L
    cfg.leaky_count = 1;
    cfg.synapse_count = 1;
    cfg.synapses[0] = SynapseConfig{slot(kSlotES, 0), to_q16(4.0)};
    const double k = 1.0 - std::exp(-0.001 / static_cast<double>(tau));
    cfg.leaky_first_slot = slot(kSlotEM, 0);
    cfg.leaky[0] = LeakyNeuronConfig{1, to_q16(1.0), double_to_fixed(k, 31), 0};
    Controller c(cfg);
    const SensorSample s = testing::make_sample(90, 150, 90, 150, 0, 0);
    for (int n = 1; n <= 100; ++n) {
      const TickOutput& o = c.tick(s);
      const double y = 2.0 * (1.0 - std::exp(-n * 0.001 / static_cast<double>(tau)));
      CHECK_NEAR(q_to_double(o.membrane[slot(kSlotEM, 0)]), y, 2e-4);
      CHECK_NEAR(q_to_double(o.neuron[slot(kSlotEM, 0)]), logistic(y - 1.0), 1e-4);
    }
  }
}

TEST_CASE("idle motor neuron: u = sigma(-Theta_M) = 0.27 absolute, 0 relative to rest") {
  // every joint between its thresholds, equal piezos: the only input left is the ground-
  // contact neurons' rest output W_GM sigma(-alpha_G Theta_G) = 10 sigma(-4) = 0.18
  const SensorSample mid = testing::make_sample(100, 150, 100, 150, 0.0, 0.0);
  ParamSet p = testing::thesis_params();
  REQUIRE(p.set(ParamId::control_output_form, 0.0f, false) == SetStatus::ok);
  Controller absolute(compile_config(p));
  REQUIRE(p.set(ParamId::control_output_form, 1.0f, false) == SetStatus::ok);
  Controller relative(compile_config(p));
  for (int i = 0; i < 300; ++i) {
    absolute.tick(mid);
    relative.tick(mid);
  }
  const double y_rest = 10.0 * logistic(-4.0);
  CHECK_NEAR(u_extensor(absolute.last(), HL), logistic(y_rest - 1.0), 2e-4);
  CHECK_NEAR(u_flexor(absolute.last(), HL), logistic(y_rest - 1.0), 2e-4);
  CHECK_NEAR(u_extensor(relative.last(), HL), logistic(y_rest - 1.0) - logistic(-1.0), 2e-4);
  // with y = 0 exactly (a fresh neuron): sigma(-Theta_M) = 0.2689 absolute, 0 relative
  ControllerConfig cfg = compile_config(testing::thesis_params());
  cfg.sensor_count = 0;
  Controller bare(cfg);
  const TickOutput& o = bare.tick(mid);
  CHECK_NEAR(u_extensor(o, HL), 0.2689414214, 1e-4);
  cfg = compile_config(p);
  cfg.sensor_count = 0;
  Controller bare_relative(cfg);
  CHECK_EQ(bare_relative.tick(mid).neuron[slot(kSlotEM, HL)], 0);
}

TEST_CASE("direct drive eq.3.5: V = M G (u_E - u_F), G_knee = 0.9 G_hip, polarity flips the sign") {
  ParamSet p = testing::thesis_params();
  Controller c(compile_config(p));
  REQUIRE(p.set(ParamId::knee_right_motor_reversed, 1.0f, false) == SetStatus::ok);
  Controller flipped(compile_config(p));
  c.set_armed(true);
  flipped.set_armed(true);
  const SensorSample s = testing::make_sample(100, 150, 100, 150, 3.0, 0.1);  // left stance
  for (int i = 0; i < 200; ++i) {
    c.tick(s);
    flipped.tick(s);
  }
  const TickOutput& o = c.last();
  for (int j = 0; j < kJointCount; ++j) {
    const double g = 2.5 * ((j == KL || j == KR) ? 0.9 : 1.0);
    CHECK_NEAR(voltage_v(o, j), 3.0 * g * (u_extensor(o, j) - u_flexor(o, j)), 1.5e-3);
  }
  CHECK_EQ(flipped.last().joint_voltage_mv[KR], -o.joint_voltage_mv[KR]);
  CHECK_EQ(flipped.last().joint_voltage_mv[HL], o.joint_voltage_mv[HL]);
}

TEST_CASE("reflex logic of fig.3.5: left contact flexes the left hip, swings the right leg") {
  Controller c(compile_config(testing::thesis_params()));
  c.set_armed(true);
  // left foot loaded, every joint between its thresholds
  SensorSample s = testing::make_sample(100, 150, 100, 150, 3.0, 0.1);
  for (int i = 0; i < 100; ++i) c.tick(s);
  CHECK_LT(voltage_v(c.last(), HL), -3.0);  // stance hip flexor (backward): propels
  CHECK_GT(voltage_v(c.last(), KL), 3.0);   // stance knee extensor
  CHECK_GT(voltage_v(c.last(), HR), 3.0);   // swing hip extensor (forward)
  CHECK_LT(voltage_v(c.last(), KR), -3.0);  // swing knee flexor: foot clearance
  // the right hip passes Theta_ES,h = AEA: stretch receptor extends the right knee, the
  // right hip's extensor sensor switches its own extensor off
  s = testing::make_sample(100, 150, 120, 150, 3.0, 0.1);
  for (int i = 0; i < 100; ++i) c.tick(s);
  CHECK_GT(voltage_v(c.last(), KR), 3.0);
  CHECK_LT(voltage_v(c.last(), HR), 0.5);
  // the right knee reaches Theta_ES,k: its extensor turns off (priority of the angle sensor)
  s = testing::make_sample(100, 150, 120, 178, 3.0, 0.1);
  for (int i = 0; i < 100; ++i) c.tick(s);
  CHECK_LT(std::fabs(voltage_v(c.last(), KR)), 0.9);
}

TEST_CASE("early network logic: ground contact selects through the inter-neurons") {
  ParamSet p = testing::thesis_params();
  REQUIRE(p.set(ParamId::control_network, 1.0f, false) == SetStatus::ok);
  Controller c(compile_config(p));
  c.set_armed(true);
  const SensorSample s = testing::make_sample(95, 140, 95, 140, 3.0, 0.1);  // left stance
  for (int i = 0; i < 100; ++i) c.tick(s);
  const TickOutput& o = c.last();
  CHECK_GT(q_to_double(o.neuron[slot(kSlotFI, HL)]), 0.5);  // G_L -> FI hip L
  CHECK_GT(q_to_double(o.neuron[slot(kSlotEI, HR)]), 0.5);  // G_L -> EI hip R
  CHECK_LT(q_to_double(o.neuron[slot(kSlotEI, HL)]), 0.05);
  CHECK_LT(voltage_v(o, HL), -2.0);  // FI inhibits EM: the left hip flexes
  CHECK_GT(voltage_v(o, HR), 2.0);
  CHECK_GT(voltage_v(o, KL), 2.0);
  CHECK_LT(voltage_v(o, KR), -2.0);
}

TEST_CASE("the prototype's fact: absolute u drives ~2 V from an idle extensor, relative u does not") {
  // left hip behind Theta_FS,h (flexor sensor inhibits FM), feet unloaded: only the idle
  // extensor motor neuron is left (plus the contact neurons' rest output 10 sigma(-4))
  const SensorSample s = testing::make_sample(80, 150, 100, 150, 0.0, 0.0);
  ParamSet p = testing::thesis_params();
  REQUIRE(p.set(ParamId::control_output_form, 0.0f, false) == SetStatus::ok);
  Controller absolute(compile_config(p));
  REQUIRE(p.set(ParamId::control_output_form, 1.0f, false) == SetStatus::ok);
  Controller relative(compile_config(p));
  absolute.set_armed(true);
  relative.set_armed(true);
  for (int i = 0; i < 300; ++i) {
    absolute.tick(s);
    relative.tick(s);
  }
  CHECK_GT(voltage_v(absolute.last(), HL), 1.9);  // M G sigma(-Theta_M) = 7.5 * 0.27 = 2.0 V
  CHECK_LT(voltage_v(relative.last(), HL), 0.4);
  CHECK_GE(voltage_v(relative.last(), HL), 0.0);
}

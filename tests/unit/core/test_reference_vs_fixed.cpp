// The fixed-point core against the float reference (host_tools/reference) over long random
// and scripted sensor traces, both networks, both actuations, both output forms: every
// tick's commanded voltage within 0.05 V. Prints the worst error per combination.
#include <cmath>
#include <cstdio>
#include <string>

#include "check.hpp"
#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "reference/reference_controller.hpp"
#include "traces.hpp"

using namespace runbot::core;
using runbot::reference::ReferenceController;

namespace {

struct Worst {
  double volts = 0.0;
  double neuron = 0.0;
  int tick = -1;
  int fault_mismatches = 0;
  double informative = 0.0;  // share of joint-ticks with 0.1 V < |V| < limit - 0.1 V
};

Worst compare(const ParamSet& params, const std::vector<SensorSample>& trace) {
  Controller fixed(compile_config(params));
  ReferenceController ref(params);
  fixed.set_armed(true);
  ref.set_armed(true);
  Worst w;
  for (std::size_t t = 0; t < trace.size(); ++t) {
    const TickOutput& a = fixed.tick(trace[t]);
    const auto& b = ref.tick(trace[t]);
    for (int j = 0; j < kJointCount; ++j) {
      const auto ju = static_cast<std::size_t>(j);
      const double dv = std::fabs(voltage_v(a, j) - b.joint_voltage_v[ju]);
      if (dv > w.volts) {
        w.volts = dv;
        w.tick = static_cast<int>(t);
      }
      const double v = std::fabs(b.joint_voltage_v[ju]);
      if (v > 0.1 && v < 10.3) w.informative += 1.0;
      w.neuron = std::fmax(w.neuron, std::fabs(u_extensor(a, j) - b.u_em[ju]));
      w.neuron = std::fmax(w.neuron, std::fabs(u_flexor(a, j) - b.u_fm[ju]));
      w.neuron = std::fmax(w.neuron, std::fabs(q_to_double(a.neuron[slot(kSlotES, j)]) - b.rho_es[ju]));
      w.neuron = std::fmax(w.neuron, std::fabs(q_to_double(a.neuron[slot(kSlotFS, j)]) - b.rho_fs[ju]));
      w.neuron = std::fmax(w.neuron, std::fabs(q_to_double(a.neuron[slot(kSlotEI, j)]) - b.u_ei[ju]));
      w.neuron = std::fmax(w.neuron, std::fabs(q_to_double(a.neuron[slot(kSlotFI, j)]) - b.u_fi[ju]));
    }
    for (int f = 0; f < kFootCount; ++f) {
      const auto fu = static_cast<std::size_t>(f);
      w.neuron = std::fmax(w.neuron, std::fabs(q_to_double(a.neuron[slot(kSlotA, f)]) - b.rho_a[fu]));
      w.neuron = std::fmax(w.neuron, std::fabs(q_to_double(a.neuron[slot(kSlotG, f)]) - b.rho_g[fu]));
    }
    if (a.fault_bits != b.fault_bits) ++w.fault_mismatches;
  }
  w.informative /= 4.0 * static_cast<double>(trace.size());
  return w;
}

ParamSet combo(int network, int actuation, int output_form, float theta_m) {
  ParamSet p;
  REQUIRE(p.set(ParamId::control_network, static_cast<float>(network), false) == SetStatus::ok);
  REQUIRE(p.set(ParamId::control_actuation, static_cast<float>(actuation), false) == SetStatus::ok);
  REQUIRE(p.set(ParamId::control_output_form, static_cast<float>(output_form), false) == SetStatus::ok);
  REQUIRE(p.set(ParamId::motor_theta_m, theta_m, false) == SetStatus::ok);
  return p;
}

double g_worst_overall = 0.0;

void run_all(const char* trace_name, const std::vector<SensorSample>& trace) {
  for (int network = 0; network < 2; ++network) {
    for (int actuation = 0; actuation < 2; ++actuation) {
      for (int form = 0; form < 2; ++form) {
        for (float theta_m : {1.0f, 5.0f}) {
          if (network == 1 && theta_m != 1.0f) continue;  // theta_m is the RunBot network's
          const Worst w = compare(combo(network, actuation, form, theta_m), trace);
          std::printf("  %-9s %-6s %-6s %-8s theta_m=%.0f  worst |dV| = %.4f V (tick %d), worst neuron = %.2e, unclipped %.0f%%\n",
                      trace_name, network ? "early" : "runbot", actuation ? "muscle" : "direct",
                      form ? "relative" : "absolute", static_cast<double>(theta_m), w.volts, w.tick, w.neuron, 100.0 * w.informative);
          CHECK_GT(w.informative, 0.2);  // the comparison is not just two clipped rails
          CHECK_LT(w.volts, 0.05);
          CHECK_LT(w.neuron, 2e-3);
          CHECK_EQ(w.fault_mismatches, 0);
          g_worst_overall = std::fmax(g_worst_overall, w.volts);
        }
      }
    }
  }
}

}  // namespace

TEST_CASE("fixed point vs float reference: random traces (60 s at 1 kHz, with rail faults)") {
  run_all("random", testing::random_trace(12345u, 40000, 997));
  run_all("random2", testing::random_trace(777u, 20000));
}

TEST_CASE("fixed point vs float reference: scripted gait-like trace (30 s)") {
  run_all("scripted", testing::scripted_trace(30000));
  std::printf("  worst |dV| over every trace and combination: %.4f V\n", g_worst_overall);
}

TEST_CASE("fixed point vs float reference: changed parameters, live changes mid-trace") {
  for (int actuation = 0; actuation < 2; ++actuation) {
    ParamSet p = combo(0, actuation, 0, 1.0f);
    REQUIRE(p.set(ParamId::hip_gain, 3.45f, true) == SetStatus::ok);
    REQUIRE(p.set(ParamId::hip_alpha_es, 4.0f, true) == SetStatus::ok);
    REQUIRE(p.set(ParamId::motor_tau_s, 0.003f, true) == SetStatus::ok);
    REQUIRE(p.set(ParamId::control_tick_rate_hz, 2000.0f, false) == SetStatus::ok);
    REQUIRE(p.set(ParamId::hip_right_motor_reversed, 1.0f, false) == SetStatus::ok);
    REQUIRE(p.set(ParamId::cal_knee_right_reversed, 1.0f, false) == SetStatus::ok);
    REQUIRE(p.set(ParamId::knee_left_voltage_limit_v, 4.0f, false) == SetStatus::ok);
    REQUIRE(p.set(ParamId::muscle_hip_beta, 0.8f, true) == SetStatus::ok);
    const auto trace = testing::random_trace(4242u, 20000);
    Controller fixed(compile_config(p));
    ReferenceController ref(p);
    fixed.set_armed(true);
    ref.set_armed(true);
    double worst = 0.0;
    for (std::size_t t = 0; t < trace.size(); ++t) {
      if (t == 10000) {  // a live change, as the learner makes it
        REQUIRE(p.set(ParamId::hip_theta_es_deg, 120.0f, true) == SetStatus::ok);
        REQUIRE(p.set(ParamId::hip_gain, 2.0f, true) == SetStatus::ok);
        REQUIRE(p.set(ParamId::muscle_hip_l0_deg, 100.0f, true) == SetStatus::ok);
        fixed.configure(compile_config(p));
        ref.set_params(p);
      }
      const TickOutput& a = fixed.tick(trace[t]);
      const auto& b = ref.tick(trace[t]);
      for (int j = 0; j < kJointCount; ++j) {
        worst = std::fmax(worst, std::fabs(voltage_v(a, j) - b.joint_voltage_v[static_cast<std::size_t>(j)]));
      }
      CHECK_LE(std::abs(a.joint_voltage_mv[1]), 4000);
    }
    std::printf("  changed parameters (%s): worst |dV| = %.4f V\n", actuation ? "muscle" : "direct", worst);
    CHECK_LT(worst, 0.05);
  }
}

// Muscle actuation (eqs.4.2-4.4 realised as the motor voltage of eq.4.12) on a simple 1-DOF
// joint + DC motor model (eqs.4.6-4.8 with di/dt = 0, eq.4.11). With M_E = M_F = 0 the joint
// must settle at L0 without oscillating forever; with a constant activation at
// L = alpha (M_E - M_F) / K + L0.
#include <cmath>
#include <cstdio>

#include "check.hpp"
#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "test_support_core.hpp"

using namespace runbot::core;

namespace {

struct JointPlant {
  double inertia;  // kg m^2 at the output shaft (joint + link + reflected rotor)
  double ra, n, k2, k3, kf;
  double phi_rad;
  double omega = 0.0;
  // eq.4.11: tau_hat = n k2 / Ra V - (n^2 k2 k3 / Ra + kf) dphi/dt; no gravity, no load
  void step(double volts, double dt) {
    const double torque = n * k2 / ra * volts - (n * n * k2 * k3 / ra + kf) * omega;
    omega += torque / inertia * dt;
    phi_rad += omega * dt;
  }
  double deg() const { return phi_rad * 180.0 / 3.14159265358979323846; }
};

struct Settle {
  double final_deg;
  double last_span_deg;  // max - min over the last 3 s
  int crossings;         // sign changes of (phi - target) after the first 0.2 s
};

// activation < 0: no motor-neuron output at all (M_E = M_F = 0); otherwise M_E = 0.5, M_F = 0
Settle run(int joint, double start_deg, double target_deg, bool half_activation) {
  ParamSet p;
  REQUIRE(p.set(ParamId::control_actuation, 1.0f, false) == SetStatus::ok);
  ControllerConfig cfg = compile_config(p);
  cfg.leaky_count = 0;  // the motor neurons are never written: M_E = M_F = 0
  cfg.sensor_count = 0;
  if (half_activation) {
    // one leaky neuron without synapses in the joint's EM slot: y stays 0, and with
    // Theta = 0 its output is sigma(0) = 0.5 exactly
    cfg.leaky_count = 1;
    cfg.leaky_first_slot = slot(kSlotEM, joint);
    cfg.leaky[0] = LeakyNeuronConfig{0, 0, 0, 0};
  }
  Controller c(cfg);
  c.set_armed(true);
  const bool knee = joint == 1 || joint == 3;
  JointPlant plant = knee ? JointPlant{1.0e-4, 11.0, 100.0, 0.00229, 0.00229, 0.0002, 0.0}
                          : JointPlant{5.0e-4, 11.8, 200.0, 0.00527, 0.00527, 0.001, 0.0};
  plant.phi_rad = start_deg * 3.14159265358979323846 / 180.0;
  const double dt_tick = 0.001;
  const int substeps = 20;
  Settle r{0.0, 0.0, 0};
  double lo = 1e9, hi = -1e9;
  double previous_error = start_deg - target_deg;
  const int ticks = 20000;
  for (int t = 0; t < ticks; ++t) {
    SensorSample s = testing::make_sample(100, 150, 100, 150, 0.1, 0.1);
    s.joint_adc[joint] = testing::angle_to_counts(plant.deg());
    const TickOutput& o = c.tick(s);
    const double volts = voltage_v(o, joint);
    for (int k = 0; k < substeps; ++k) plant.step(volts, dt_tick / substeps);
    const double error = plant.deg() - target_deg;
    if (t > 200 && (error > 0.05) != (previous_error > 0.05) && std::fabs(error - previous_error) > 1e-9) ++r.crossings;
    previous_error = error;
    if (t >= ticks - 3000) {
      lo = std::fmin(lo, plant.deg());
      hi = std::fmax(hi, plant.deg());
    }
  }
  r.final_deg = plant.deg();
  r.last_span_deg = hi - lo;
  return r;
}

}  // namespace

TEST_CASE("muscle, M_E = M_F = 0: hip and knee settle at L0 from either side, no lasting oscillation") {
  struct Case { int joint; double start, l0; };
  for (const Case k : {Case{0, 120.0, 90.0}, Case{0, 60.0, 90.0}, Case{1, 120.0, 170.0}, Case{3, 190.0, 170.0}}) {
    const Settle r = run(k.joint, k.start, k.l0, false);
    std::printf("  joint %d from %.0f: final %.3f deg (L0 %.0f), last-3-s span %.4f deg, crossings %d\n",
                k.joint, k.start, r.final_deg, k.l0, r.last_span_deg, r.crossings);
    CHECK_NEAR(r.final_deg, k.l0, 0.5);
    CHECK_LT(r.last_span_deg, 0.2);
    CHECK_LE(r.crossings, 4);
  }
}

TEST_CASE("muscle, M_E = 0.5, M_F = 0: settles at L = alpha (M_E - M_F) / K + L0 (eq.4.4)") {
  // hip: K = 0.5 (0.5 + 0.1) = 0.3, L = 22 * 0.5 / 0.3 + 90 = 126.7 deg
  const double l_hip = 22.0 * 0.5 / (0.5 * 0.6) + 90.0;
  const Settle hip = run(0, 90.0, l_hip, true);
  std::printf("  hip with M_E = 0.5: final %.3f deg (L %.3f)\n", hip.final_deg, l_hip);
  CHECK_NEAR(hip.final_deg, l_hip, 0.5);
  CHECK_LT(hip.last_span_deg, 0.2);
  // the extensor muscle pulls the angle UP: the sign convention the simulator relies on
  CHECK_GT(hip.final_deg, 90.0 + 10.0);
}

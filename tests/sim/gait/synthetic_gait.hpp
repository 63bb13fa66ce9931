// A synthetic walker for testing the gait metrics: a hip moving at a known speed, feet that
// land alternately with a known period, a known double-support time, a known passive share
// of each step, and optional contact chatter at every landing.
#pragma once

#include <cmath>

#include "sim/trace.hpp"

namespace runbot::testing {

struct SyntheticGait {
  double dt_s = 0.001;
  double duration_s = 10.0;
  double speed_mps = 0.6;
  double period_s = 0.3;
  double double_support_s = 0.02;
  double passive_from = 0.5;   // share of each step at which all motors go off ...
  double passive_to = 0.8;     // ... and come back on
  double chatter_s = 0.0;      // after a landing, contact bounces off/on for this long
  // A slower start before this time (the transient the analysis should skip).
  double slow_until_s = 0.0;
  double slow_speed_mps = 0.3;
};

inline double synthetic_hip_x(const SyntheticGait& g, double t) {
  if (t < g.slow_until_s) return g.slow_speed_mps * t;
  return g.slow_speed_mps * g.slow_until_s + g.speed_mps * (t - g.slow_until_s);
}

inline sim::Trace make_synthetic_trace(const SyntheticGait& g) {
  sim::Trace trace;
  const auto n = static_cast<long>(std::lround(g.duration_s / g.dt_s));
  for (long i = 0; i <= n; ++i) {
    sim::TickRecord r;
    r.t_s = static_cast<double>(i) * g.dt_s;
    const double t = r.t_s;
    // Step k starts at k*T when foot (k % 2) lands: left at even k, right at odd k.
    const long k = static_cast<long>(std::floor(t / g.period_s + 1e-9));
    const double phase = t - static_cast<double>(k) * g.period_s;
    const int stance = static_cast<int>(k % 2);
    const int other = 1 - stance;
    r.hip.x_m = synthetic_hip_x(g, t);
    r.hip.y_m = 0.22;
    r.hip_velocity_x_mps = t < g.slow_until_s ? g.slow_speed_mps : g.speed_mps;
    // The stance foot is down; the other foot (which landed one step ago) is still down during
    // the double support at the start of the step.
    bool stance_down = true;
    if (g.chatter_s > 0.0 && phase < g.chatter_s && k > 0) {
      // bounce: 2 ms off every 4 ms
      const long ms = static_cast<long>(std::floor(phase / 0.001));
      stance_down = (ms % 4) < 2;
    }
    r.foot_contact[static_cast<std::size_t>(stance)] = stance_down;
    r.foot_contact[static_cast<std::size_t>(other)] = phase < g.double_support_s && k > 0;
    // Sole of each foot: where it landed (half a step ahead of the hip at landing).
    const double step_len = g.speed_mps * g.period_s;
    for (int side = 0; side < 2; ++side) {
      // last landing time of this foot
      long kl = (k % 2 == side) ? k : k - 1;
      if (kl < 0) kl = 0;
      const double tl = static_cast<double>(kl) * g.period_s;
      r.sole[static_cast<std::size_t>(side)].x_m = synthetic_hip_x(g, tl) + 0.5 * step_len;
    }
    const bool passive = phase >= g.passive_from * g.period_s && phase < g.passive_to * g.period_s;
    for (std::size_t j = 0; j < 4; ++j) r.joint_voltage_v[j] = passive ? 0.01 : (j % 2 ? -2.0 : 3.0);
    trace.ticks.push_back(r);
  }
  return trace;
}

}  // namespace runbot::testing

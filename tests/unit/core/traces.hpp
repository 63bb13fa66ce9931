// Sensor traces for comparing the fixed-point core with the float reference: a seeded
// random walk (with jumps across every threshold and occasional rail readings) and a
// scripted gait-like trace. Deterministic (own xorshift PRNG), host only.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/board_io.hpp"
#include "test_support_core.hpp"

namespace runbot::core::testing {

class XorShift32 {
 public:
  explicit XorShift32(std::uint32_t seed) : s_(seed ? seed : 1u) {}
  std::uint32_t next() {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 17;
    s_ ^= s_ << 5;
    return s_;
  }
  double uniform() { return static_cast<double>(next()) / 4294967296.0; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint32_t s_;
};

// Random walk of all sensors; `rail_every` > 0 puts a pot at a rail now and then.
inline std::vector<SensorSample> random_trace(std::uint32_t seed, int ticks, int rail_every = 0) {
  XorShift32 rng(seed);
  std::vector<SensorSample> out;
  out.reserve(static_cast<std::size_t>(ticks));
  double angle[4] = {95.0, 160.0, 95.0, 160.0};
  const double lo[4] = {40.0, 85.0, 40.0, 85.0}, hi[4] = {150.0, 200.0, 150.0, 200.0};
  double rate[4] = {0, 0, 0, 0};
  double piezo[2] = {0.2, 2.5};
  std::int32_t boom = 0;
  for (int t = 0; t < ticks; ++t) {
    for (int j = 0; j < 4; ++j) {
      rate[j] += rng.uniform(-0.08, 0.08);  // deg/tick, a smooth-ish random walk
      if (rate[j] > 0.8) rate[j] = 0.8;
      if (rate[j] < -0.8) rate[j] = -0.8;
      angle[j] += rate[j];
      if (rng.uniform() < 0.002) angle[j] = rng.uniform(lo[j], hi[j]);  // a jump
      if (angle[j] < lo[j]) { angle[j] = lo[j]; rate[j] = -rate[j]; }
      if (angle[j] > hi[j]) { angle[j] = hi[j]; rate[j] = -rate[j]; }
    }
    for (int f = 0; f < 2; ++f) {
      piezo[f] += rng.uniform(-0.05, 0.05);
      if (rng.uniform() < 0.003) piezo[f] = rng.uniform(0.0, 3.3);
      if (piezo[f] < 0.0) piezo[f] = 0.0;
      if (piezo[f] > 3.25) piezo[f] = 3.25;
    }
    boom += static_cast<std::int32_t>(rng.next() % 5u) - 1;
    SensorSample s = make_sample(angle[0], angle[1], angle[2], angle[3], piezo[0], piezo[1], 12.0, boom);
    if (rail_every > 0 && t % rail_every == rail_every - 1) s.joint_adc[rng.next() % 4u] = (rng.next() & 1u) ? 4095 : 0;
    out.push_back(s);
  }
  return out;
}

// A gait-like trace: hips swing in anti-phase around 95 deg, knees flex in swing, each foot
// loads its piezo in its stance half; plus a slow sweep of every angle through the thresholds.
inline std::vector<SensorSample> scripted_trace(int ticks, double period_s = 0.6, double dt_s = 0.001) {
  std::vector<SensorSample> out;
  out.reserve(static_cast<std::size_t>(ticks));
  const double two_pi = 6.283185307179586;
  for (int t = 0; t < ticks; ++t) {
    const double time = t * dt_s;
    const double ph = two_pi * time / period_s;
    const double sweep = 20.0 * std::sin(two_pi * time / 7.3);  // slow drift over thresholds
    const double hip_l = 95.0 + 25.0 * std::sin(ph) + sweep;
    const double hip_r = 95.0 - 25.0 * std::sin(ph) + sweep;
    const double knee_l = 150.0 + 28.0 * std::cos(ph) + 0.5 * sweep;
    const double knee_r = 150.0 - 28.0 * std::cos(ph) + 0.5 * sweep;
    const double load = std::sin(ph);
    const double piezo_l = load < 0.0 ? 3.0 * std::fmin(1.0, -4.0 * load) : 0.1;
    const double piezo_r = load > 0.0 ? 3.0 * std::fmin(1.0, 4.0 * load) : 0.1;
    out.push_back(make_sample(hip_l, knee_l, hip_r, knee_r, piezo_l, piezo_r, 12.0, t / 3));
  }
  return out;
}

}  // namespace runbot::core::testing

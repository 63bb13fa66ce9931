// Walking speed from the boom's central-axis encoder (section 3.5): the robot runs on a
// circle of radius boom_length_m, so v = 2 pi L * (counts / counts_per_rev) / dt.
// Per tick: raw speed from the count difference, then a first-order filter with time
// constant boom.speed_tau_s (one count per tick is ~1.5 m/s at 4096 counts/rev, so the
// raw value is coarse; the filter gives the learner a usable mean). Integer ISR path.
#pragma once

#include <cstdint>

namespace runbot::drivers {

struct BoomSpeedConfig {
  std::int64_t um_per_s_per_count_q16 = 0;  // raw speed of one count in one tick, Q16 um/s
  std::int32_t alpha_q16 = 65536;           // filter gain per tick, Q16 (1.0 = no filter)
};

// Main loop (float allowed): boom.length_m, boom.counts_per_rev, boom.speed_tau_s and the
// control tick rate. alpha = 1 - exp(-dt/tau), approximated by dt / (tau + dt).
inline BoomSpeedConfig make_boom_speed_config(float boom_length_m, float counts_per_rev,
                                              float speed_tau_s, float tick_hz) {
  BoomSpeedConfig c;
  if (!(counts_per_rev > 0.0f) || !(tick_hz > 0.0f)) return c;
  const double two_pi = 6.283185307179586;
  const double per_count_um_s = two_pi * static_cast<double>(boom_length_m) * 1e6 /
                                static_cast<double>(counts_per_rev) * static_cast<double>(tick_hz);
  c.um_per_s_per_count_q16 = static_cast<std::int64_t>(per_count_um_s * 65536.0 + 0.5);
  const double dt = 1.0 / static_cast<double>(tick_hz);
  const double tau = speed_tau_s > 0.0f ? static_cast<double>(speed_tau_s) : 0.0;
  c.alpha_q16 = static_cast<std::int32_t>(dt / (tau + dt) * 65536.0 + 0.5);
  if (c.alpha_q16 < 1) c.alpha_q16 = 1;
  return c;
}

class BoomSpeed {
 public:
  void reset(std::int32_t count) {
    last_count_ = count;
    speed_um_s_q16_ = 0;
    started_ = true;
  }
  // One call per control tick with the extended encoder count. Returns mm/s.
  std::int32_t update(std::int32_t count, const BoomSpeedConfig& cfg) {
    if (!started_) reset(count);
    const auto delta = static_cast<std::int32_t>(static_cast<std::uint32_t>(count) -
                                                 static_cast<std::uint32_t>(last_count_));
    last_count_ = count;
    const std::int64_t raw = static_cast<std::int64_t>(delta) * cfg.um_per_s_per_count_q16;
    speed_um_s_q16_ += ((raw - speed_um_s_q16_) * cfg.alpha_q16) / 65536;
    return speed_mm_s();
  }
  std::int32_t speed_mm_s() const {
    return static_cast<std::int32_t>(speed_um_s_q16_ / (65536LL * 1000LL));
  }
  std::int64_t speed_um_s_q16() const { return speed_um_s_q16_; }

 private:
  std::int32_t last_count_ = 0;
  std::int64_t speed_um_s_q16_ = 0;
  bool started_ = false;
};

}  // namespace runbot::drivers

#include "gait/heel_strikes.hpp"

namespace runbot::gait {

std::vector<std::array<bool, 2>> debounced_contact(const sim::Trace& trace, double debounce_s) {
  const auto& ticks = trace.ticks;
  std::vector<std::array<bool, 2>> out(ticks.size());
  if (ticks.empty()) return out;
  for (int side = 0; side < 2; ++side) {
    const auto s = static_cast<std::size_t>(side);
    bool state = ticks[0].foot_contact[s];  // the initial posture is no landing
    out[0][s] = state;
    // A chatter episode starts at the first sample that differs from the accepted state and
    // lasts while the old value never holds for debounce_s again; an accepted change is dated
    // to the episode's start (the foot's first touch, not its last bounce).
    bool in_episode = false;
    std::size_t episode_start = 0;
    std::size_t run_start = 0;  // start of the current run of equal raw samples
    for (std::size_t i = 1; i < ticks.size(); ++i) {
      const bool raw = ticks[i].foot_contact[s];
      if (raw != ticks[i - 1].foot_contact[s]) run_start = i;
      const double run_s = ticks[i].t_s - ticks[run_start].t_s;
      if (raw == state) {
        if (in_episode && run_s >= debounce_s) in_episode = false;  // it was only a blip
      } else {
        if (!in_episode) {
          in_episode = true;
          episode_start = i;
        }
        if (run_s >= debounce_s) {
          state = raw;
          in_episode = false;
          for (std::size_t k = episode_start; k < i; ++k) out[k][s] = state;  // date it back
        }
      }
      out[i][s] = state;
    }
  }
  return out;
}

std::vector<HeelStrike> detect_heel_strikes(const sim::Trace& trace, const GaitSettings& settings) {
  std::vector<HeelStrike> strikes;
  const auto contact = debounced_contact(trace, settings.contact_debounce_s);
  for (std::size_t i = 1; i < contact.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      const auto s = static_cast<std::size_t>(side);
      if (!contact[i][s] || contact[i - 1][s]) continue;  // not a touchdown
      if (!strikes.empty() && strikes.back().side == side) continue;  // no alternation
      const double t = trace.ticks[i].t_s;
      if (!strikes.empty() && t - strikes.back().t_s < settings.min_step_period_s) continue;
      strikes.push_back({t, side, i});
    }
  }
  return strikes;
}

}  // namespace runbot::gait

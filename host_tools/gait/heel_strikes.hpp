// Heel strikes from a trace: debounced foot contact, counted only when the feet alternate
// (the landing foot's contact chatters; a second touchdown of the same foot is no step).
#pragma once

#include <array>
#include <vector>

#include "gait/gait_settings.hpp"
#include "sim/trace.hpp"

namespace runbot::gait {

struct HeelStrike {
  double t_s = 0.0;     // time of the first contact sample of the landing
  int side = 0;         // 0 left, 1 right
  std::size_t tick = 0; // index into trace.ticks
};

// Per-foot contact with the chatter removed: a change of the raw signal is accepted once it
// has held for `debounce_s`, and dated back to its first sample.
std::vector<std::array<bool, 2>> debounced_contact(const sim::Trace& trace, double debounce_s);

// Every heel strike of the trace in time order; sides alternate by construction.
std::vector<HeelStrike> detect_heel_strikes(const sim::Trace& trace, const GaitSettings& settings);

}  // namespace runbot::gait

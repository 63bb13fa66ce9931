// Replays every golden vector through the core and counts the ticks that differ. Used on
// the host (unit_core_golden) and on the target (target_core_golden). The controller lives
// in static storage: on the target it is too big for a comfortable stack frame.
#pragma once

#include "golden_vectors.hpp"

namespace runbot::golden {

struct ReplayReport {
  int scenarios = 0;
  int vectors = 0;
  int mismatches = 0;
  int first_bad_scenario = -1;
  int first_bad_tick = -1;
};

inline ReplayReport replay_all() {
  static core::ParamSet params;
  static core::Controller controller{core::compile_config(params)};
  ReplayReport r;
  for (const Scenario& s : kScenarios) {
    if (!scenario_params(s, params)) {
      ++r.mismatches;
      continue;
    }
    controller.set_armed(false);
    controller.configure(core::compile_config(params));
    controller.reset();
    for (int t = 0; t < s.vector_count; ++t) {
      const Vector& v = kVectors[s.first_vector + t];
      if (t == s.arm_at_tick) controller.set_armed(true);
      const core::TickOutput& o = controller.tick(v.in);
      if (tick_output_digest(o) != v.digest) {
        if (r.first_bad_scenario < 0) {
          r.first_bad_scenario = r.scenarios;
          r.first_bad_tick = t;
        }
        ++r.mismatches;
      }
      ++r.vectors;
    }
    ++r.scenarios;
  }
  return r;
}

}  // namespace runbot::golden

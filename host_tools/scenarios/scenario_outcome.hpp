// Judging a finished scenario run: did it do what the thesis experiment shows, with the
// numbers that decide it (so the CLI can print why and the tests can assert on it).
#pragma once

#include <string>
#include <vector>

#include "gait/gait_metrics.hpp"
#include "scenarios/scenarios.hpp"

namespace runbot::scenarios {

// Thresholds of the checks (named once; the tests and the CLI use these).
inline constexpr double kSpeedChangeMinGain = 0.15;   // after / before - 1, at least +15 %
inline constexpr double kSpeedChangeSettle_s = 1.5;   // skipped after the change
inline constexpr double kObstacleClearance_m = 0.20;  // hip this far past the block's end
inline constexpr int kSlopeMinSteps = 12;             // steps walked on the slope
inline constexpr double kPushReturnTolerance = 0.10;  // per-step speed within 10 % ...
inline constexpr int kPushReturnSteps = 4;            // ... for this many steps in a row
inline constexpr double kPushMaxReturn_s = 4.0;       // ... starting at most this long after

struct ScenarioOutcome {
  bool walked = false;        // no fall (or no fall before the end, stop_on_fall)
  bool as_expected = false;   // the scenario's check passed
  std::string summary;        // one line: what was measured against what was asked
  // Scenario-specific numbers (NaN when they do not apply).
  double speed_before_mps = 0.0;
  double speed_after_mps = 0.0;
  double speed_gain = 0.0;          // after / before - 1
  double hip_end_x_m = 0.0;
  double obstacle_margin_m = 0.0;   // hip end x - (block end + clearance)
  int landings_on_obstacle = 0;     // heel strikes with the landing sole on top of the block
  int steps_on_slope = 0;
  double push_return_s = -1.0;      // time from the push to the first step of the returned run
  double pre_push_step_speed_mps = 0.0;
  double max_push_deviation = 0.0;  // largest |step speed / pre-push - 1| after the push
};

// Mean hip speed over whole steps inside [t_begin, t_end] of the metrics' step list.
double mean_step_speed_mps(const gait::GaitMetrics& m, double t_begin_s, double t_end_s);

ScenarioOutcome judge_scenario(const Scenario& scenario, const sim::SimResult& result,
                               const gait::GaitMetrics& metrics);

// The gait settings a scenario is analysed with (its transient; leg length of its robot).
gait::GaitSettings gait_settings_for(const Scenario& scenario);

}  // namespace runbot::scenarios

// Named scenario presets (issue 4 item 6): each builds a complete SimConfig for one of the
// thesis's walking experiments and knows what outcome counts as "as expected", so that
// `runbot sim --scenario NAME` and the scenario tests judge a run the same way.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/simulation.hpp"

namespace runbot::scenarios {

enum class ScenarioId { flat, speed_change, obstacle, slope_down, slope_up, push };

struct ScenarioInfo {
  ScenarioId id;
  const char* name;          // as on the command line
  const char* thesis;        // the experiment it reproduces
  const char* expectation;   // what the check asserts, in words
};

const std::vector<ScenarioInfo>& all_scenarios();
std::optional<ScenarioId> find_scenario(std::string_view name);
const ScenarioInfo& scenario_info(ScenarioId id);
// "flat|speed-change|..." for usage messages.
std::string scenario_names();

// Figure windows and markers a scenario wants drawn (the stick diagram would be metres long).
struct FigureHints {
  double stick_t_begin_s = 0.0;
  double stick_t_end_s = 0.0;     // <= begin: the CLI picks the last few seconds
  double stick_interval_s = 0.067;
  std::vector<double> marks_s;    // e.g. the parameter change, the push
  std::string mark_label;
};

struct Scenario {
  ScenarioId id = ScenarioId::flat;
  sim::SimConfig config;
  // Analysis settings: steady gait before/after events are measured in these windows.
  double transient_s = 2.0;
  double event_t_s = -1.0;        // speed change / push time (< 0: none)
  double obstacle_end_x_m = -1.0; // x the hip must pass (obstacle)
  FigureHints figures;
};

// The preset, built on sim::default_config(robot). `duration_s` > 0 overrides the preset's
// duration (event times stay where they are).
Scenario make_scenario(ScenarioId id, sim::Robot robot, double duration_s = 0.0);

}  // namespace runbot::scenarios

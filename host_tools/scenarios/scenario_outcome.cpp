#include "scenarios/scenario_outcome.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace runbot::scenarios {

namespace {

// A robot that stays upright but shuffles on the spot is not walking.
constexpr double kMinWalkingSpeed_mps = 0.10;

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

// Speed over two consecutive steps (one gait cycle): a left and a right step may differ, the
// cycle is what returns to the limit cycle.
std::vector<std::pair<double, double>> stride_speeds(const gait::GaitMetrics& m) {
  std::vector<std::pair<double, double>> out;  // (t_begin of the stride, speed)
  for (std::size_t k = 1; k < m.step_list.size(); ++k) {
    const auto& a = m.step_list[k - 1];
    const auto& b = m.step_list[k];
    const double d = a.hip_speed_mps * a.period_s + b.hip_speed_mps * b.period_s;
    out.push_back({a.t_begin_s, d / (a.period_s + b.period_s)});
  }
  return out;
}

}  // namespace

double mean_step_speed_mps(const gait::GaitMetrics& m, double t_begin_s, double t_end_s) {
  double dist = 0.0, time = 0.0;
  for (const auto& s : m.step_list) {
    if (s.t_begin_s < t_begin_s || s.t_end_s > t_end_s) continue;
    dist += s.hip_speed_mps * s.period_s;
    time += s.period_s;
  }
  return time > 0.0 ? dist / time : 0.0;
}

gait::GaitSettings gait_settings_for(const Scenario& scenario) {
  gait::GaitSettings g;
  g.transient_s = scenario.transient_s;
  g.leg_length_m = sim::leg_length_m(scenario.config.plant);
  g.gravity_mps2 = scenario.config.plant.gravity_mps2;
  return g;
}

ScenarioOutcome judge_scenario(const Scenario& sc, const sim::SimResult& result,
                               const gait::GaitMetrics& m) {
  ScenarioOutcome o;
  o.walked = !result.fell;
  if (!result.trace.ticks.empty()) o.hip_end_x_m = result.trace.ticks.back().hip.x_m;
  const double end_s = result.sim_seconds;
  const std::string fall =
      result.fell ? fmt("fell at t = %.2f s", result.fall_time_s) + " (" + result.fall_reason + ")"
                  : std::string();

  // A run too short to hold the scenario's event cannot show its outcome.
  const double needed_s = sc.id == ScenarioId::speed_change ? sc.event_t_s + kSpeedChangeSettle_s + 1.0
                          : sc.id == ScenarioId::push       ? sc.event_t_s + 2.0
                                                            : 0.0;
  if (needed_s > 0.0 && sc.config.duration_s < needed_s) {
    o.summary = fmt("the run (%.1f s) is too short for this scenario: it needs at least %.1f s", sc.config.duration_s,
                    needed_s);
    if (!o.walked) o.summary = fall + "; " + o.summary;
    return o;
  }
  switch (sc.id) {
    case ScenarioId::flat: {
      o.as_expected = o.walked && m.speed_mps >= kMinWalkingSpeed_mps;
      o.summary = o.walked ? fmt("walked %.1f s on flat ground at %.3f m/s", end_s, m.speed_mps)
                           : fall;
      break;
    }
    case ScenarioId::speed_change: {
      o.speed_before_mps = mean_step_speed_mps(m, sc.transient_s, sc.event_t_s);
      o.speed_after_mps = mean_step_speed_mps(m, sc.event_t_s + kSpeedChangeSettle_s, end_s);
      o.speed_gain = o.speed_before_mps > 0.0 ? o.speed_after_mps / o.speed_before_mps - 1.0 : 0.0;
      o.as_expected = o.walked && o.speed_before_mps > 0.0 && o.speed_gain >= kSpeedChangeMinGain;
      o.summary = fmt("speed %.3f m/s before the change, %.3f m/s after (%+.0f %%", o.speed_before_mps,
                      o.speed_after_mps, 100.0 * o.speed_gain) +
                  fmt(", at least %+.0f %% asked)", 100.0 * kSpeedChangeMinGain);
      if (!o.walked) o.summary = fall + "; " + o.summary;
      break;
    }
    case ScenarioId::obstacle: {
      const auto& t = sc.config.terrain;
      const double need = t.obstacle_x_m + t.obstacle_length_m + kObstacleClearance_m;
      o.obstacle_margin_m = o.hip_end_x_m - need;
      // Landings on the block: the landing sole within its length and at its height (half the
      // height is enough: the soles sink a fraction of a millimetre into the compliant ground).
      gait::GaitSettings g = gait_settings_for(sc);
      g.transient_s = 0.0;
      for (const auto& h : gait::detect_heel_strikes(result.trace, g)) {
        const auto& sole = result.trace.ticks[h.tick].sole[static_cast<std::size_t>(h.side)];
        const double base = sole.x_m * std::tan(t.slope_rad);
        if (sole.x_m >= t.obstacle_x_m && sole.x_m <= t.obstacle_x_m + t.obstacle_length_m &&
            sole.y_m - base > 0.5 * t.obstacle_height_m)
          ++o.landings_on_obstacle;
      }
      o.as_expected = o.walked && o.obstacle_margin_m >= 0.0 && o.landings_on_obstacle >= 1;
      o.summary = fmt("%.0f landing(s) on the %.0f mm block; hip at x = %.2f m at the end", static_cast<double>(o.landings_on_obstacle),
                      t.obstacle_height_m * 1000.0, o.hip_end_x_m) +
                  fmt(", the block ends at x = %.2f m (%.2f m past it asked)", t.obstacle_x_m + t.obstacle_length_m, kObstacleClearance_m);
      if (!o.walked) o.summary = fall + "; " + o.summary;
      break;
    }
    case ScenarioId::slope_down:
    case ScenarioId::slope_up: {
      o.steps_on_slope = m.steps;
      const double deg = sc.config.terrain.slope_rad * 180.0 / 3.14159265358979323846;
      o.as_expected = o.walked && o.steps_on_slope >= kSlopeMinSteps && m.speed_mps >= kMinWalkingSpeed_mps;
      o.summary = fmt("%.0f steps on the %+.2f deg slope at %.3f m/s", static_cast<double>(o.steps_on_slope), deg, m.speed_mps) +
                  fmt(" (at least %.0f steps asked)", kSlopeMinSteps);
      if (!o.walked) o.summary = fall + "; " + o.summary;
      break;
    }
    case ScenarioId::push: {
      const auto strides = stride_speeds(m);
      double sum = 0.0;
      int n = 0;
      for (const auto& [t, v] : strides)
        if (t >= sc.event_t_s - 2.0 && t < sc.event_t_s - 0.7) {  // whole cycles before the push
          sum += v;
          ++n;
        }
      o.pre_push_step_speed_mps = n > 0 ? sum / n : 0.0;
      std::vector<std::pair<double, double>> after;
      for (const auto& s : strides)
        if (s.first >= sc.event_t_s - 0.7) after.push_back(s);  // strides the push touches
      const double ref = o.pre_push_step_speed_mps;
      for (std::size_t k = 0; ref > 0.0 && k < after.size(); ++k)
        o.max_push_deviation = std::max(o.max_push_deviation, std::fabs(after[k].second / ref - 1.0));
      for (std::size_t k = 0; ref > 0.0 && k + kPushReturnSteps <= after.size(); ++k) {
        bool all_in = true;
        for (std::size_t j = k; j < k + kPushReturnSteps; ++j)
          all_in = all_in && std::fabs(after[j].second / ref - 1.0) <= kPushReturnTolerance;
        if (all_in) {
          o.push_return_s = std::max(0.0, after[k].first - sc.event_t_s);
          break;
        }
      }
      o.as_expected = o.walked && o.push_return_s >= 0.0 && o.push_return_s <= kPushMaxReturn_s;
      o.summary = fmt("cycle speed %.3f m/s before the push, largest deviation after %.0f %%, ", ref,
                      100.0 * o.max_push_deviation) +
                  (o.push_return_s >= 0.0
                       ? fmt("back within %.0f %% %.2f s after the push", 100.0 * kPushReturnTolerance,
                             o.push_return_s)
                       : fmt("never back within %.0f %%", 100.0 * kPushReturnTolerance));
      if (!o.walked) o.summary = fall + "; " + o.summary;
      break;
    }
  }
  return o;
}

}  // namespace runbot::scenarios

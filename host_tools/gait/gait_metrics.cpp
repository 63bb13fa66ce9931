#include "gait/gait_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace runbot::gait {

double froude_number(double speed_mps, double leg_length_m, double gravity_mps2) {
  if (!(leg_length_m > 0.0) || !(gravity_mps2 > 0.0)) return 0.0;
  return speed_mps * speed_mps / (gravity_mps2 * leg_length_m);  // eq. 3.7
}

namespace {

// Duration a record stands for: half the gap to each neighbour (works for decimated traces).
double tick_weight_s(const std::vector<sim::TickRecord>& ticks, std::size_t i) {
  const double before = i > 0 ? ticks[i].t_s - ticks[i - 1].t_s : 0.0;
  const double after = i + 1 < ticks.size() ? ticks[i + 1].t_s - ticks[i].t_s : 0.0;
  if (i == 0) return after;
  if (i + 1 == ticks.size()) return before;
  return 0.5 * (before + after);
}

constexpr double kMinWindowWithoutSteps_s = 1.0;

}  // namespace

GaitMetrics analyse_gait(const sim::Trace& trace, const GaitSettings& settings) {
  GaitMetrics m;
  for (const sim::Event& e : trace.events) {
    if (e.kind == sim::EventKind::fall) {
      m.fell = true;
      m.fall_time_s = e.t_s;
      m.fall_reason = e.why ? e.why : "fell";
      break;
    }
  }
  const auto& ticks = trace.ticks;
  if (ticks.empty()) return m;

  double from = std::max(settings.transient_s, ticks.front().t_s);
  double to = ticks.back().t_s;
  if (settings.end_s > settings.transient_s) to = std::min(to, settings.end_s);
  if (m.fell) to = std::min(to, m.fall_time_s);
  if (from > to) from = to;  // a run shorter than the transient: nothing to average
  m.analysed_from_s = from;
  m.analysed_to_s = to;

  // Index window.
  std::size_t i0 = 0;
  while (i0 < ticks.size() && ticks[i0].t_s < from) ++i0;
  std::size_t i1 = i0;  // one past the last
  while (i1 < ticks.size() && ticks[i1].t_s <= to) ++i1;

  // Passive fraction and double support (raw contact: chatter is short and both-down is what
  // the robot physically does).
  double window_s = 0.0, passive_s = 0.0, double_s = 0.0;
  for (std::size_t i = i0; i < i1; ++i) {
    const double w = tick_weight_s(ticks, i);
    window_s += w;
    const auto& v = ticks[i].joint_voltage_v;
    const bool passive = std::all_of(v.begin(), v.end(), [&](double x) {
      return std::fabs(x) < settings.passive_threshold_v;
    });
    if (passive) passive_s += w;
    if (ticks[i].foot_contact[0] && ticks[i].foot_contact[1]) double_s += w;
  }
  if (window_s > 0.0) m.passive_fraction = passive_s / window_s;

  // Steps between heel strikes inside the window.
  std::vector<HeelStrike> strikes;
  for (const HeelStrike& h : detect_heel_strikes(trace, settings))
    if (h.t_s >= from && h.t_s <= to) strikes.push_back(h);
  for (std::size_t k = 1; k < strikes.size(); ++k) {
    const HeelStrike& a = strikes[k - 1];
    const HeelStrike& b = strikes[k];
    StepRecord s;
    s.t_begin_s = a.t_s;
    s.t_end_s = b.t_s;
    s.landing_side = b.side;
    s.period_s = b.t_s - a.t_s;
    const auto bs = static_cast<std::size_t>(b.side);
    const auto as = static_cast<std::size_t>(a.side);
    s.length_m = ticks[b.tick].sole[bs].x_m - ticks[a.tick].sole[as].x_m;
    s.hip_speed_mps = (ticks[b.tick].hip.x_m - ticks[a.tick].hip.x_m) / s.period_s;
    m.step_list.push_back(s);
  }
  m.steps = static_cast<int>(m.step_list.size());
  if (m.steps > 0) {
    const HeelStrike& first = strikes.front();
    const HeelStrike& last = strikes.back();
    const double dt = last.t_s - first.t_s;
    m.speed_mps = (ticks[last.tick].hip.x_m - ticks[first.tick].hip.x_m) / dt;
    m.step_period_s = dt / m.steps;
    double len = 0.0;
    for (const StepRecord& s : m.step_list) len += s.length_m;
    m.step_length_m = len / m.steps;
    // Double support over whole steps only, shared out per step.
    double both_s = 0.0;
    for (std::size_t i = first.tick; i <= last.tick && i < ticks.size(); ++i)
      if (ticks[i].foot_contact[0] && ticks[i].foot_contact[1]) both_s += tick_weight_s(ticks, i);
    m.double_support_s = both_s / m.steps;
  } else if (i1 > i0 + 1 && ticks[i1 - 1].t_s - ticks[i0].t_s >= kMinWindowWithoutSteps_s) {
    // No whole step (e.g. contact never detected): the hip's mean speed over the window, but
    // only over a long window; a few hundred ms of a fall are no gait speed.
    m.speed_mps = (ticks[i1 - 1].hip.x_m - ticks[i0].hip.x_m) / (ticks[i1 - 1].t_s - ticks[i0].t_s);
    m.double_support_s = double_s;  // no step to share it out over
  }
  m.speed_leg_lengths_per_s = m.speed_mps / settings.leg_length_m;
  m.froude = froude_number(m.speed_mps, settings.leg_length_m, settings.gravity_mps2);
  return m;
}

}  // namespace runbot::gait

#include "drivers/synthetic_gait.hpp"

namespace runbot::drivers {

namespace {

// Triangle in [-amplitude, +amplitude] over one cycle, starting at -amplitude.
std::int32_t triangle(std::uint32_t phase, std::int32_t amplitude) {
  const std::uint32_t half = SyntheticGait::kCycleTicks / 2;
  const std::uint32_t p = phase % SyntheticGait::kCycleTicks;
  const std::int32_t up = static_cast<std::int32_t>(p < half ? p : SyntheticGait::kCycleTicks - p);
  return -amplitude + (2 * amplitude * up) / static_cast<std::int32_t>(half);
}

struct Leg {
  std::uint16_t hip, knee, piezo;
};

Leg leg_at(std::uint32_t phase) {
  const std::uint32_t half = SyntheticGait::kCycleTicks / 2;
  const std::uint32_t p = phase % SyntheticGait::kCycleTicks;
  Leg l{};
  l.hip = static_cast<std::uint16_t>(SyntheticGait::kMidCounts + triangle(p, SyntheticGait::kHipSwingCounts));
  const bool stance = p < half;
  std::int32_t flex = 0;
  if (!stance) {
    const std::uint32_t s = p - half;  // 0..half: flex up then back (a triangle bump)
    const std::uint32_t up = s < half / 2 ? s : half - s;
    flex = (SyntheticGait::kKneeFlexCounts * static_cast<std::int32_t>(up)) / static_cast<std::int32_t>(half / 2);
  }
  l.knee = static_cast<std::uint16_t>(SyntheticGait::kMidCounts + flex);
  l.piezo = stance ? SyntheticGait::kPiezoStanceCounts : SyntheticGait::kPiezoSwingCounts;
  return l;
}

}  // namespace

AnalogSnapshot SyntheticGait::at(std::uint32_t tick) {
  const Leg left = leg_at(tick);
  const Leg right = leg_at(tick + kCycleTicks / 2);
  AnalogSnapshot s{};
  s.joint_adc[0] = left.hip;
  s.joint_adc[1] = left.knee;
  s.joint_adc[2] = right.hip;
  s.joint_adc[3] = right.knee;
  s.piezo_adc[0] = left.piezo;
  s.piezo_adc[1] = right.piezo;
  s.supply_adc = kSupplyCounts;
  s.sequence = tick + 1u;
  return s;
}

bool SyntheticGait::snapshot(AnalogSnapshot& out) {
  out = at(tick_);
  ++tick_;
  return true;
}

}  // namespace runbot::drivers

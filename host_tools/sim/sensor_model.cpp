#include "sim/sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace runbot::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

using core::ParamId;

double param(const core::ParamSet& p, ParamId id) { return static_cast<double>(p.get(id)); }

std::uint16_t to_counts(double counts) {
  const double c = std::clamp(std::round(counts), 0.0, 4095.0);
  return static_cast<std::uint16_t>(c);
}

struct JointCal {
  ParamId offset, gain, reversed;
};
constexpr JointCal kJointCal[4] = {
    {ParamId::cal_hip_left_offset_deg, ParamId::cal_hip_left_gain_deg_per_count, ParamId::cal_hip_left_reversed},
    {ParamId::cal_knee_left_offset_deg, ParamId::cal_knee_left_gain_deg_per_count, ParamId::cal_knee_left_reversed},
    {ParamId::cal_hip_right_offset_deg, ParamId::cal_hip_right_gain_deg_per_count, ParamId::cal_hip_right_reversed},
    {ParamId::cal_knee_right_offset_deg, ParamId::cal_knee_right_gain_deg_per_count, ParamId::cal_knee_right_reversed},
};
constexpr ParamId kPiezoOffset[2] = {ParamId::cal_piezo_left_offset_v, ParamId::cal_piezo_right_offset_v};
constexpr ParamId kPiezoGain[2] = {ParamId::cal_piezo_left_gain_v_per_count, ParamId::cal_piezo_right_gain_v_per_count};

}  // namespace

double NoiseSource::uniform() {
  state_ += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double NoiseSource::gaussian() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform()));
  const double a = 2.0 * kPi * uniform();
  spare_ = r * std::sin(a);
  have_spare_ = true;
  return r * std::cos(a);
}

std::array<double, 4> thesis_joint_angles_deg(const PlantState& s) {
  std::array<double, 4> a{};
  for (int j = 0; j < 4; ++j)
    a[static_cast<std::size_t>(j)] = (j % 2 == 0 ? 90.0 : 180.0) +
                                     s.q[static_cast<std::size_t>(joint_dof(j))] * 180.0 / kPi;
  return a;
}

SensorReading read_sensors(const PlantParams& plant, const core::ParamSet& params,
                           const SensorTruth& truth, NoiseSource* noise) {
  SensorReading r;
  for (std::size_t j = 0; j < 4; ++j) {
    const JointCal& cal = kJointCal[j];
    // inverse of angle = offset + gain * c (c = counts, or 4095 - counts when reversed)
    double c = (truth.joint_angle_deg[j] - param(params, cal.offset)) / param(params, cal.gain);
    if (param(params, cal.reversed) != 0.0) c = 4095.0 - c;
    c += plant.pot_offset_counts;
    if (noise) c += plant.pot_noise_counts * noise->gaussian();
    r.sample.joint_adc[j] = to_counts(c);
  }
  for (std::size_t f = 0; f < 2; ++f) {
    double v = std::min(plant.piezo_v_per_n * truth.foot_normal_force_n[f], plant.piezo_max_v);
    if (noise) v += plant.piezo_noise_v * noise->gaussian();
    v = std::clamp(v, 0.0, plant.piezo_max_v);
    r.piezo_v[f] = v;
    r.sample.piezo_adc[f] = to_counts((v - param(params, kPiezoOffset[f])) / param(params, kPiezoGain[f]));
  }
  r.sample.supply_adc = to_counts(plant.supply_v / param(params, ParamId::cal_supply_gain_v_per_count));
  // boom encoder: the hip's path length along the walking direction, as counts of the
  // boom's central axis (wraps like the hardware counter)
  const double revs = truth.hip_x_m / (2.0 * kPi * plant.boom_radius_m);
  const double counts = std::floor(revs * plant.encoder_counts_per_rev);
  const auto wide = static_cast<std::int64_t>(counts);
  r.sample.boom_encoder_count = static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(wide)));
  return r;
}

}  // namespace runbot::sim

// The board's view of the simulated robot: what the ADC and the boom encoder would read.
// Angles go through the INVERSE of the controller's calibration (the cal.* parameters, the
// core's defaults unless a test changes them), then a potentiometer calibration error,
// noise and 12-bit quantisation; the piezos turn the foot's normal force into the
// conditioning amplifier's output voltage (saturating), then into counts.
#pragma once

#include <array>
#include <cstdint>

#include "core/board_io.hpp"
#include "core/parameters.hpp"
#include "sim/plant_params.hpp"
#include "sim/plant_state.hpp"

namespace runbot::sim {

// Deterministic noise source (splitmix64 + Box-Muller); one per simulation, no globals.
class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed) : state_(seed) {}
  double uniform();   // (0, 1)
  double gaussian();  // mean 0, sigma 1
 private:
  std::uint64_t state_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

struct SensorTruth {
  std::array<double, 4> joint_angle_deg{};  // thesis convention
  std::array<double, 2> foot_normal_force_n{};
  double hip_x_m = 0.0;                      // distance walked (boom arc length)
};

struct SensorReading {
  core::SensorSample sample{};
  std::array<double, 2> piezo_v{};  // conditioning output before the ADC
};

// noise == nullptr: no noise (but still the calibration offset and quantisation).
SensorReading read_sensors(const PlantParams& plant, const core::ParamSet& params,
                           const SensorTruth& truth, NoiseSource* noise);

// Thesis joint angles (deg) of a plant state.
std::array<double, 4> thesis_joint_angles_deg(const PlantState& s);

}  // namespace runbot::sim

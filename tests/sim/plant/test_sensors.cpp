// The sensor model is the inverse of the core's calibration: what the firmware's own
// Controller reads back from the simulated ADC counts is the true angle (plus the modelled
// calibration error, within one count), the piezo volts, the supply, and the boom speed.
#include <cmath>

#include "check.hpp"
#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "sim/sensor_model.hpp"

using namespace runbot;
using namespace runbot::sim;

namespace {
constexpr double kDegPerCount = 270.0 / 4095.0;  // the core's default gain
}

TEST_CASE("the core reads back the true joint angles through the simulated potentiometers") {
  PlantParams p = plant_defaults(Robot::runbot);
  core::ParamSet params;
  SensorTruth truth;
  truth.joint_angle_deg = {115.0, 172.5, 83.25, 180.0};
  truth.foot_normal_force_n = {0.5, 0.0};
  const SensorReading r = read_sensors(p, params, truth, nullptr);
  core::Controller controller(core::compile_config(params));
  const core::TickOutput& o = controller.tick(r.sample);
  for (int j = 0; j < 4; ++j) {
    const double expected = truth.joint_angle_deg[static_cast<std::size_t>(j)] + p.pot_offset_counts * kDegPerCount;
    CHECK_NEAR(core::angle_deg(o, j), expected, 0.6 * kDegPerCount);  // rounding to a count
  }
  CHECK_NEAR(core::q_to_double(o.piezo_v[0]), 0.5 * p.piezo_v_per_n, 3.3 / 4095.0);
  CHECK_NEAR(core::q_to_double(o.piezo_v[1]), 0.0, 3.3 / 4095.0);
  CHECK_NEAR(core::q_to_double(o.supply_v), p.supply_v, 0.01);
}

TEST_CASE("a reversed potentiometer in the calibration is simulated reversed too") {
  PlantParams p = plant_defaults(Robot::runbot);
  p.pot_offset_counts = 0.0;
  core::ParamSet params;
  REQUIRE(params.set(core::ParamId::cal_hip_left_reversed, 1.0f, false) == core::SetStatus::ok);
  REQUIRE(params.set(core::ParamId::cal_hip_left_offset_deg, -20.0f, false) == core::SetStatus::ok);
  SensorTruth truth;
  truth.joint_angle_deg = {100.0, 180.0, 90.0, 180.0};
  const SensorReading r = read_sensors(p, params, truth, nullptr);
  core::Controller controller(core::compile_config(params));
  CHECK_NEAR(core::angle_deg(controller.tick(r.sample), 0), 100.0, 0.6 * kDegPerCount);
}

TEST_CASE("piezo saturates, counts clip, noise has the modelled spread") {
  const PlantParams p = plant_defaults(Robot::runbot);
  core::ParamSet params;
  SensorTruth truth;
  truth.foot_normal_force_n = {100.0, 1.0};
  SensorReading r = read_sensors(p, params, truth, nullptr);
  CHECK_NEAR(r.piezo_v[0], p.piezo_max_v, 1e-12);
  // saturated, the reading stays below the core's stuck-at-top-rail band
  CHECK_LT(r.sample.piezo_adc[0], 4095 - static_cast<int>(params.get(core::ParamId::cal_rail_margin_counts)));
  PlantParams five_volt = p;
  five_volt.piezo_max_v = 5.0;  // a 5 V amplifier on the 3.3 V ADC clips at the rail
  CHECK_EQ(read_sensors(five_volt, params, truth, nullptr).sample.piezo_adc[0], 4095);
  // potentiometer noise: sigma 1 count around the noiseless reading
  NoiseSource noise(42);
  truth.joint_angle_deg = {100.0, 150.0, 90.0, 180.0};
  const SensorReading clean = read_sensors(p, params, truth, nullptr);
  double sum = 0.0, sum2 = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    r = read_sensors(p, params, truth, &noise);
    const double d = static_cast<double>(r.sample.joint_adc[1]) - static_cast<double>(clean.sample.joint_adc[1]);
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK_NEAR(mean, 0.0, 0.1);
  CHECK_NEAR(sd, std::sqrt(p.pot_noise_counts * p.pot_noise_counts + 1.0 / 12.0), 0.1);
}

TEST_CASE("the boom encoder counts the hip's path: the core's boom speed follows it") {
  const PlantParams p = plant_defaults(Robot::runbot);
  core::ParamSet params;
  core::Controller controller(core::compile_config(params));
  SensorTruth truth;
  const double speed = 0.5;
  double boom = 0.0;
  for (int tick = 0; tick < 3000; ++tick) {  // 3 s at 1 kHz, 30 filter time constants
    truth.hip_x_m = speed * tick * 1e-3;
    boom = core::q_to_double(controller.tick(read_sensors(p, params, truth, nullptr).sample).boom_speed_mps);
  }
  CHECK_NEAR(boom, speed, 0.02);
}

// Calibration (counts -> degrees / volts, default mapping documented in parameter_table.hpp)
// and sensor-fault detection with its effect on the outputs.
#include <cmath>

#include "check.hpp"
#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "test_support_core.hpp"

using namespace runbot::core;

namespace {
SensorSample at_counts(std::uint16_t c) {
  SensorSample s = testing::make_sample(100, 150, 100, 150, 3.0, 0.1);
  for (auto& a : s.joint_adc) a = c;
  return s;
}
}  // namespace

TEST_CASE("default calibration: counts * 270/4095 deg, piezo 3.3/4095 V, supply x11") {
  Controller c(compile_config(ParamSet{}));
  for (int counts = 9; counts <= 4086; counts += 37) {
    const TickOutput& o = c.tick(at_counts(static_cast<std::uint16_t>(counts)));
    for (int j = 0; j < kJointCount; ++j) CHECK_NEAR(angle_deg(o, j), counts * 270.0 / 4095.0, 3e-4);
    CHECK_EQ(o.fault_bits & kFaultPotRailAny, 0u);
  }
  SensorSample s = at_counts(2000);
  s.piezo_adc[0] = 2482;
  s.piezo_adc[1] = 4000;
  s.supply_adc = 1489;
  const TickOutput& o = c.tick(s);
  CHECK_NEAR(q_to_double(o.piezo_v[0]), 2482 * 3.3 / 4095.0, 1e-4);
  CHECK_NEAR(q_to_double(o.piezo_v[1]), 4000 * 3.3 / 4095.0, 1e-4);
  CHECK_NEAR(q_to_double(o.supply_v), 1489 * 3.3 * 11.0 / 4095.0, 1e-3);
  // the test helpers (and the simulator) invert exactly this mapping
  CHECK_EQ(testing::angle_to_counts(110.0), 1668);
  CHECK_NEAR(1668 * 270.0 / 4095.0, 110.0, 0.5 * 270.0 / 4095.0);
}

TEST_CASE("calibration offset, gain and direction per joint") {
  ParamSet p;
  REQUIRE(p.set("cal.knee_left.reversed", 1.0f, false) == SetStatus::ok);
  REQUIRE(p.set("cal.hip_right.offset_deg", -30.0f, false) == SetStatus::ok);
  REQUIRE(p.set("cal.knee_right.gain_deg_per_count", 0.05f, false) == SetStatus::ok);
  REQUIRE(p.set("cal.knee_right.offset_deg", 60.0f, false) == SetStatus::ok);
  Controller c(compile_config(p));
  const TickOutput& o = c.tick(at_counts(1000));
  CHECK_NEAR(angle_deg(o, 0), 1000 * 270.0 / 4095.0, 3e-4);
  CHECK_NEAR(angle_deg(o, 1), (4095 - 1000) * 270.0 / 4095.0, 3e-4);
  CHECK_NEAR(angle_deg(o, 2), -30.0 + 1000 * 270.0 / 4095.0, 3e-4);
  CHECK_NEAR(angle_deg(o, 3), 60.0 + 1000 * 0.05, 3e-4);
}

TEST_CASE("potentiometer at a rail: fault bit, angle held, every output zero; recovers") {
  Controller c(compile_config(ParamSet{}));
  c.set_armed(true);
  const SensorSample good = testing::make_sample(100, 150, 100, 150, 3.0, 0.1);
  for (int i = 0; i < 50; ++i) c.tick(good);
  const double held = angle_deg(c.last(), 1);
  CHECK_NE(c.last().joint_voltage_mv[0], 0);
  for (std::uint16_t bad : {std::uint16_t{0}, std::uint16_t{8}, std::uint16_t{4087}, std::uint16_t{4095}}) {
    SensorSample s = good;
    s.joint_adc[1] = bad;
    const TickOutput& o = c.tick(s);
    CHECK_EQ(o.fault_bits & kFaultPotRailAny, kFaultPotRailKneeLeft);
    CHECK_NEAR(angle_deg(o, 1), held, 1e-9);
    for (int j = 0; j < kJointCount; ++j) CHECK_EQ(o.joint_voltage_mv[j], 0);
    CHECK_NE(o.joint_voltage_request_mv[0], 0);  // the network still runs
  }
  for (std::uint16_t ok : {std::uint16_t{9}, std::uint16_t{4086}}) {
    SensorSample s = good;
    s.joint_adc[3] = ok;
    CHECK_EQ(c.tick(s).fault_bits & kFaultPotRailAny, 0u);
  }
  CHECK_NE(c.tick(good).joint_voltage_mv[0], 0);
  CHECK(fault_bit_name(kFaultPotRailKneeLeft) != nullptr);
}

TEST_CASE("disarmed: the network runs, the commanded voltages are zero") {
  Controller c(compile_config(ParamSet{}));
  const SensorSample s = testing::make_sample(100, 150, 100, 150, 3.0, 0.1);
  for (int i = 0; i < 50; ++i) c.tick(s);
  for (int j = 0; j < kJointCount; ++j) {
    CHECK_EQ(c.last().joint_voltage_mv[j], 0);
    CHECK_NE(c.last().joint_voltage_request_mv[j], 0);
  }
  c.set_armed(true);
  CHECK_NE(c.tick(s).joint_voltage_mv[0], 0);
}

TEST_CASE("piezo stuck at the top rail for safety.piezo_stuck_ticks ticks is a fault") {
  ParamSet p;
  REQUIRE(p.set("safety.piezo_stuck_ticks", 20.0f, false) == SetStatus::ok);
  Controller c(compile_config(p));
  c.set_armed(true);
  SensorSample s = testing::make_sample(100, 150, 100, 150, 3.0, 0.1);
  s.piezo_adc[1] = 4095;
  for (int i = 1; i < 20; ++i) CHECK_EQ(c.tick(s).fault_bits & kFaultPiezoStuckRight, 0u);
  CHECK_EQ(c.tick(s).fault_bits & kFaultPiezoStuckRight, kFaultPiezoStuckRight);
  CHECK_EQ(c.last().joint_voltage_mv[0], 0);
  s.piezo_adc[1] = 100;
  CHECK_EQ(c.tick(s).fault_bits, 0u);
}

TEST_CASE("supply undervoltage zeroes the outputs; limit 0 disables the check") {
  ParamSet p;
  Controller c(compile_config(p));
  c.set_armed(true);
  const SensorSample low = testing::make_sample(100, 150, 100, 150, 3.0, 0.1, 5.9);
  const SensorSample ok = testing::make_sample(100, 150, 100, 150, 3.0, 0.1, 6.2);
  CHECK_EQ(c.tick(low).fault_bits, static_cast<std::uint32_t>(kFaultSupplyLow));
  CHECK_EQ(c.last().joint_voltage_mv[0], 0);
  CHECK_EQ(c.tick(ok).fault_bits, 0u);
  REQUIRE(p.set("safety.supply_undervoltage_v", 0.0f, true) == SetStatus::ok);
  c.configure(compile_config(p));
  CHECK_EQ(c.tick(low).fault_bits, 0u);
}

TEST_CASE("boom speed from encoder counts, across the int32 wrap") {
  Controller c(compile_config(ParamSet{}));
  SensorSample s = testing::make_sample(100, 150, 100, 150, 0.1, 0.1);
  std::int32_t count = INT32_MAX - 2000;
  for (int i = 0; i < 2000; ++i) {
    s.boom_encoder_count = count;
    c.tick(s);
    count = static_cast<std::int32_t>(static_cast<std::uint32_t>(count) + 4u);  // wraps
  }
  // 4 counts/ms, 4096 counts/rev, 1 m radius: 4 * 2 pi / 4096 * 1000 = 6.136 m/s
  CHECK_NEAR(q_to_double(c.last().boom_speed_mps), 4.0 * 6.283185307 / 4096.0 * 1000.0, 2e-3);
}

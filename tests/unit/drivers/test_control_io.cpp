// ControlIo over fakes: sensors in, bridges on only while armed and fault-free, stale
// snapshots counted.
#include "check.hpp"
#include "drivers/control_io.hpp"
#include "drivers/fake/fake_actuators.hpp"
#include "drivers/fake/fake_sensors.hpp"

using namespace runbot;
using namespace runbot::drivers;

TEST_CASE("control io: bridges follow arm and faults; off means all_off, not a 0 V brake") {
  fake::FakeAnalogInputs analog;
  fake::FakeQuadEncoder enc;
  fake::FakeHBridges bridges;
  ControlIo io(analog, enc, bridges);
  const DriverConfig cfg = make_driver_config(core::ParamSet{});
  core::TickOutput out{};
  out.supply_v = 12 << 16;
  out.joint_voltage_mv[2] = 3000;
  io.write(out, cfg);  // disarmed
  CHECK(!bridges.enabled());
  out.armed = true;
  io.write(out, cfg);
  CHECK(bridges.enabled());
  CHECK_EQ(bridges.last(2).duty_q15, 8192);
  out.fault_bits = core::kFaultPotRailHipLeft;
  io.write(out, cfg);
  CHECK(!bridges.enabled());
  CHECK_EQ(bridges.all_off_calls(), 1u);
  CHECK_EQ(io.switch_offs(), 1u);
  out.fault_bits = core::kFaultPriorityRules;  // a flag that does not zero outputs
  io.write(out, cfg);
  CHECK(bridges.enabled());
}

TEST_CASE("control io: sensor sample filled, failures and stale snapshots counted") {
  fake::FakeAnalogInputs analog;
  fake::FakeQuadEncoder enc;
  fake::FakeHBridges bridges;
  ControlIo io(analog, enc, bridges);
  analog.value().joint_adc[0] = 2000;
  enc.move(-5);
  core::SensorSample s{};
  CHECK(io.read(s));
  CHECK_EQ(s.joint_adc[0], 2000);
  CHECK_EQ(s.boom_encoder_count, -5);
  analog.set_failing(true);
  CHECK(!io.read(s));
  CHECK_EQ(io.failed_snapshots(), 1u);
  CHECK_EQ(io.stale_snapshots(), 0u);
}

namespace {
struct StalledAdc : AnalogInputs {  // the DMA stopped: same block every tick
  bool snapshot(AnalogSnapshot& out) override {
    out = AnalogSnapshot{};
    out.sequence = 41;
    return true;
  }
};
}  // namespace

TEST_CASE("control io: a stalled ADC (same sequence every tick) is counted as stale") {
  StalledAdc adc;
  fake::FakeQuadEncoder enc;
  fake::FakeHBridges bridges;
  ControlIo io(adc, enc, bridges);
  core::SensorSample s{};
  for (int i = 0; i < 5; ++i) io.read(s);
  CHECK_EQ(io.stale_snapshots(), 4u);
}

TEST_CASE("control io: a stalled ADC switches the bridges off until snapshots move again") {
  fake::FakeAnalogInputs analog;
  StalledAdc stalled;
  fake::FakeQuadEncoder enc;
  fake::FakeHBridges bridges;
  const DriverConfig cfg = make_driver_config(core::ParamSet{});
  core::TickOutput out{};
  out.armed = true;
  out.supply_v = 12 << 16;
  out.joint_voltage_mv[0] = 3000;
  core::SensorSample s{};
  {
    ControlIo io(stalled, enc, bridges);
    io.read(s);  // first snapshot: fresh
    io.write(out, cfg);
    CHECK(bridges.enabled());
    for (std::uint32_t i = 1; i < ControlIo::kStaleTicksOff; ++i) {
      io.read(s);  // the same block again: tolerated a little
      io.write(out, cfg);
      CHECK(bridges.enabled());
    }
    io.read(s);
    CHECK(io.sensors_stale());
    io.write(out, cfg);
    CHECK(!bridges.enabled());
  }
  ControlIo io(analog, enc, bridges);  // a moving sequence: back on when armed
  io.read(s);
  CHECK(!io.sensors_stale());
  io.write(out, cfg);
  CHECK(bridges.enabled());
}

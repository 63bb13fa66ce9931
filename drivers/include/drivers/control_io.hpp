// The drivers' half of one control tick, over the interfaces (so the same code runs on
// the board and against fakes): read() fills core::SensorSample at the start of the tick;
// write() turns the core's TickOutput into bridge commands at its end, switching the
// bridges fully off (standby, coast) whenever the core is disarmed or reports a fault that
// zeroes outputs, and back on only when armed and fault-free. Interrupt context, integer only.
#pragma once

#include <cstdint>

#include "core/board_io.hpp"
#include "core/controller.hpp"
#include "drivers/analog_inputs.hpp"
#include "drivers/drive_outputs.hpp"
#include "drivers/hbridge.hpp"
#include "drivers/quad_encoder.hpp"

namespace runbot::drivers {

class ControlIo {
 public:
  // Consecutive ticks without a fresh ADC snapshot after which the bridges go off: the
  // controller would otherwise drive the motors from angles that no longer move (a stopped
  // DMA). One repeat is normal jitter between the 1 ms DMA block and the tick.
  static constexpr std::uint32_t kStaleTicksOff = 3;

  ControlIo(AnalogInputs& analog, QuadEncoder& encoder, HBridges& bridges)
      : analog_(analog), encoder_(encoder), bridges_(bridges) {}

  // false: no consistent ADC snapshot this tick (the previous values stay in out).
  bool read(core::SensorSample& out) {
    AnalogSnapshot s{};
    const bool ok = analog_.snapshot(s);
    if (ok) {
      for (int j = 0; j < core::kJointCount; ++j) out.joint_adc[j] = s.joint_adc[j];
      for (int f = 0; f < core::kFootCount; ++f) out.piezo_adc[f] = s.piezo_adc[f];
      out.supply_adc = s.supply_adc;
      if (have_sequence_ && s.sequence == last_sequence_) {  // ADC/DMA stalled
        ++stale_snapshots_;
        ++stale_run_;
      } else {
        stale_run_ = 0;
      }
      last_sequence_ = s.sequence;
      have_sequence_ = true;
    } else {
      ++failed_snapshots_;
      ++stale_run_;
    }
    out.boom_encoder_count = encoder_.count();
    return ok;
  }

  void write(const core::TickOutput& out, const DriverConfig& cfg) {
    if (outputs_must_be_off(out) || sensors_stale()) {
      if (bridges_.enabled()) {
        bridges_.all_off();
        ++switch_offs_;
      }
      return;
    }
    if (!bridges_.enabled()) bridges_.enable();
    BridgeCommand commands[core::kJointCount];
    bridge_commands(out, cfg, commands);
    bridges_.apply(commands);
  }

  bool sensors_stale() const { return stale_run_ >= kStaleTicksOff; }
  std::uint32_t stale_snapshots() const { return stale_snapshots_; }
  std::uint32_t failed_snapshots() const { return failed_snapshots_; }
  std::uint32_t switch_offs() const { return switch_offs_; }

 private:
  AnalogInputs& analog_;
  QuadEncoder& encoder_;
  HBridges& bridges_;
  std::uint32_t last_sequence_ = 0;
  bool have_sequence_ = false;
  std::uint32_t stale_snapshots_ = 0;
  std::uint32_t stale_run_ = 0;  // consecutive ticks without a fresh snapshot
  std::uint32_t failed_snapshots_ = 0;
  std::uint32_t switch_offs_ = 0;
};

}  // namespace runbot::drivers

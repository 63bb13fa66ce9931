// RAM fakes of the H-bridges and the watchdog, recording what the firmware asked for.
#pragma once

#include <cstdint>

#include "drivers/hbridge.hpp"
#include "drivers/watchdog.hpp"

namespace runbot::drivers::fake {

class FakeHBridges : public HBridges {
 public:
  void enable() override { enabled_ = true; }
  void apply(const BridgeCommand (&commands)[core::kJointCount]) override {
    if (!enabled_) return;
    for (int j = 0; j < core::kJointCount; ++j) last_[j] = commands[j];
    ++applied_;
  }
  void all_off() override {
    enabled_ = false;
    for (auto& c : last_) c = BridgeCommand{};
    ++all_off_calls_;
  }
  bool enabled() const override { return enabled_; }
  const BridgeCommand& last(int joint) const { return last_[joint]; }
  std::uint32_t applied() const { return applied_; }
  std::uint32_t all_off_calls() const { return all_off_calls_; }

 private:
  bool enabled_ = false;
  BridgeCommand last_[core::kJointCount] = {};
  std::uint32_t applied_ = 0;
  std::uint32_t all_off_calls_ = 0;
};

// A watchdog on simulated time: advance_ms() past the timeout without a kick "resets".
class FakeWatchdog : public Watchdog {
 public:
  bool start(std::uint32_t timeout_ms) override {
    if (timeout_ms == 0) return false;
    timeout_ms_ = timeout_ms;
    since_kick_ms_ = 0;
    running_ = true;
    return true;
  }
  void kick() override { since_kick_ms_ = 0; ++kicks_; }
  bool running() const override { return running_; }
  void advance_ms(std::uint32_t ms) {
    if (!running_) return;
    since_kick_ms_ += ms;
    if (since_kick_ms_ >= timeout_ms_) fired_ = true;
  }
  bool fired() const { return fired_; }
  std::uint32_t kicks() const { return kicks_; }

 private:
  std::uint32_t timeout_ms_ = 0;
  std::uint32_t since_kick_ms_ = 0;
  std::uint32_t kicks_ = 0;
  bool running_ = false;
  bool fired_ = false;
};

}  // namespace runbot::drivers::fake

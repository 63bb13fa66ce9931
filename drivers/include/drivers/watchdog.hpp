// drivers::Watchdog: the independent watchdog. Once started it cannot be stopped; the main
// loop kicks it, so a hung loop (or a control tick that starves it) resets the board. The
// reset cause is read at the next boot by the BSP (bsp::BootInfo::reset_cause).
#pragma once

#include <cstdint>

namespace runbot::drivers {

class Watchdog {
 public:
  // false: the timeout cannot be made (nothing started).
  virtual bool start(std::uint32_t timeout_ms) = 0;
  virtual void kick() = 0;
  virtual bool running() const = 0;

 protected:
  ~Watchdog() = default;
};

}  // namespace runbot::drivers

// Request -> reply. One frame in, one reply payload out (status byte first). Parameters
// come from the core's one table and its ParamSet; everything else goes through Device.
// Runs in the main loop, never in the control tick.
#pragma once

#include <cstddef>
#include <cstdint>

#include "protocol/device.hpp"
#include "protocol/frame.hpp"
#include "protocol/messages.hpp"

namespace runbot::core {
class ParamSet;
}

namespace runbot::protocol {

class Dispatcher {
 public:
  Dispatcher(core::ParamSet& params, Device& device) : params_(params), device_(device) {}

  // Handles one request. Writes the reply payload (<= kMaxPayload) to out and returns its
  // length; returns 0 when the frame needs no reply (a reply or telemetry type echoed
  // back at us). reply_type receives the type to frame it with.
  std::size_t handle(const Frame& request, std::uint8_t* out, std::size_t out_cap,
                     std::uint8_t& reply_type);

 private:
  core::ParamSet& params_;
  Device& device_;
};

}  // namespace runbot::protocol

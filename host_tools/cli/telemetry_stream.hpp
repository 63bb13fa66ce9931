// Starting and stopping the firmware's telemetry stream for `runbot telemetry` and
// `runbot monitor`: the group list as typed, configure + start, stop.
#pragma once

#include <cstdint>
#include <string>

#include "device_session.hpp"
#include "protocol/telemetry_record.hpp"

namespace runbot::cli {

// "all" or a comma list of angles,feet,contacts,neurons,motors,supply,boom,health.
bool parse_groups(const std::string& text, std::uint16_t& groups);

struct StreamSetup {
  std::uint16_t groups = protocol::kTelAll;
  std::uint16_t decimation = 1;
  std::uint16_t tick_hz = 1000;
};

// hello (for the tick rate), configure, start. Returns 0 or an exit code.
int start_stream(Session& s, StreamSetup& setup, bool quiet);
void stop_stream(Session& s);

}  // namespace runbot::cli

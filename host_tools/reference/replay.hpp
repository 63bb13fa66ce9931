// `runbot replay`: run the core controller, exactly as the firmware would (raw counts ->
// calibration -> network -> actuation -> safety, armed), over a recorded sensor trace.
// The engine lives here (library, testable); host_tools/cli/cmd_replay.cpp parses the
// command line and maps the status to exit codes.
//
// Input CSV: a header row of named columns, one row per control tick.
//   time_s (or time)                                   required
//   hip_left_deg | hip_left_adc, knee_left_..., hip_right_..., knee_right_...   required,
//        degrees are turned into counts with the inverse of the CURRENT calibration
//        parameters (so the controller sees what the board would have measured)
//   piezo_left_v | piezo_left_adc, piezo_right_v | piezo_right_adc             required
//   supply_v | supply_adc                               optional (default 12 V)
//   boom_count                                          optional (default 0)
//   other columns are ignored; lines starting with '#' are comments.
// Output CSV: time_s, per joint <joint>_deg, <joint>_u_e, <joint>_u_f, <joint>_v, then
//   rho_a_left, rho_a_right, rho_g_left, rho_g_right, fault_bits.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace runbot::reference {

enum class ReplayStatus { ok, usage, io, refused };

struct ReplayOptions {
  std::string in_path;
  std::string out_path;  // "-" = stdout
  std::string network;   // "", "runbot" or "early"
  std::string actuation; // "", "direct" or "muscle"
  std::vector<std::pair<std::string, std::string>> sets;  // --set NAME=VALUE, in order
};

struct ReplayResult {
  ReplayStatus status = ReplayStatus::ok;
  std::string message;  // the error (status != ok) or a warning
  long ticks = 0;
};

ReplayResult run_replay(const ReplayOptions& options);

}  // namespace runbot::reference

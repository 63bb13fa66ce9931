// Telemetry records as CSV (one header line, one row per record) in SI-ish units named
// in the columns: the file `runbot telemetry --csv` writes and `runbot plot` reads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "protocol/telemetry_record.hpp"

namespace runbot::link {

// Column names for these groups (neuron columns: the core's slot names, e.g. "n_EM_hip_left").
std::vector<std::string> telemetry_columns(std::uint16_t groups);
std::string telemetry_csv_header(std::uint16_t groups);
std::string telemetry_csv_row(std::uint16_t groups, const protocol::TelemetryRecord& r,
                              std::uint16_t tick_hz);
// The core's name of a neuron slot ("ES_hip_left", "A_right", "G_left", "EM_knee_right").
std::string neuron_slot_name(int slot);

}  // namespace runbot::link

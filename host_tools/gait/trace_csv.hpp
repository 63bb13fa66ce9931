// The full simulator trace as CSV (one row per recorded control tick, a header with units in
// the column names), for any plotting tool: `runbot sim --csv FILE`.
#pragma once

#include <cstdio>
#include <string>

#include "sim/trace.hpp"

namespace runbot::gait {

// The header line (without the newline).
std::string trace_csv_header();
// Writes the header and every record; false if the stream reported an error.
bool write_trace_csv(std::FILE* out, const sim::Trace& trace);
bool write_trace_csv_file(const std::string& path, const sim::Trace& trace, std::string* error);

}  // namespace runbot::gait

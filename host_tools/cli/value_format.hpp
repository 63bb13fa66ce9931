// How the device commands write values: floats that read back exactly, JSON strings,
// fault bits by name, 32-bit hashes in hex.
#pragma once

#include <cstdint>
#include <string>

namespace runbot::cli {

// Shortest text that reads back as the same float.
std::string fmt_value(float v);
std::string json_escape(const std::string& s);
// "none", or the core's names of the set bits joined by commas ("bitN" for unnamed ones).
std::string fault_names(std::uint32_t bits);
// "0x0123abcd".
std::string hex32(std::uint32_t v);

}  // namespace runbot::cli

// Request payloads and the list-shaped reply bodies, encoded and decoded in one place so
// the host's client and the firmware's dispatcher cannot disagree.
//   param_info   u8 selector (0 by index: u16 index | 1 by name: str name)
//   get_params   u8 n | n x u16 id
//   set_params   u8 n | n x (u16 id, f32 value)            all applied or none
//   telemetry_config  u16 groups | u16 decimation
//   learn, faults     u8 op
//   reply of get/set: u8 n | n x (u16 id, u8 status, f32 value now)
#pragma once

#include <cstddef>
#include <cstdint>

#include "protocol/messages.hpp"
#include "protocol/wire.hpp"

namespace runbot::protocol {

struct SetItem {
  std::uint16_t id = 0;
  float value = 0;
};

void encode_param_info_by_index(WireWriter& w, std::uint16_t index);
void encode_param_info_by_name(WireWriter& w, const char* name);
void encode_get(WireWriter& w, const std::uint16_t* ids, std::size_t n);
void encode_set(WireWriter& w, const SetItem* items, std::size_t n);
void encode_telemetry_config(WireWriter& w, const TelemetryConfig& c);

// List-shaped reply bodies (get, set). decode returns false when malformed or n > cap.
void encode_values(WireWriter& w, const ParamValue* v, std::size_t n);
bool decode_values(WireReader& r, ParamValue* out, std::size_t cap, std::size_t& n);

}  // namespace runbot::protocol

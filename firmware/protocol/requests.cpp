#include "protocol/requests.hpp"

namespace runbot::protocol {

void encode_param_info_by_index(WireWriter& w, std::uint16_t index) {
  w.u8(static_cast<std::uint8_t>(ParamSelector::by_index));
  w.u16(index);
}

void encode_param_info_by_name(WireWriter& w, const char* name) {
  w.u8(static_cast<std::uint8_t>(ParamSelector::by_name));
  w.str(name, 255);
}

void encode_get(WireWriter& w, const std::uint16_t* ids, std::size_t n) {
  w.u8(static_cast<std::uint8_t>(n));
  for (std::size_t i = 0; i < n; ++i) w.u16(ids[i]);
}

void encode_set(WireWriter& w, const SetItem* items, std::size_t n) {
  w.u8(static_cast<std::uint8_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    w.u16(items[i].id);
    w.f32(items[i].value);
  }
}

void encode_telemetry_config(WireWriter& w, const TelemetryConfig& c) {
  w.u16(c.groups);
  w.u16(c.decimation);
}

void encode_values(WireWriter& w, const ParamValue* v, std::size_t n) {
  w.u8(static_cast<std::uint8_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    w.u16(v[i].id);
    w.u8(static_cast<std::uint8_t>(v[i].status));
    w.f32(v[i].value);
  }
}

bool decode_values(WireReader& r, ParamValue* out, std::size_t cap, std::size_t& n) {
  n = r.u8();
  if (n > cap) return false;
  for (std::size_t i = 0; i < n; ++i) {
    out[i].id = r.u16();
    out[i].status = static_cast<Status>(r.u8());
    out[i].value = r.f32();
  }
  return r.done();
}

}  // namespace runbot::protocol

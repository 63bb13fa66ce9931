#include "value_format.hpp"

#include <cstdio>
#include <cstdlib>

#include "core/faults.hpp"

namespace runbot::cli {

std::string fmt_value(float v) {
  char b[32];
  for (int prec = 6; prec <= 9; ++prec) {
    std::snprintf(b, sizeof b, "%.*g", prec, static_cast<double>(v));
    if (std::strtof(b, nullptr) == v) break;
  }
  return b;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') { o += '\\'; o += c; }
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o;
}

std::string fault_names(std::uint32_t bits) {
  std::string s;
  for (int b = 0; b < 32; ++b) {
    const std::uint32_t bit = 1u << b;
    if (!(bits & bit)) continue;
    const char* n = core::fault_bit_name(bit);
    if (!s.empty()) s += ",";
    s += n ? n : ("bit" + std::to_string(b));
  }
  return s.empty() ? "none" : s;
}

std::string hex32(std::uint32_t v) {
  char hash[16];
  std::snprintf(hash, sizeof hash, "0x%08x", v);
  return hash;
}

}  // namespace runbot::cli

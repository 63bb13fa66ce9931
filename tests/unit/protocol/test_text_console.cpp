// The human-typable console: lines told apart from frames, commands through the real
// dispatcher (same refusals), number parsing and printing without printf.
#include <cstring>
#include <string>

#include "check.hpp"
#include "core/parameters.hpp"
#include "protocol/dispatcher.hpp"
#include "protocol/frame.hpp"
#include "protocol/text_console.hpp"

using namespace runbot;
using namespace runbot::protocol;

namespace {

struct Dev : Device {
  bool is_armed = false;
  bool armed() const override { return is_armed; }
  Status set_armed(bool on) override {
    is_armed = on;
    return Status::ok;
  }
};

struct Console {
  core::ParamSet params;
  Dev dev;
  Dispatcher d{params, dev};
  TextConsole c{d};
  std::string type(const std::string& line) {
    std::string out;
    for (char ch : line)
      if (c.push(static_cast<std::uint8_t>(ch))) out.append(c.reply(), c.reply_len());
    return out;
  }
};

}  // namespace

TEST_CASE("decimal parsing and printing without the C library") {
  float v = 0;
  CHECK(parse_decimal("3.45", 4, v));
  CHECK_NEAR(v, 3.45, 1e-6);
  CHECK(parse_decimal("-0.5", 4, v));
  CHECK_NEAR(v, -0.5, 1e-7);
  CHECK(parse_decimal("110", 3, v));
  CHECK_EQ(v, 110.0f);
  CHECK(!parse_decimal("abc", 3, v));
  CHECK(!parse_decimal("1.2.3", 5, v));
  CHECK(!parse_decimal("-", 1, v));
  CHECK(!parse_decimal("", 0, v));
  char b[32];
  format_decimal(3.45f, b, sizeof b);
  CHECK_EQ(std::string(b), "3.45");
  format_decimal(110.0f, b, sizeof b);
  CHECK_EQ(std::string(b), "110");
  format_decimal(-0.00527f, b, sizeof b);
  CHECK_EQ(std::string(b), "-0.00527");
}

TEST_CASE("get and set by name, refusals say why, nothing changes") {
  Console k;
  CHECK_EQ(k.type("get hip.gain\r"), "hip.gain = 3\r\n");
  CHECK_EQ(k.type("set hip.gain 3.2\n"), "hip.gain = 3.2\r\n");
  CHECK_NEAR(k.params.get(core::ParamId::hip_gain), 3.2, 1e-6);
  CHECK_EQ(k.type("set hip.gain 3.6\r"), "error: out_of_range\r\n");
  CHECK_EQ(k.type("set hip.gain fast\r"), "error: wrong_type\r\n");
  CHECK_EQ(k.type("get no.such\r"), "error: unknown_param\r\n");
  CHECK_NEAR(k.params.get(core::ParamId::hip_gain), 3.2, 1e-6);
  CHECK_EQ(k.type("arm\r"), "ok\r\n");
  CHECK(k.dev.is_armed);
  CHECK_EQ(k.type("set motor.amplifier_m 4\r"), "error: not_live_while_armed\r\n");
  CHECK_EQ(k.type("save\r"), "error: refused_while_armed\r\n");
  CHECK_EQ(k.type("frobnicate\r"), "error: unknown command (type help)\r\n");
  CHECK(k.type("info\r").find("parameters\r\n") != std::string::npos);
  CHECK(k.type("faults\r").rfind("fault_bits 0", 0) == 0);
  CHECK_EQ(k.type("\r\n\r\n"), "");  // bare Enter: no reply
}

TEST_CASE("binary frames are never taken for console lines") {
  Console k;
  // A frame whose bytes happen to contain CR/LF: its type byte (0x01..0x0F) is not printable.
  for (std::uint8_t type = 1; type <= 0x0F; ++type) {
    std::uint8_t payload[] = {'\r', 'g', 'e', 't', ' ', '\n'};
    std::uint8_t f[kMaxEncodedFrame];
    const std::size_t n = encode_frame(type, '\n', payload, sizeof payload, f, sizeof f);
    CHECK(!k.c.push(0x00));  // the host's leading delimiter
    for (std::size_t i = 0; i < n; ++i) CHECK(!k.c.push(f[i]));
  }
  // Garbage with high bytes before a newline is not a line either, nor what follows it
  // until a delimiter.
  CHECK_EQ(k.type(std::string("\xff\xfe get hip.gain\r")), "");
  CHECK_EQ(k.type("arm\r"), "");
  CHECK(!k.dev.is_armed);
  CHECK_EQ(k.type(std::string("\0", 1) + "get hip.gain\r"), "hip.gain = 3\r\n");
}

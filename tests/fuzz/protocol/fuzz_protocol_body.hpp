// One fuzz input through the decoder and the dispatcher, with the invariants that must
// hold for any input: every frame the decoder emits passed its CRC and fits the limits,
// every reply fits one frame and starts with a known status, a reply re-encodes and
// decodes to itself, and the parameters stay inside their table ranges.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/parameter_table.hpp"
#include "core/parameters.hpp"
#include "protocol/dispatcher.hpp"
#include "protocol/frame.hpp"
#include "protocol/text_console.hpp"

namespace runbot::fuzz {

struct FuzzDevice : protocol::Device {
  bool is_armed = false;
  bool armed() const override { return is_armed; }
  protocol::Status set_armed(bool on) override {
    is_armed = on;
    return protocol::Status::ok;
  }
  protocol::Status telemetry_configure(const protocol::TelemetryConfig& c,
                                       protocol::TelemetryConfigReply& r) override {
    r.config = c;
    return protocol::Status::ok;
  }
  protocol::Status telemetry_enable(bool) override { return protocol::Status::ok; }
};

inline void fuzz_require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
  }
}

inline void check_params(const core::ParamSet& p) {
  for (int i = 0; i < core::kParamCount; ++i) {
    const auto& row = core::kParamTable[i];
    const float v = p.values()[i];
    fuzz_require(v >= row.min && v <= row.max, "a parameter left its range");
  }
}

inline void dispatch_and_check(protocol::Dispatcher& d, const protocol::Frame& f) {
  std::uint8_t reply[protocol::kMaxPayload];
  std::uint8_t type = 0;
  const std::size_t n = d.handle(f, reply, sizeof reply, type);
  if (n == 0) {
    fuzz_require((f.type & protocol::kReplyBit) != 0 ||
                     f.type == static_cast<std::uint8_t>(protocol::MsgType::telemetry),
                 "a request went unanswered");
    return;
  }
  fuzz_require(n <= protocol::kMaxPayload, "reply longer than a frame");
  fuzz_require(reply[0] < protocol::kStatusCount, "unknown status code");
  fuzz_require(type == (f.type | protocol::kReplyBit), "reply type");
  // The reply survives framing unchanged.
  std::uint8_t wire[protocol::kMaxEncodedFrame];
  const std::size_t w = protocol::encode_frame(type, f.seq, reply, n, wire, sizeof wire);
  fuzz_require(w > 0, "reply could not be framed");
  protocol::FrameDecoder back;
  bool got = false;
  for (std::size_t i = 0; i < w; ++i) got = back.push(wire[i]) || got;
  fuzz_require(got && back.frame().payload_len == n && std::memcmp(back.frame().payload, reply, n) == 0,
               "reply did not survive its own framing");
}

inline void fuzz_one(const std::uint8_t* data, std::size_t size) {
  core::ParamSet params;
  FuzzDevice dev;
  protocol::Dispatcher d(params, dev);
  // Path 1: the bytes as a serial stream.
  protocol::FrameDecoder dec;
  for (std::size_t i = 0; i < size; ++i) {
    if (!dec.push(data[i])) continue;
    const protocol::Frame& f = dec.frame();
    fuzz_require(f.payload_len <= protocol::kMaxPayload, "frame over the length limit");
    dispatch_and_check(d, f);
  }
  fuzz_require(dec.stats().bytes_dropped <= size, "dropped more bytes than arrived");
  // Path 1b: the same bytes as a terminal session (the console shares the dispatcher).
  protocol::TextConsole console(d);
  for (std::size_t i = 0; i < size; ++i) {
    if (!console.push(data[i])) continue;
    fuzz_require(console.reply_len() > 0 && console.reply_len() < 240, "console reply size");
    for (std::size_t k = 0; k < console.reply_len(); ++k)
      fuzz_require(console.reply()[k] != '\0', "NUL inside a console reply (would end a frame)");
  }
  // Path 2: the bytes as one request that already passed its CRC (first byte = type), so
  // every handler sees arbitrary payloads without the fuzzer having to find CRCs.
  if (size >= 1 && size - 1 <= protocol::kMaxPayload) {
    protocol::Frame f;
    f.type = data[0];
    f.seq = 0;
    f.payload = data + 1;
    f.payload_len = size - 1;
    dispatch_and_check(d, f);
    dev.is_armed = !dev.is_armed;  // and once more in the other arm state
    dispatch_and_check(d, f);
  }
  check_params(params);
}

}  // namespace runbot::fuzz
